!> Test: the tangent SKE of FLU9Q (Q2/P1disc) equals the central finite-difference derivative of its
!> residual RE with respect to all 21 unknowns (18 velocities, 3 pressure dofs), for every
!> combination of convection (Stokes / Navier-Stokes) x geometry (planar / axisymmetric) x viscous
!> form (Laplacian / stress) x steady / transient x fixed mesh / moving mesh (ALE: nodal mesh
!> velocities of the size of v, different at every node) x element (straight-sided distorted /
!> curved), 64 combinations, at element Reynolds number rho |v| h / mu ~ 50.
!> Reference: K_ij = dR_i/dU_j (exact Newton); the residual is at most quadratic in U, so central
!> differences are exact up to round-off. Pass: max|K - K_fd| <= 1e-6 max|K| per combination (the
!> tolerance of test_flu4q_tangent).
!> Also: the Stokes tangent (steady, fixed mesh) has the saddle-point structure [A -B^T; B 0] with A
!> symmetric and a zero pressure-pressure block (pass: asymmetry <= 1e-14 max|K|).
program test_flu9q_tangent
  use pakf77_test_kit, only: dp, check_le, curved_quad9, quad9_element, stop_on_ierr, finish_checks, &
                             central_pair, varied_mesh_velocity
  use pak_kernels, only: flu9q
  implicit none
  real(dp), parameter :: rel_step = 1.0e-6_dp     ! FD step relative to the entry size
  real(dp), parameter :: tol_rel = 1.0e-6_dp      ! tolerance relative to max|K|
  real(dp), parameter :: tol_sym = 1.0e-14_dp     ! symmetry structure, round-off
  real(dp), parameter :: rho = 1.0_dp, mu = 0.02_dp, dt_transient = 0.05_dp
  integer, parameter :: nu = 21                   ! unknowns per element
  real(dp) :: xe(2,9), ve(2,9), pe(3), vold(2,9), bf(2,9), we(2,9), prm(8)
  real(dp) :: ske(nu,nu), re(nu), err, kmax, worst, sym
  integer :: iopt(8), iconv, iaxi, ivisc, itime, iw, igeo, ncomb, nfail, ierr
  character(len=*), parameter :: geo_name(0:1) = ['straight', 'curved  ']
  character(len=120) :: worst_label

  nfail = 0
  ncomb = 0
  worst = 0.0_dp
  write(*,'(a)') 'FLU9Q tangent vs central FD of the residual, Re_h ~ 50'
  write(*,'(a,es8.1,a,es8.1,a)') 'relative FD step ', rel_step, ', tolerance max|K-Kfd| <= ', tol_rel, &
    ' max|K|'
  do igeo = 0, 1
    call quad9_element(igeo, xe)
    call element_state(xe, ve, pe, vold, bf)
    do iw = 0, 1
      call varied_mesh_velocity(iw, 0.02_dp, xe, we)
      do iconv = 0, 1
      do iaxi = 0, 1
      do ivisc = 0, 1
      do itime = 0, 1
        iopt = 0
        iopt(1:3) = [iconv, iaxi, ivisc]
        prm = 0.0_dp
        prm(1:3) = [rho, mu, merge(dt_transient, 0.0_dp, itime == 1)]
        call tangent_error(xe, ve, pe, vold, we, bf, prm, iopt, err, kmax)
        ncomb = ncomb + 1
        if (.not. (err <= tol_rel*kmax)) then
          nfail = nfail + 1
          write(*,'(3x,a,a,4i2,a,i2,a,es10.3,a,es10.3)') 'FAIL ', trim(geo_name(igeo)), iopt(1:3), itime, &
            ' moving mesh', iw, ': max|K-Kfd| =', err, ' max|K| =', kmax
        end if
        if (.not. (err/kmax <= worst)) then
          worst = err/kmax
          write(worst_label,'(a,a,3i2,a,i2,a,i2)') trim(geo_name(igeo)), ' element, IOPT(1:3) =', &
            iopt(1:3), ', transient', itime, ', moving mesh', iw
        end if
      end do
      end do
      end do
      end do
    end do
  end do
  write(*,'(a,i3,a,es10.3,a,a)') 'combinations ', ncomb, ', worst max|K-Kfd|/max|K| ', worst, ' at ', &
    trim(worst_label)
  call check_le('tangent vs central FD, all combinations: worst relative error', worst, tol_rel, nfail)
  ! --- Stokes saddle-point structure on the curved element, both geometries
  do iaxi = 0, 1
    iopt = 0
    iopt(2) = iaxi
    prm = 0.0_dp
    prm(1:2) = [rho, mu]
    call curved_quad9(xe)
    call element_state(xe, ve, pe, vold, bf)
    we = 0.0_dp
    call flu9q(xe, ve, pe, vold, we, bf, prm, iopt, ske, re, ierr)
    call stop_on_ierr(ierr, 'FLU9Q')
    sym = max(maxval(abs(ske(1:18,1:18) - transpose(ske(1:18,1:18)))), &
              maxval(abs(ske(1:18,19:21) + transpose(ske(19:21,1:18)))), maxval(abs(ske(19:21,19:21))))
    call check_le(merge('axisymmetric', 'planar      ', iaxi == 1)// &
                  ' Stokes: |A - A^T|, |B12 + B21^T|, |K_pp| / max|K| (ref 0)', sym/maxval(abs(ske)), &
                  tol_sym, nfail)
  end do
  call finish_checks(nfail)

