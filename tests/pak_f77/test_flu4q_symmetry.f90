!> Test (Galerkin structure): for Stokes without stabilisation the FLU4Q tangent has the saddle-point
!> structure [A  -B^T; B  0]: the velocity-velocity block A is symmetric (Laplacian and stress
!> form, planar and axisymmetric, steady and transient), the pressure rows are minus the transpose
!> of the pressure columns, and the pressure-pressure block is zero.
!> Pass: each deviation <= 1e-14 * max|K|. Control: with Navier-Stokes A must NOT be symmetric.
program test_flu4q_symmetry
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_rel = 1.0e-14_dp
  integer, parameter :: ivel(8) = [1, 2, 4, 5, 7, 8, 10, 11], ipre(4) = [3, 6, 9, 12]
  real(dp) :: xe(2,4), ue(3,4), vold(2,4), bf(2,4), prm(nprm), ske(12,12), re(12)
  real(dp) :: kmax, easym, ecoup, epp
  integer :: iopt(nopt), iaxi, ivisc, itime, ierr, nfail, a
  character(len=80) :: label

  nfail = 0
  call distorted_quad(xe)
  do a = 1, 4
    ue(:,a) = [1.0_dp + 0.2_dp*a, -0.3_dp + 0.1_dp*a**2, 0.5_dp*a]
  end do
  vold = 0.5_dp*ue(1:2,:)
  bf = 0.0_dp
  do iaxi = 0, 1
  do ivisc = 0, 1
  do itime = 0, 1
    iopt = [0, iaxi, ivisc, 2, 0, 0, 0, 2]
    prm = 0.0_dp
    prm(1) = 1.0_dp
    prm(2) = 0.02_dp
    prm(3) = merge(0.05_dp, 0.0_dp, itime == 1)
    call flu4q(xe, ue, vold, fixed_mesh, bf, prm, iopt, ske, re, ierr)
    if (ierr /= 0) then
      write(*,'(a,i2)') 'FAIL: FLU4Q returned IERR =', ierr
      call exit(1)
    end if
    kmax = maxval(abs(ske))
    easym = maxval(abs(ske(ivel,ivel) - transpose(ske(ivel,ivel))))/kmax
    ecoup = maxval(abs(ske(ivel,ipre) + transpose(ske(ipre,ivel))))/kmax
    epp = maxval(abs(ske(ipre,ipre)))/kmax
    write(label,'(a,i1,a,i1,a,i1)') 'Stokes, no stab., axi ', iaxi, ' stress ', ivisc, ' transient ', itime
    call check_le(trim(label)//': |A - A^T|/max|K| (ref 0)', easym, tol_rel, nfail)
    call check_le(trim(label)//': |K_vp + K_pv^T|/max|K| (ref 0)', ecoup, tol_rel, nfail)
    call check_le(trim(label)//': |K_pp|/max|K| (ref 0)', epp, tol_rel, nfail)
  end do
  end do
  end do
  ! Control: convection makes A non-symmetric, so the check above can detect asymmetry.
  iopt = [1, 0, 0, 2, 0, 0, 0, 2]
  call flu4q(xe, ue, vold, fixed_mesh, bf, prm, iopt, ske, re, ierr)
  easym = maxval(abs(ske(ivel,ivel) - transpose(ske(ivel,ivel))))/maxval(abs(ske))
  write(*,'(a,es10.3,a)') 'control: Navier-Stokes |A - A^T|/max|K| = ', easym, ' (must exceed 1e-3)'
  if (.not. (easym > 1.0e-3_dp)) nfail = nfail + 1
  call finish_checks(nfail)
end program test_flu4q_symmetry
