!> Test: the tangents of SOL4Q equal central finite differences at a strongly deformed state
!> (stretch ~2, shear 0.5, rotation 40 deg, plus a non-homogeneous part) of a distorted quad,
!> for every material x geometry x formulation (and nu = 0.3, 0.49 for the compressible ones):
!> SKU = dFINT/dUE, SKV = dFINT/dVE, and for the incompressible formulation GVOL = dCVOL/dUE and
!> GVOL = dFINT/dPE. Reference: exact derivatives. Pass: max|K - K_fd| <= 1e-6 max|K| per matrix.
!> The element is called as SOL4QR with identity stretches (pakf77_test_kit.fd_tangent_errors),
!> which is SOL4Q bit for bit (test_sol4qr_prestretch check 1).
program test_sol4q_tangent
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: rel_step = 1.0e-6_dp     ! FD step relative to the entry size
  real(dp), parameter :: vel_step = 1.0e-2_dp     ! FD step in VE (FINT is linear in VE)
  real(dp), parameter :: tol_rel = 1.0e-6_dp      ! tolerance relative to max|K|
  real(dp), parameter :: young = 1.0e3_dp, eta = 50.0_dp, rho0 = 1.0e3_dp, pe = 300.0_dp
  real(dp), parameter :: nus(2) = [0.3_dp, 0.49_dp]
  real(dp) :: xe0(2,4), ue(2,4), ve(2,4), prm(nprm), worst
  integer :: iopt(nopt), imat, iaxi, iform, inu, nfail, ncomb
  character(len=80) :: label

  call distorted_quad(xe0)
  call strong_state(xe0, ue, ve)
  nfail = 0
  ncomb = 0
  worst = 0.0_dp
  write(*,'(a)') 'SOL4Q tangents vs central FD, distorted quad, F ~ R(40 deg) [2 0.5; 0.1 1.2] + nonlinear'
  write(*,'(a,es8.1,a,es8.1,a,es8.1,a)') 'relative FD step ', rel_step, ' (in VE ', vel_step, &
    '), pass: max|K-Kfd| <= ', tol_rel, ' max|K|'
  do imat = 1, 3
  do iaxi = 0, 1
  do iform = 0, 2
  do inu = 1, 2
    if (iform == 2 .and. inu == 2) cycle
    prm = 0.0_dp
    prm(1) = rho0
    prm(2) = young
    prm(3) = merge(0.5_dp, nus(inu), iform == 2)
    prm(4) = eta
    prm(5) = 0.3_dp
    prm(6) = -9.81_dp
    iopt = 0
    iopt(1:3) = [imat, iaxi, iform]
    write(label,'(a,i1,a,i1,a,i1,a,f5.2)') 'mat ', imat, ' axi ', iaxi, ' form ', iform, ' nu ', prm(3)
    call check_combination(trim(label), xe0, ue, ve, prm, iopt, nfail, worst)
    ncomb = ncomb + 1
  end do
  end do
  end do
  end do
  write(*,'(a,i3,a,es10.3)') 'combinations ', ncomb, ', overall worst relative error ', worst
  if (nfail /= 0) then
    write(*,'(a,i3,a)') 'FAIL: ', nfail, ' checks exceed the tolerance'
    call exit(1)
  end if
  write(*,'(a)') 'PASS'

contains

  !> Check SKU, SKV (and GVOL for the incompressible formulation) of one combination.
  subroutine check_combination(label, xe0, ue, ve, prm, iopt, nfail, worst)
    character(len=*), intent(in) :: label      !< combination name for the report
    real(dp), intent(in) :: xe0(2,4), ue(2,4), ve(2,4), prm(8)   !< SOL4Q inputs
    integer, intent(in) :: iopt(8)             !< SOL4Q options
    integer, intent(inout) :: nfail            !< failure counter
    real(dp), intent(inout) :: worst           !< worst relative error so far
    real(dp) :: vre(3,3,4), e(4), sm(8,8)
    integer :: ierr
    call identity_stretch(vre)
    call fd_tangent_errors(xe0, ue, ve, pe, prm, iopt, vre, rel_step, vel_step, e, sm, ierr)
    if (ierr /= 0) then
      write(*,'(a,a,i2)') 'FAIL: SOL4Q IERR for ', label, ierr
      nfail = nfail + 1
      return
    end if
    write(*,'(a,a,4(a,es9.2))') '  ', label, ': SKU ', e(1), '  SKV ', e(2), '  GVOL ', e(3), &
      '  dF/dPE ', e(4)
    call tally(e(1), nfail, worst)
    call tally(e(2), nfail, worst)
    call tally(e(3), nfail, worst)
    call tally(e(4), nfail, worst)
  end subroutine check_combination

  !> Count a failure when a relative error exceeds the tolerance (NaN fails) and track the worst.
  subroutine tally(err, nfail, worst)
    real(dp), intent(in) :: err          !< relative error [-]
    integer, intent(inout) :: nfail      !< failure counter
    real(dp), intent(inout) :: worst     !< worst error so far [-]
    if (.not. (err <= tol_rel)) nfail = nfail + 1
    if (.not. (err <= worst)) worst = err
  end subroutine tally

end program test_sol4q_tangent
