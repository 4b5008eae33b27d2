!> Test: the tangent SKE of FLU4Q equals the central finite-difference derivative of its residual
!> RE, on a strongly distorted element with element Reynolds number ~50, for every combination of
!> convection x geometry x viscous form x steady/transient x element size x viscous term in the
!> strong residual x dt term in tau x stabilisation on/off x 2x2/3x3 Gauss, each on a fixed mesh
!> (WE = 0) and on a moving one (ALE: nodal mesh velocities WE of the size of v, varying per node).
!> Reference: K_ij = dR_i/dU_j (exact Newton). Pass: max|K - K_fd| <= 1e-6 max|K| per combination.
program test_flu4q_tangent
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: rel_step = 1.0e-6_dp     ! FD step relative to the entry size
  real(dp), parameter :: tol_rel = 1.0e-6_dp      ! tolerance relative to max|K|
  real(dp), parameter :: rho = 1.0_dp, mu = 0.02_dp, dt_transient = 0.05_dp
  real(dp) :: xe(2,4), ue(3,4), vold(2,4), bf(2,4), prm(nprm), we(2,4)
  integer :: iopt(nopt)
  integer :: iconv, iaxi, ivisc, itime, ih, ivstr, idt, istab, ing, ncomb, nfail, ibad, iw
  real(dp) :: err, kmax, worst, worst_rel
  character(len=160) :: label, worst_label

  call distorted_quad(xe)
  call element_state(xe, ue, vold, bf)
  ncomb = 0
  nfail = 0
  worst_rel = 0.0_dp
  worst_label = ''
  write(*,'(a)') 'FLU4Q tangent vs central FD of the residual, distorted quad, Re_h ~ 50'
  write(*,'(a,es8.1,a,es8.1)') 'relative FD step ', rel_step, ', tolerance max|K-Kfd| <= ', tol_rel
  write(*,'(a)') '   (x max|K|), worst entry per group of 64 combinations:'
  do iw = 0, 1
  call varied_mesh_velocity(iw, 0.04_dp, xe, we)
  do iconv = 0, 1
  do iaxi = 0, 1
  do ivisc = 0, 1
  do ih = 1, 3
    worst = 0.0_dp
    ibad = 0
    do itime = 0, 1
    do ivstr = 0, 1
    do idt = 0, 1
    do istab = 0, 1
    do ing = 2, 3
      iopt = [iconv, iaxi, ivisc, ih, istab, ivstr, idt, ing]
      prm = 0.0_dp
      prm(1) = rho
      prm(2) = mu
      prm(3) = merge(dt_transient, 0.0_dp, itime == 1)
      call tangent_error(xe, ue, vold, we, bf, prm, iopt, err, kmax)
      ncomb = ncomb + 1
      write(label,'(a,8i2,a,i2)') 'IOPT =', iopt, ' moving mesh', iw
      if (.not. (err <= tol_rel*kmax)) then
        ibad = ibad + 1
        write(*,'(3x,a,a,es10.3,a,es10.3)') trim(label), ' FAIL max|K-Kfd| =', err, &
          ' max|K| =', kmax
      end if
      if (.not. (err/kmax <= worst)) worst = err/kmax
      if (.not. (err/kmax <= worst_rel)) then
        worst_rel = err/kmax
        worst_label = label
      end if
    end do
    end do
    end do
    end do
    end do
    write(*,'(3x,a,i2,a,i2,a,i2,a,i2,a,i2,a,es10.3,a,i3)') 'w', iw, ' conv', iconv, ' axi', iaxi, &
      ' visc', ivisc, ' h', ih, ': worst max|K-Kfd|/max|K| =', worst, '  failed combos', ibad
    nfail = nfail + ibad
  end do
  end do
  end do
  end do
  end do
  write(*,'(a,i4,a,es10.3,a,a)') 'combinations ', ncomb, ', overall worst ', worst_rel, ' at ', &
    trim(worst_label)
  if (nfail /= 0) then
    write(*,'(a,i4,a)') 'FAIL: ', nfail, ' combinations exceed the tolerance'
    call exit(1)
  end if
  write(*,'(a)') 'PASS'

contains

  !> A non-trivial element state: velocity O(1) with O(0.3) gradients, pressure O(1), a previous
  !> velocity differing from the current one, and a body force.
  subroutine element_state(xe, ue, vold, bf)
    real(dp), intent(in) :: xe(2,4)      !< node coordinates [m]
    real(dp), intent(out) :: ue(3,4)     !< nodal vx, vy [m/s], p [Pa]
    real(dp), intent(out) :: vold(2,4)   !< nodal old velocity [m/s]
    real(dp), intent(out) :: bf(2,4)     !< nodal body force [N/m^3]
    integer :: a
    do a = 1, 4
      ue(1,a) = 1.0_dp + 0.3_dp*xe(1,a) - 0.25_dp*xe(2,a)**2 + 0.05_dp*a
      ue(2,a) = 0.4_dp - 0.35_dp*xe(1,a)*xe(2,a) + 0.2_dp*xe(2,a) - 0.03_dp*a**2
      ue(3,a) = 0.7_dp - 0.8_dp*xe(1,a) + 0.3_dp*sin(3.0_dp*xe(2,a))
      vold(1,a) = 0.9_dp*ue(1,a) + 0.02_dp*a
      vold(2,a) = 1.1_dp*ue(2,a) - 0.01_dp*a
      bf(1,a) = 0.5_dp + 0.1_dp*a
      bf(2,a) = -0.3_dp + 0.2_dp*xe(1,a)
    end do
  end subroutine element_state

  !> Maximum entry-wise difference between SKE and the central-difference Jacobian of RE.
  subroutine tangent_error(xe, ue, vold, we, bf, prm, iopt, err, kmax)
    real(dp), intent(in) :: xe(2,4), ue(3,4), vold(2,4), we(2,4), bf(2,4), prm(8)  !< FLU4Q inputs
    integer, intent(in) :: iopt(8)                                        !< FLU4Q options
    real(dp), intent(out) :: err    !< max |K - K_fd| [mixed units]
    real(dp), intent(out) :: kmax   !< max |K|
    real(dp) :: ske(12,12), re(12), skd(12,12), rp(12), rm(12), up(3,4), um(3,4), dlt
    integer :: ierr, k
    call flu4q(xe, ue, vold, we, bf, prm, iopt, ske, re, ierr)
    if (ierr /= 0) then
      write(*,'(a,i2,a,8i2)') 'FAIL: FLU4Q returned IERR =', ierr, ' for IOPT =', iopt
      call exit(1)
    end if
    do k = 1, 12
      call central_pair(ue, k, rel_step, up, um, dlt)
      call flu4q(xe, up, vold, we, bf, prm, iopt, skd, rp, ierr)
      call flu4q(xe, um, vold, we, bf, prm, iopt, skd, rm, ierr)
      skd(:,k) = 0.0_dp
      ske(:,k) = ske(:,k) - (rp - rm)/(2.0_dp*dlt)
    end do
    call flu4q(xe, ue, vold, we, bf, prm, iopt, skd, re, ierr)
    err = maxval(abs(ske))
    kmax = maxval(abs(skd))
  end subroutine tangent_error

end program test_flu4q_tangent
