!> Test: error returns of SOL4Q and SOL4ST. Reference: the IERR contract of SOL4Q:
!> 1 inverted element (clockwise reference nodes: det J0 < 0; a displacement that folds the
!> element: det F < 0), 2 bad IOPT, 3 bad PRM (E <= 0, nu out of range for the formulation,
!> rho0 < 0, eta < 0, Mooney-Rivlin C01 outside [0, mu/2]), 4 axisymmetric element reaching
!> R <= 0; every output zero on error.
program test_sol4q_errors
  use pakf77_test_kit
  implicit none
  real(dp) :: xe0(2,4), xbad(2,4), ue(2,4), ubad(2,4), ve(2,4), prm(nprm), pbad(nprm)
  integer :: iok(nopt), ibad(nopt), nfail, a

  nfail = 0
  call distorted_quad(xe0)
  do a = 1, 4
    ue(:,a) = [0.1_dp*xe0(2,a), -0.05_dp*xe0(1,a)]
  end do
  ve = 0.1_dp
  prm = 0.0_dp
  prm(1:6) = [1.0e3_dp, 1.0e3_dp, 0.45_dp, 10.0_dp, 0.0_dp, -9.81_dp]
  iok = 0
  iok(1:3) = [3, 0, 1]
  call expect('valid element (control)', xe0, ue, prm, iok, 0)
  xbad = xe0(:,[1, 4, 3, 2])
  call expect('clockwise reference element', xbad, ue, prm, iok, 1)
  ! fold: mirror the deformed element, x = (X, -Y) + shift: det F = -1 everywhere
  do a = 1, 4
    ubad(:,a) = [0.0_dp, -2.0_dp*xe0(2,a) + 3.0_dp]
  end do
  call expect('displacement folding the element (det F < 0)', xe0, ubad, prm, iok, 1)
  ibad = iok
  ibad(2) = 1
  call expect('folded element, axisymmetric', xe0, ubad, prm, ibad, 1)
  ! bad options
  ibad = iok
  ibad(1) = 0
  call expect('material 0', xe0, ue, prm, ibad, 2)
  ibad(1) = 5
  call expect('material 5 (one past Mooney-Rivlin)', xe0, ue, prm, ibad, 2)
  ibad = iok
  ibad(2) = 2
  call expect('geometry 2', xe0, ue, prm, ibad, 2)
  ibad = iok
  ibad(3) = 3
  call expect('formulation 3', xe0, ue, prm, ibad, 2)
  ibad = iok
  ibad(5) = 1
  call expect('spare option non-zero', xe0, ue, prm, ibad, 2)
  ! bad parameters
  pbad = prm
  pbad(2) = 0.0_dp
  call expect('E = 0', xe0, ue, pbad, iok, 3)
  pbad(2) = -1.0_dp
  call expect('E < 0', xe0, ue, pbad, iok, 3)
  pbad = prm
  pbad(1) = -1.0_dp
  call expect('rho0 < 0', xe0, ue, pbad, iok, 3)
  pbad = prm
  pbad(4) = -1.0_dp
  call expect('eta < 0', xe0, ue, pbad, iok, 3)
  pbad = prm
  pbad(3) = 0.5_dp
  call expect('nu = 0.5, mean dilatation', xe0, ue, pbad, iok, 3)
  ibad = iok
  ibad(3) = 0
  call expect('nu = 0.5, displacement', xe0, ue, pbad, ibad, 3)
  pbad(3) = -1.0_dp
  call expect('nu = -1', xe0, ue, pbad, ibad, 3)
  pbad(3) = 0.49_dp
  ibad(3) = 2
  call expect('nu = 0.49, incompressible formulation', xe0, ue, pbad, ibad, 3)
  pbad(3) = 0.5_dp
  call expect('nu = 0.5, incompressible formulation (control)', xe0, ue, pbad, ibad, 0)
  ! Mooney-Rivlin: 0 <= C01 <= mu/2 = E/(4(1+nu)) (= 172.4 Pa here)
  ibad = iok
  ibad(1) = 4
  pbad = prm
  pbad(4) = 0.0_dp
  pbad(7) = 100.0_dp
  call expect('Mooney-Rivlin, C01 = 100 Pa (control)', xe0, ue, pbad, ibad, 0)
  pbad(7) = -1.0_dp
  call expect('Mooney-Rivlin, C01 < 0', xe0, ue, pbad, ibad, 3)
  pbad(7) = 1.0e3_dp / (4.0_dp * 1.45_dp) * 1.001_dp
  call expect('Mooney-Rivlin, C01 > mu/2', xe0, ue, pbad, ibad, 3)
  ! axisymmetric element crossing the axis
  ibad = iok
  ibad(2) = 1
  xbad = xe0
  xbad(2,:) = xe0(2,:) - 1.0_dp
  call expect('axisymmetric element crossing R = 0', xbad, ue, prm, ibad, 4)
  call finish_checks(nfail)

contains

  !> Call SOL4Q and SOL4ST and check the returned IERR and that outputs are zero on error.
  subroutine expect(what, xe0, ue, prm, iopt, iexp)
    character(len=*), intent(in) :: what       !< description
    real(dp), intent(in) :: xe0(2,4), ue(2,4), prm(8)   !< element inputs [m, m, *]
    integer, intent(in) :: iopt(8)             !< options
    integer, intent(in) :: iexp                !< expected IERR
    real(dp) :: fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol, sig(4), detf, onorm
    integer :: ierr, ierr2
    character(len=4) :: verdict
    call sol4q(xe0, ue, ve, 100.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    call sol4st(xe0, ue, ve, 100.0_dp, prm, iopt, sig, detf, ierr2)
    onorm = maxval(abs(fint)) + maxval(abs(sku)) + maxval(abs(skv)) + maxval(abs(sm)) &
          + maxval(abs(fb)) + maxval(abs(gvol)) + abs(cvol) + maxval(abs(sig)) + abs(detf)
    verdict = 'PASS'
    if (ierr /= iexp .or. ierr2 /= iexp .or. (iexp /= 0 .and. .not. (onorm == 0.0_dp))) then
      verdict = 'FAIL'
      nfail = nfail + 1
    end if
    write(*,'(a,1x,a,a,i2,a,2i2,a,es9.2)') verdict, what, ': expected IERR', iexp, ', got', ierr, &
      ierr2, ', max|outputs|', onorm
  end subroutine expect

end program test_sol4q_errors
