!> Test (verification, element level): FLU9Q with the exact planar channel (Poiseuille) and pipe
!> (Hagen-Poiseuille, axisymmetric) flows on a straight-sided, distorted (non-parallelogram) element.
!> Exact solutions (G = 4 Pa/m, mu = 0.7 Pa s, walls at y = 0 and y = H = 1.6 m, pipe radius 1.6 m):
!>   planar: vx = G y (H - y)/(2 mu), vy = 0, p = p_ref - G x;
!>   pipe:   vx = G (R^2 - r^2)/(4 mu), vr = 0, p = p_ref - G x.
!> Both lie in the element's spaces (quadratic v: in the mapped Q2 space of a bilinear map; linear p:
!> P1disc), so the nodal values are the exact solution. The momentum equations then hold pointwise,
!> and the Galerkin residual of every row equals the consistent load of the exact boundary traction,
!>   R_a,i = closed integral of N_a t_i ds (times r in axisymmetry),
!> t = sigma n with sigma = -p I + mu grad v (Laplacian form) or -p I + mu (grad v + grad v^T)
!> (stress form), integrated along the three-node sides with 3-point Gauss (exact: degree <= 4 in s).
!> The 3x3 element quadrature is exact too (the integrands, times det J, are polynomials of degree
!> <= 5 per direction on a bilinear map), so the difference is round-off. The rows of node 9 (whose
!> N vanishes on the boundary) and the continuity rows (div v = 0 pointwise) vanish.
!> Convection does not change the flow ((v.grad) v = 0), nor a steady state in a transient step
!> (v_old = v), nor an ALE mesh velocity along the channel (w = (w_x(x, y), 0): (w.grad) v = 0):
!> each case is run with the transient, Navier-Stokes and moving-mesh options on and off.
!> Pass: max_rows |R - F_traction| <= 1e-13 max|F_traction| (round-off), and
!>       max |R_19..21| <= 1e-13 times the element's boundary flux int |v.n| (r) ds.
program test_flu9q_poiseuille
  use pakf77_test_kit, only: dp, check_le, straight_quad9, quad9_edge, stop_on_ierr, finish_checks
  use pak_kernels, only: flu9q, gauss1
  implicit none
  real(dp), parameter :: grad_p = 4.0_dp, mu = 0.7_dp, rho = 1.3_dp, hgt = 1.6_dp, p_ref = 2.5_dp
  real(dp), parameter :: dt_transient = 0.05_dp
  real(dp), parameter :: tol = 1.0e-13_dp
  real(dp) :: xe(2,9), ve(2,9), pe(3), we(2,9), bf(2,9), prm(8), ske(21,21), re(21), ft(18)
  real(dp) :: flux, emom, econ, wmom, wcon
  integer :: iopt(8), iaxi, iconv, ivisc, itime, iw, a, ierr, nfail, ncase
  character(len=*), parameter :: geo(0:1) = ['planar channel', 'pipe          ']

  nfail = 0
  call straight_quad9(xe)
  bf = 0.0_dp
  do iaxi = 0, 1
    wmom = 0.0_dp
    wcon = 0.0_dp
    ncase = 0
    do a = 1, 9
      ve(:,a) = [vx_exact(iaxi, xe(2,a)), 0.0_dp]
    end do
    ! p = p_ref - G x  =  pe(1) + pe(2) (x - xc) + pe(3) (y - yc),  (xc, yc) = node 9
    pe = [p_ref - grad_p*xe(1,9), -grad_p, 0.0_dp]
    do ivisc = 0, 1
      call traction_load(iaxi, ivisc, xe, ft, flux)
      do iconv = 0, 1
      do itime = 0, 1
      do iw = 0, 1
        we = 0.0_dp
        if (iw == 1) we(1,:) = 0.3_dp - 0.5_dp*xe(2,:) + 0.2_dp*xe(1,:)**2
        iopt = 0
        iopt(1:3) = [iconv, iaxi, ivisc]
        prm = 0.0_dp
        prm(1:3) = [rho, mu, merge(dt_transient, 0.0_dp, itime == 1)]
        call flu9q(xe, ve, pe, ve, we, bf, prm, iopt, ske, re, ierr)
        call stop_on_ierr(ierr, 'FLU9Q')
        emom = maxval(abs(re(1:18) - ft))/maxval(abs(ft))
        econ = maxval(abs(re(19:21)))/flux
        wmom = max(wmom, emom)
        wcon = max(wcon, econ)
        ncase = ncase + 1
      end do
      end do
      end do
    end do
    write(*,'(a,a,i3,a)') trim(geo(iaxi)), ' (', ncase, &
      ' option combinations: Laplacian/stress x Stokes/NS x steady/transient x fixed/moving mesh)'
    write(*,'(3x,a,es10.3,a,es10.3)') 'node-9 rows |R_17,18| / max|F| =', &
      maxval(abs(re(17:18)))/maxval(abs(ft)), '   element boundary flux ', flux
    call check_le(trim(geo(iaxi))//': max|R - F_traction| / max|F_traction| (ref 0)', wmom, tol, nfail)
    call check_le(trim(geo(iaxi))//': continuity rows max|R_19..21| / flux (ref 0)', wcon, tol, nfail)
  end do
  call finish_checks(nfail)

contains

  !> Exact axial velocity: planar channel (iaxi = 0) or pipe (iaxi = 1) [m/s].
  real(dp) function vx_exact(iaxi, y)
    integer, intent(in) :: iaxi   !< 0 planar, 1 axisymmetric
    real(dp), intent(in) :: y     !< y, or the radius r [m]
    if (iaxi == 0) then
      vx_exact = grad_p*y*(hgt - y)/(2.0_dp*mu)
    else
      vx_exact = grad_p*(hgt**2 - y**2)/(4.0_dp*mu)
    end if
  end function vx_exact

  !> d vx / dy of the exact flow [1/s].
  real(dp) function dvx_dy(iaxi, y)
    integer, intent(in) :: iaxi   !< 0 planar, 1 axisymmetric
    real(dp), intent(in) :: y     !< y, or the radius r [m]
    if (iaxi == 0) then
      dvx_dy = grad_p*(hgt - 2.0_dp*y)/(2.0_dp*mu)
    else
      dvx_dy = -grad_p*y/(2.0_dp*mu)
    end if
  end function dvx_dy

  !> Consistent nodal load of the exact traction on the element's boundary, F_a,i = int N_a t_i ds
  !> (times r if axisymmetric), by 3-point Gauss per side, and the boundary flux int |v.n| (r) ds.
  subroutine traction_load(iaxi, ivisc, xe, ft, flux)
    integer, intent(in) :: iaxi            !< 0 planar, 1 axisymmetric
    integer, intent(in) :: ivisc           !< 0 Laplacian, 1 stress form
    real(dp), intent(in) :: xe(2,9)        !< node coordinates [m]
    real(dp), intent(out) :: ft(18)        !< load, FLU9Q's velocity-row order [N/m; N/rad]
    real(dp), intent(out) :: flux          !< int |v.n| ds [m^2/s; m^3/s per rad]
    real(dp) :: sg(3), wg(3), sl(3), x(2), dxds(2), dnds(2), t(2), p, g, wr
    integer :: k, ig, j, nodes(3), ie
    call gauss1(3, sg, wg, ie)
    ft = 0.0_dp
    flux = 0.0_dp
    do k = 1, 4
      do ig = 1, 3
        call quad9_edge(xe, k, sg(ig), nodes, sl, x, dxds)
        dnds = [dxds(2), -dxds(1)]            ! outward normal times ds/d(s)
        p = p_ref - grad_p*x(1)
        g = dvx_dy(iaxi, x(2))
        t(1) = -p*dnds(1) + mu*g*dnds(2)
        t(2) = -p*dnds(2)
        if (ivisc == 1) t(2) = t(2) + mu*g*dnds(1)
        wr = wg(ig)
        if (iaxi == 1) wr = wr*x(2)
        do j = 1, 3
          ft(2*nodes(j)-1:2*nodes(j)) = ft(2*nodes(j)-1:2*nodes(j)) + wr*sl(j)*t
        end do
        flux = flux + wr*abs(vx_exact(iaxi, x(2))*dnds(1))
      end do
    end do
  end subroutine traction_load

end program test_flu9q_poiseuille
