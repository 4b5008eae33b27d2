!> Test: objectivity of SOL4Q. Plane strain: rigid rotation by 90 deg plus a translation,
!> u = (Q - I) X + c, with the rigid spin velocity v = W x (W = omega [0 -1; 1 0], so
!> Fdot = W F and d = 0); axisymmetric: rigid axial translation u = (c, 0), v = (w, 0). Every
!> material x formulation (incompressible with PE = 0). Reference: a rigid motion carries no
!> stress, so FINT = 0, SIG = 0, det F = 1 and, for the incompressible formulation, CVOL = 0.
!> Pass: max|FINT| <= 1e-12 E L (L = 1 m element size), max|SIG| <= 1e-12 E, |CVOL| <= 1e-12 A.
!> Control: the same check on a 1 % stretch must fail (proves the check can see a stress).
program test_sol4q_rigid
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol = 1.0e-12_dp
  real(dp), parameter :: young = 1.4e6_dp, eta = 1.0e3_dp, omega = 2.5_dp
  real(dp), parameter :: transl(2) = [0.7_dp, -0.4_dp]
  real(dp) :: xe0(2,4), ue(2,4), ve(2,4), q(2,2), wsp(2,2), x(2), area
  real(dp) :: fmeas, smeas, cmeas
  integer :: imat, iaxi, iform, a, nfail
  character(len=80) :: label

  nfail = 0
  call distorted_quad(xe0)
  area = 0.5_dp*((xe0(1,3) - xe0(1,1))*(xe0(2,4) - xe0(2,2)) &
               - (xe0(2,3) - xe0(2,1))*(xe0(1,4) - xe0(1,2)))
  q = reshape([0.0_dp, 1.0_dp, -1.0_dp, 0.0_dp], [2,2])
  wsp = omega*q
  write(*,'(a)') 'SOL4Q objectivity: rigid motions give zero stress and zero internal force'
  do iaxi = 0, 1
    do a = 1, 4
      if (iaxi == 0) then
        x = matmul(q, xe0(:,a)) + transl
        ue(:,a) = x - xe0(:,a)
        ve(:,a) = matmul(wsp, x)
      else
        ue(:,a) = [transl(1), 0.0_dp]
        ve(:,a) = [omega, 0.0_dp]
      end if
    end do
    do imat = 1, 3
      do iform = 0, 2
        call measure(xe0, ue, ve, imat, iaxi, iform, .true., fmeas, smeas, cmeas)
        write(label,'(a,i1,a,i1,a,i1)') 'mat ', imat, ' axi ', iaxi, ' form ', iform
        call check_le(trim(label)//' max|FINT|/(E L)', fmeas, tol, nfail)
        call check_le(trim(label)//' max|SIG|/E', smeas, tol, nfail)
        call check_le(trim(label)//' |CVOL|/A', cmeas/area, tol, nfail)
      end do
    end do
  end do
  ! control: a 1 % stretch is not rigid and must be seen
  do a = 1, 4
    ue(:,a) = [0.01_dp*xe0(1,a), 0.0_dp]
  end do
  ve = 0.0_dp
  call measure(xe0, ue, ve, 2, 0, 0, .false., fmeas, smeas, cmeas)
  write(*,'(a,es10.3,a)') 'control (1 % stretch): max|FINT|/(E L) = ', fmeas, ' (must exceed tol)'
  if (.not. (fmeas > 1.0e3_dp*tol)) then
    write(*,'(a)') 'FAIL: the control state shows no internal force'
    nfail = nfail + 1
  end if
  call finish_checks(nfail)

contains

  !> Internal force, centre stress and constraint value of one element state, scaled.
  subroutine measure(xe0, ue, ve, imat, iaxi, iform, rigid, fmeas, smeas, cmeas)
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4)   !< element state [m, m, m/s]
    integer, intent(in) :: imat, iaxi, iform              !< material, geometry, formulation
    logical, intent(in) :: rigid                          !< .true.: det F must be 1
    real(dp), intent(out) :: fmeas   !< max|FINT|/(E * 1 m) [-]
    real(dp), intent(out) :: smeas   !< max|SIG|/E [-]
    real(dp), intent(out) :: cmeas   !< |CVOL| [m^2 or m^3/rad]
    real(dp) :: prm(nprm), fint(8), sku(8,8), skv(8,8), sm(8,8), fb(8), gvol(8), cvol, sig(4), detf
    integer :: iopt(nopt), ierr, ierr2
    prm = 0.0_dp
    prm(1:4) = [1.0e3_dp, young, merge(0.5_dp, 0.4_dp, iform == 2), eta]
    iopt = 0
    iopt(1:3) = [imat, iaxi, iform]
    call sol4q(xe0, ue, ve, 0.0_dp, prm, iopt, fint, sku, skv, sm, fb, gvol, cvol, ierr)
    call sol4st(xe0, ue, ve, 0.0_dp, prm, iopt, sig, detf, ierr2)
    if (ierr /= 0 .or. ierr2 /= 0 .or. (rigid .and. .not. (abs(detf - 1.0_dp) <= tol))) then
      write(*,'(a,2i3,es12.4)') 'FAIL: IERR or det F /= 1: ', ierr, ierr2, detf
      fmeas = huge(1.0_dp)
      smeas = huge(1.0_dp)
      cmeas = huge(1.0_dp)
      return
    end if
    fmeas = maxval(abs(fint))/young
    smeas = maxval(abs(sig))/young
    cmeas = abs(cvol)
  end subroutine measure

end program test_sol4q_rigid