contains

  !> A non-trivial element state: velocity O(1) with O(0.3) gradients, pressure dofs O(1), a previous
  !> velocity differing from the current one, and a body force.
  subroutine element_state(xe, ve, pe, vold, bf)
    real(dp), intent(in) :: xe(2,9)      !< node coordinates [m]
    real(dp), intent(out) :: ve(2,9)     !< nodal vx, vy [m/s]
    real(dp), intent(out) :: pe(3)       !< pressure dofs [Pa, Pa/m, Pa/m]
    real(dp), intent(out) :: vold(2,9)   !< nodal old velocity [m/s]
    real(dp), intent(out) :: bf(2,9)     !< nodal body force [N/m^3]
    integer :: a
    do a = 1, 9
      ve(1,a) = 1.0_dp + 0.3_dp*xe(1,a) - 0.25_dp*xe(2,a)**2 + 0.05_dp*a
      ve(2,a) = 0.4_dp - 0.35_dp*xe(1,a)*xe(2,a) + 0.2_dp*xe(2,a) - 0.01_dp*a**2
      vold(1,a) = 0.9_dp*ve(1,a) + 0.02_dp*a
      vold(2,a) = 1.1_dp*ve(2,a) - 0.01_dp*a
      bf(1,a) = 0.5_dp + 0.1_dp*a
      bf(2,a) = -0.3_dp + 0.2_dp*xe(1,a)
    end do
    pe = [0.7_dp, -0.8_dp, 0.45_dp]
  end subroutine element_state

  !> Maximum entry-wise difference between SKE and the central-difference Jacobian of RE.
  subroutine tangent_error(xe, ve, pe, vold, we, bf, prm, iopt, err, kmax)
    real(dp), intent(in) :: xe(2,9), ve(2,9), pe(3), vold(2,9), we(2,9), bf(2,9), prm(8) !< FLU9Q inputs
    integer, intent(in) :: iopt(8)                                        !< FLU9Q options
    real(dp), intent(out) :: err    !< max |K - K_fd| [mixed units]
    real(dp), intent(out) :: kmax   !< max |K|
    real(dp) :: ske(nu,nu), re(nu), skd(nu,nu), kscr(nu,nu), rp(nu), rm(nu), u(nu,1), up(nu,1)
    real(dp) :: um(nu,1), dlt
    integer :: ierr, k
    call flu9q(xe, ve, pe, vold, we, bf, prm, iopt, ske, re, ierr)
    call stop_on_ierr(ierr, 'FLU9Q')
    u(1:18,1) = reshape(ve, [18])
    u(19:21,1) = pe
    do k = 1, nu
      call central_pair(u, k, rel_step, up, um, dlt)
      call flu9q(xe, reshape(up(1:18,1), [2,9]), up(19:21,1), vold, we, bf, prm, iopt, kscr, rp, ierr)
      call stop_on_ierr(ierr, 'FLU9Q')
      call flu9q(xe, reshape(um(1:18,1), [2,9]), um(19:21,1), vold, we, bf, prm, iopt, kscr, rm, ierr)
      call stop_on_ierr(ierr, 'FLU9Q')
      skd(:,k) = (rp - rm)/(2.0_dp*dlt)
    end do
    kmax = maxval(abs(ske))
    err = maxval(abs(ske - skd))
  end subroutine tangent_error

end program test_flu9q_tangent
