!> Test: biquadratic shape functions SHP9Q and the isoparametric 9-node Jacobian JAC9Q.
!> Checks, with their references: partition of unity (sum N_a = 1, sum dN_a/dxi = 0, exact);
!> N_a(x_b) = delta_ab at the nine nodes (VTK_BIQUADRATIC_QUAD positions); dN/dxi against central
!> differences of N (error O(step^2) = 1e-12 plus round-off, tol 1e-9); physical gradients of a
!> quadratic field on the straight-sided distorted element (bilinear map: P2 is in the mapped Q2
!> space, gradient exact to round-off) and of a linear field on the curved element (P1 in the space);
!> 3x3 Gauss sum of w det J = element area (straight: shoelace formula; curved: the contour integral
!> of x dy along the three-node parabolic sides, a cubic in s, exact with 3 points); det J > 0 at
!> all 3x3 Gauss points of the curved test element; JAC9Q flags an inverted element (IERR = 1).
program test_pakf77_shape9
  use pakf77_test_kit, only: dp, check_le, straight_quad9, curved_quad9, quad9_edge, stop_on_ierr, finish_checks
  use pak_kernels, only: shp9q, jac9q, gauss1
  implicit none
  real(dp), parameter :: tol_round = 1.0e-13_dp   ! round-off level checks
  real(dp), parameter :: fd_step = 1.0e-6_dp      ! reference-coordinate FD step
  real(dp), parameter :: tol_fd = 1.0e-9_dp       ! central FD: O(step^2) + round-off/step
  real(dp), parameter :: xin(9) = [-1.0_dp, 1.0_dp, 1.0_dp, -1.0_dp, 0.0_dp, 1.0_dp, 0.0_dp, -1.0_dp, 0.0_dp]
  real(dp), parameter :: etn(9) = [-1.0_dp, -1.0_dp, 1.0_dp, 1.0_dp, -1.0_dp, 0.0_dp, 1.0_dp, 0.0_dp, 0.0_dp]
  real(dp), parameter :: pts(2,4) = reshape([0.3_dp, -0.7_dp, -0.55_dp, 0.2_dp, 0.9_dp, 0.85_dp, &
                                             -1.0_dp, 0.4_dp], [2,4])
  real(dp) :: xs(2,9), xc(2,9), sn(9), dnxi(2,9), dnx(2,9), snp(9), snm(9), dd(2,9), detj
  real(dp) :: phi(9), xq, yq, xg(3), wg(3), area, wsum, x(2), dxds(2), sl(3), e, dmin
  integer :: a, b, ip, k, ig, ierr, nfail, nodes(3)

  nfail = 0
  call straight_quad9(xs)
  call curved_quad9(xc)
  ! --- partition of unity, Kronecker property, FD of the reference derivatives
  e = 0.0_dp
  do ip = 1, size(pts, 2)
    call shp9q(pts(1,ip), pts(2,ip), sn, dnxi)
    e = max(e, abs(sum(sn) - 1.0_dp), maxval(abs(sum(dnxi, dim=2))))
  end do
  call check_le('partition of unity: |sum N - 1|, |sum dN/dxi| (ref 0)', e, tol_round, nfail)
  e = 0.0_dp
  do b = 1, 9
    call shp9q(xin(b), etn(b), sn, dnxi)
    do a = 1, 9
      e = max(e, abs(sn(a) - merge(1.0_dp, 0.0_dp, a == b)))
    end do
  end do
  call check_le('N_a(x_b) = delta_ab at the 9 VTK_BIQUADRATIC_QUAD nodes', e, tol_round, nfail)
  e = 0.0_dp
  do ip = 1, size(pts, 2)
    call shp9q(pts(1,ip), pts(2,ip), sn, dnxi)
    call shp9q(pts(1,ip) + fd_step, pts(2,ip), snp, dd)
    call shp9q(pts(1,ip) - fd_step, pts(2,ip), snm, dd)
    e = max(e, maxval(abs((snp - snm)/(2.0_dp*fd_step) - dnxi(1,:))))
    call shp9q(pts(1,ip), pts(2,ip) + fd_step, snp, dd)
    call shp9q(pts(1,ip), pts(2,ip) - fd_step, snm, dd)
    e = max(e, maxval(abs((snp - snm)/(2.0_dp*fd_step) - dnxi(2,:))))
  end do
  call check_le('dN/dxi, dN/deta vs central FD of N (ref FD, O(step^2))', e, tol_fd, nfail)
  ! --- phi = 1 + 2x - 3y + 0.7x^2 - 1.1xy + 0.4y^2 on the straight-sided distorted element
  phi = 1.0_dp + 2.0_dp*xs(1,:) - 3.0_dp*xs(2,:) + 0.7_dp*xs(1,:)**2 - 1.1_dp*xs(1,:)*xs(2,:) &
        + 0.4_dp*xs(2,:)**2
  e = 0.0_dp
  do ip = 1, size(pts, 2)
    call shp9q(pts(1,ip), pts(2,ip), sn, dnxi)
    call jac9q(xs, dnxi, dnx, detj, ierr)
    call stop_on_ierr(ierr, 'JAC9Q')
    xq = sum(sn*xs(1,:))
    yq = sum(sn*xs(2,:))
    e = max(e, abs(sum(dnx(1,:)*phi) - (2.0_dp + 1.4_dp*xq - 1.1_dp*yq)), &
               abs(sum(dnx(2,:)*phi) - (-3.0_dp - 1.1_dp*xq + 0.8_dp*yq)), &
               abs(sum(sn*phi) - (1.0_dp + 2.0_dp*xq - 3.0_dp*yq + 0.7_dp*xq**2 - 1.1_dp*xq*yq &
                                  + 0.4_dp*yq**2)))
  end do
  call check_le('quadratic field, straight distorted element: value and gradient error (ref exact)', &
                e, 10*tol_round, nfail)
  ! --- phi = 2 - 3x + 5y on the curved element
  phi = 2.0_dp - 3.0_dp*xc(1,:) + 5.0_dp*xc(2,:)
  e = 0.0_dp
  do ip = 1, size(pts, 2)
    call shp9q(pts(1,ip), pts(2,ip), sn, dnxi)
    call jac9q(xc, dnxi, dnx, detj, ierr)
    call stop_on_ierr(ierr, 'JAC9Q')
    e = max(e, abs(sum(dnx(1,:)*phi) + 3.0_dp), abs(sum(dnx(2,:)*phi) - 5.0_dp))
  end do
  call check_le('linear field, curved element: gradient error (ref exact)', e, 10*tol_round, nfail)
  ! --- area: 3x3 Gauss of det J against the shoelace / contour-integral areas
  call gauss1(3, xg, wg, ierr)
  call stop_on_ierr(ierr, 'JAC9Q')
  area = 0.0_dp
  do k = 1, 4
    area = area + 0.5_dp*(xs(1,k)*xs(2,mod(k,4)+1) - xs(1,mod(k,4)+1)*xs(2,k))
  end do
  call check_le('straight element: sum w det J - shoelace area (rel.)', &
                abs(gauss_area(xs, dmin) - area)/area, tol_round, nfail)
  area = 0.0_dp
  do k = 1, 4
    do ig = 1, 3
      call quad9_edge(xc, k, xg(ig), nodes, sl, x, dxds)
      area = area + wg(ig)*x(1)*dxds(2)
    end do
  end do
  wsum = gauss_area(xc, dmin)
  write(*,'(a,f10.6,a,es10.3,a)') 'curved element: area ', area, ' m^2, smallest det J at a Gauss point ', &
    dmin, ' m^2'
  call check_le('curved element: sum w det J - contour integral of x dy (rel.)', abs(wsum - area)/area, &
                tol_round, nfail)
  call check_le('curved element: det J > 0 at every Gauss point (measured: -min det J)', -dmin, 0.0_dp, &
                nfail)
  ! --- an inverted element (corners clockwise) is refused
  xs(1,:) = -xs(1,:)
  call shp9q(0.1_dp, 0.2_dp, sn, dnxi)
  call jac9q(xs, dnxi, dnx, detj, ierr)
  call check_le('mirrored (clockwise) element: JAC9Q IERR = 1, det J = 0', &
                real(abs(ierr - 1), dp) + abs(detj), 0.0_dp, nfail)
  call finish_checks(nfail)

contains

  !> Sum of w det J over the 3x3 Gauss points (the element area), and the smallest det J.
  real(dp) function gauss_area(xe, detmin)
    real(dp), intent(in) :: xe(2,9)     !< node coordinates [m]
    real(dp), intent(out) :: detmin     !< smallest det J at the Gauss points [m^2]
    real(dp) :: x1(3), w1(3), s9(9), d9(2,9), dx9(2,9), dj
    integer :: i, j, ie
    call gauss1(3, x1, w1, ie)
    gauss_area = 0.0_dp
    detmin = huge(1.0_dp)
    do i = 1, 3
      do j = 1, 3
        call shp9q(x1(i), x1(j), s9, d9)
        call jac9q(xe, d9, dx9, dj, ie)
        call stop_on_ierr(ie, 'JAC9Q')
        gauss_area = gauss_area + w1(i)*w1(j)*dj
        detmin = min(detmin, dj)
      end do
    end do
  end function gauss_area

end program test_pakf77_shape9
