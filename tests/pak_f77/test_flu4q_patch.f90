!> Test (consistency patch test): on a patch of 4 distorted quads around one interior node, an
!> exact solution contained in the element space gives a zero assembled FLU4Q residual at the
!> interior node, with PSPG/SUPG on (their strong residual vanishes pointwise) and off.
!> Planar:  v = (a + b x + c y, d + e x - b y), p = p0 + g1 x + g2 y (div v = 0, Lap v = 0).
!> Axisymmetric (x axial, y = r): v = (a + b x, -b r/2), p = p0 + g1 x + g2 r; then
!> div v = b - b/2 - b/2 = 0 and both cylindrical vector-Laplacian components vanish:
!> Lap v_r = v_r,rr + v_r,r/r - v_r/r^2 = 0 - b/(2r) + b/(2r) = 0.
!> Body force f = rho (v - v_old)/dt + c rho grad v . v + grad p, linear in x, with
!> v_old = v - dt k (k constant), so the bilinear interpolation of f is exact.
!> Moving mesh (ALE, every combination again): nodal mesh velocities w_a differing per node; the
!> convective velocity is c v - w, so f gets - rho grad v . w, which is bilinear (grad v is
!> constant) and therefore interpolated exactly too: the ALE element passes the same patch test.
!> Pass: |R_interior| <= 1e-12 * S for every option combination, S = max over element rows of
!> sum_j |K_ij U_j| (the size of the terms that cancel; separately for momentum and continuity).
program test_flu4q_patch
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_rel = 1.0e-12_dp
  real(dp), parameter :: rho = 1.3_dp, mu = 0.05_dp, dt_transient = 0.1_dp
  ! 3 x 3 patch, nodes row-major, interior node 5; element connectivity counter-clockwise.
  integer, parameter :: conn(4,4) = reshape([1,2,5,4, 2,3,6,5, 4,5,8,7, 5,6,9,8], [4,4])
  integer, parameter :: centre = 5
  real(dp) :: xn(2,9), un(3,9), von(2,9), bfn(2,9), wn(2,9), prm(nprm)
  real(dp) :: ske(12,12), re(12), rint(3), rscale(2)
  integer :: iopt(nopt), iconv, iaxi, ivisc, ih, istab, itime, ing, ie, a, la, ierr, iw
  integer :: nfail, ncomb, nbad
  real(dp) :: worst(0:1), err
  character(len=12), parameter :: geom(0:1) = ['planar      ', 'axisymmetric']
  character(len=14), parameter :: mesh_kind(0:1) = [' fixed mesh   ', ' moving mesh  ']

  nfail = 0
  ncomb = 0
  write(*,'(a)') 'FLU4Q patch test: exact linear-velocity solution, interior-node residual (ref 0)'
  write(*,'(a,es8.1,a)') 'tolerance ', tol_rel, ' x max_i sum_j |K_ij U_j| (momentum / continuity rows)'
  do iw = 0, 1
  do iaxi = 0, 1
    call patch_nodes(iaxi, xn)
    call patch_mesh_velocity(iw, xn, wn)
    worst = 0.0_dp
    nbad = 0
    do iconv = 0, 1
    do ivisc = 0, 1
    do ih = 1, 3
    do istab = 0, 1
    do itime = 0, 1
    do ing = 2, 3
      iopt = [iconv, iaxi, ivisc, ih, istab, 1, itime, ing]
      prm = 0.0_dp
      prm(1) = rho
      prm(2) = mu
      prm(3) = merge(dt_transient, 0.0_dp, itime == 1)
      call exact_state(iaxi, iconv, prm(3), xn, wn, un, von, bfn)
      rint = 0.0_dp
      rscale = 0.0_dp
      do ie = 1, 4
        call flu4q(xn(:,conn(:,ie)), un(:,conn(:,ie)), von(:,conn(:,ie)), wn(:,conn(:,ie)), &
                   bfn(:,conn(:,ie)), prm, iopt, ske, re, ierr)
        if (ierr /= 0) then
          write(*,'(a,i2)') 'FAIL: FLU4Q returned IERR =', ierr
          call exit(1)
        end if
        do la = 1, 4
          a = conn(la, ie)
          rscale(1) = max(rscale(1), row_scale(ske(3*la-2,:), un(:,conn(:,ie))), &
                                     row_scale(ske(3*la-1,:), un(:,conn(:,ie))))
          rscale(2) = max(rscale(2), row_scale(ske(3*la,:), un(:,conn(:,ie))))
          if (a == centre) rint = rint + re(3*la-2:3*la)
        end do
      end do
      err = max(maxval(abs(rint(1:2)))/rscale(1), abs(rint(3))/rscale(2))
      ncomb = ncomb + 1
      if (.not. (err <= tol_rel)) then
        nbad = nbad + 1
        write(*,'(3x,a,8i2,a,3es11.3)') 'FAIL IOPT =', iopt, '  R_interior =', rint
      end if
      worst(iconv) = max(worst(iconv), err)
    end do
    end do
    end do
    end do
    end do
    end do
    write(*,'(3x,a,a,a,es10.3,a,es10.3,a,i3)') geom(iaxi), mesh_kind(iw), &
      ': worst |R|/scale Stokes', worst(0), ', Navier-Stokes', worst(1), '; failed combos', nbad
    nfail = nfail + nbad
  end do
  end do
  write(*,'(a,i4)') 'combinations ', ncomb
  if (nfail /= 0) then
    write(*,'(a,i4,a)') 'FAIL: ', nfail, ' combinations exceed the tolerance'
    call exit(1)
  end if
  write(*,'(a)') 'PASS'

contains

  !> Size of the terms of one residual row: sum_j |K_ij U_j|.
  real(dp) function row_scale(krow, ue)
    real(dp), intent(in) :: krow(12)   !< one row of the element tangent
    real(dp), intent(in) :: ue(3,4)    !< element unknowns
    row_scale = sum(abs(krow*reshape(ue, [12])))
  end function row_scale

  !> Node coordinates of the distorted 3 x 3 patch (shifted to y > 0 for the axisymmetric case).
  subroutine patch_nodes(iaxi, xn)
    integer, intent(in) :: iaxi        !< 0 planar, 1 axisymmetric
    real(dp), intent(out) :: xn(2,9)   !< node coordinates [m]
    xn = reshape([0.0_dp, 0.0_dp,  1.1_dp, -0.2_dp,  2.0_dp, 0.1_dp, &
                  -0.1_dp, 0.9_dp,  1.13_dp, 0.81_dp, 2.2_dp, 1.3_dp, &
                  0.2_dp, 2.0_dp,  0.8_dp, 1.7_dp,  1.9_dp, 2.3_dp], [2,9])
    if (iaxi == 1) xn(2,:) = xn(2,:) + 0.5_dp
  end subroutine patch_nodes

  !> Nodal mesh velocity of the patch: 0 (iw = 0) or different at every node (iw = 1) [m/s].
  subroutine patch_mesh_velocity(iw, xn, wn)
    integer, intent(in) :: iw              !< 0 fixed mesh, 1 moving mesh
    real(dp), intent(in) :: xn(2,9)        !< node coordinates [m]
    real(dp), intent(out) :: wn(2,9)       !< nodal mesh velocity [m/s]
    integer :: n
    wn = 0.0_dp
    if (iw == 0) return
    do n = 1, 9
      wn(1,n) = 0.5_dp + 0.3_dp*sin(2.0_dp*xn(2,n) + n)
      wn(2,n) = -0.4_dp + 0.2_dp*cos(1.5_dp*xn(1,n) - n)
    end do
  end subroutine patch_mesh_velocity

  !> Nodal values of the exact solution, old velocity and matching body force.
  subroutine exact_state(iaxi, iconv, dt, xn, wn, un, von, bfn)
    integer, intent(in) :: iaxi, iconv     !< geometry (0/1), convection (0/1)
    real(dp), intent(in) :: dt             !< time step [s], 0 = steady
    real(dp), intent(in) :: xn(2,9)        !< node coordinates [m]
    real(dp), intent(in) :: wn(2,9)        !< nodal mesh velocity [m/s]
    real(dp), intent(out) :: un(3,9)       !< nodal vx, vy [m/s], p [Pa]
    real(dp), intent(out) :: von(2,9)      !< nodal old velocity [m/s]
    real(dp), intent(out) :: bfn(2,9)      !< nodal body force [N/m^3]
    real(dp), parameter :: ca = 0.7_dp, cb = 0.4_dp, cc = -0.3_dp, cd = 0.2_dp, ce = 0.5_dp
    real(dp), parameter :: p0 = 1.5_dp, g1 = -0.8_dp, g2 = 0.35_dp
    real(dp), parameter :: acc(2) = [0.6_dp, -0.25_dp]   ! k = (v - v_old)/dt [m/s^2]
    real(dp) :: gv(2,2)
    integer :: n
    if (iaxi == 0) then
      gv = reshape([cb, ce, cc, -cb], [2,2])
    else
      gv = reshape([cb, 0.0_dp, 0.0_dp, -0.5_dp*cb], [2,2])
    end if
    do n = 1, 9
      if (iaxi == 0) then
        un(1,n) = ca + cb*xn(1,n) + cc*xn(2,n)
        un(2,n) = cd + ce*xn(1,n) - cb*xn(2,n)
      else
        un(1,n) = ca + cb*xn(1,n)
        un(2,n) = -0.5_dp*cb*xn(2,n)
      end if
      un(3,n) = p0 + g1*xn(1,n) + g2*xn(2,n)
      bfn(:,n) = [g1, g2] + rho*matmul(gv, iconv*un(1:2,n) - wn(:,n))
      if (dt > 0.0_dp) then
        von(:,n) = un(1:2,n) - dt*acc
        bfn(:,n) = bfn(:,n) + rho*acc
      else
        von(:,n) = 0.0_dp
      end if
    end do
  end subroutine exact_state

end program test_flu4q_patch
