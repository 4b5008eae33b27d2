!> Test: bilinear shape functions SHP4Q, Gauss rules GAUSS1 and the physical derivatives of JAC4Q.
!> Checks: partition of unity, N_a(x_b) = delta_ab, exact gradient and zero Hessian of a linear
!> field on a distorted quad, exact derivatives of x*y on a rectangle, physical second derivatives
!> against central differences of the first derivatives on a distorted quad, Gauss rules exact to
!> degree 2n-1, sum of Gauss weights = element area.
program test_pakf77_shape
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_round = 1.0e-13_dp   ! round-off level checks
  real(dp), parameter :: fd_step = 1.0e-5_dp      ! reference-coordinate FD step
  real(dp), parameter :: tol_fd = 1.0e-8_dp       ! FD of second derivatives: O(step^2)+round-off
  real(dp), parameter :: xin(4) = [-1.0_dp, 1.0_dp, 1.0_dp, -1.0_dp]
  real(dp), parameter :: etn(4) = [-1.0_dp, -1.0_dp, 1.0_dp, 1.0_dp]
  real(dp), parameter :: pts(2,3) = reshape([0.3_dp, -0.7_dp, -0.55_dp, 0.2_dp, 0.9_dp, 0.85_dp], [2,3])
  real(dp) :: xe(2,4), xr(2,4), sn(4), dnxi(2,4), d2nxi(3,4), dnx(2,4), d2nx(3,4), detj
  real(dp) :: snp(4), dnxip(2,4), dnxp(2,4), snm(4), dnxim(2,4), dnxm(2,4), d2dum(3,4), detd
  real(dp) :: xj(2,2), fdd(2), hes(2,2), coef(3), phi(4), xg(3), wg(3), area, wsum, xq, yq
  real(dp) :: e1, e2, e3, e4, e5, efd, scl
  integer :: a, b, ip, ierr, nfail, ng, k, ig, jg

  nfail = 0
  call distorted_quad(xe)
  ! --- partition of unity and Kronecker property
  e1 = 0.0_dp
  do ip = 1, 3
    call shp4q(pts(1,ip), pts(2,ip), sn, dnxi, d2nxi)
    e1 = max(e1, abs(sum(sn) - 1.0_dp), maxval(abs(sum(dnxi, dim=2))), maxval(abs(sum(d2nxi, dim=2))))
  end do
  call check_le('partition of unity: |sum N - 1|, |sum dN|, |sum d2N| (ref 0)', e1, tol_round, nfail)
  e2 = 0.0_dp
  do b = 1, 4
    call shp4q(xin(b), etn(b), sn, dnxi, d2nxi)
    do a = 1, 4
      e2 = max(e2, abs(sn(a) - merge(1.0_dp, 0.0_dp, a == b)))
    end do
  end do
  call check_le('N_a(x_b) = delta_ab: max deviation', e2, tol_round, nfail)
  ! --- linear field phi = 2 - 3x + 5y on the distorted quad: grad (-3, 5), Hessian 0
  coef = [2.0_dp, -3.0_dp, 5.0_dp]
  phi = coef(1) + coef(2)*xe(1,:) + coef(3)*xe(2,:)
  e3 = 0.0_dp
  e4 = 0.0_dp
  do ip = 1, 3
    call shp4q(pts(1,ip), pts(2,ip), sn, dnxi, d2nxi)
    call jac4q(xe, dnxi, d2nxi, dnx, d2nx, detj, ierr)
    call require_ok(ierr)
    e3 = max(e3, abs(sum(dnx(1,:)*phi) - coef(2)), abs(sum(dnx(2,:)*phi) - coef(3)))
    e4 = max(e4, maxval(abs(matmul(d2nx, phi))))
  end do
  call check_le('linear field on distorted quad: gradient error (ref exact)', e3, tol_round*10, nfail)
  call check_le('linear field on distorted quad: |Hessian| (ref 0) [1/m^2]', e4, tol_round*10, nfail)
  ! --- phi = x*y on the rectangle [0.5,2] x [1,1.75]: grad (y, x), phi_xx = phi_yy = 0, phi_xy = 1
  xr = reshape([0.5_dp, 1.0_dp, 2.0_dp, 1.0_dp, 2.0_dp, 1.75_dp, 0.5_dp, 1.75_dp], [2,4])
  phi = xr(1,:)*xr(2,:)
  e5 = 0.0_dp
  do ip = 1, 3
    call shp4q(pts(1,ip), pts(2,ip), sn, dnxi, d2nxi)
    call jac4q(xr, dnxi, d2nxi, dnx, d2nx, detj, ierr)
    call require_ok(ierr)
    xq = sum(sn*xr(1,:))
    yq = sum(sn*xr(2,:))
    e5 = max(e5, abs(sum(dnx(1,:)*phi) - yq), abs(sum(dnx(2,:)*phi) - xq), &
             abs(sum(d2nx(1,:)*phi)), abs(sum(d2nx(2,:)*phi)), abs(sum(d2nx(3,:)*phi) - 1.0_dp))
  end do
  call check_le('x*y on a rectangle: first and second derivative error (ref exact)', e5, &
                tol_round*10, nfail)
  ! --- second derivatives vs FD of first derivatives in the reference coordinates:
  !     d(dN_a/dx_i)/dxi_k = sum_j (d2N_a/dx_i dx_j) dx_j/dxi_k
  efd = 0.0_dp
  scl = 0.0_dp
  do ip = 1, 3
    call shp4q(pts(1,ip), pts(2,ip), sn, dnxi, d2nxi)
    call jac4q(xe, dnxi, d2nxi, dnx, d2nx, detj, ierr)
    call require_ok(ierr)
    xj = matmul(xe, transpose(dnxi))
    do k = 1, 2
      if (k == 1) then
        call shp4q(pts(1,ip) + fd_step, pts(2,ip), snp, dnxip, d2nxi)
        call shp4q(pts(1,ip) - fd_step, pts(2,ip), snm, dnxim, d2nxi)
      else
        call shp4q(pts(1,ip), pts(2,ip) + fd_step, snp, dnxip, d2nxi)
        call shp4q(pts(1,ip), pts(2,ip) - fd_step, snm, dnxim, d2nxi)
      end if
      call jac4q(xe, dnxip, d2nxi, dnxp, d2dum, detd, ierr)
      call jac4q(xe, dnxim, d2nxi, dnxm, d2dum, detd, ierr)
      do a = 1, 4
        hes = reshape([d2nx(1,a), d2nx(3,a), d2nx(3,a), d2nx(2,a)], [2,2])
        fdd = (dnxp(:,a) - dnxm(:,a))/(2.0_dp*fd_step)
        efd = max(efd, maxval(abs(fdd - matmul(hes, xj(:,k)))))
        scl = max(scl, maxval(abs(hes)))
      end do
    end do
  end do
  write(*,'(a,es10.3,a)') 'largest physical second derivative on the distorted quad: ', scl, ' 1/m^2'
  call check_le('d2N/dx2 vs central FD of dN/dx on the distorted quad (rel. to max|d2N|)', &
                efd/scl, tol_fd, nfail)
  ! --- Gauss rules: exact for xi^m, m <= 2n-1; weights sum to the area
  do ng = 1, 3
    call gauss1(ng, xg, wg, ierr)
    call require_ok(ierr)
    e1 = 0.0_dp
    do k = 0, 2*ng - 1
      e1 = max(e1, abs(sum(wg(1:ng)*xg(1:ng)**k) - merge(2.0_dp/(k + 1), 0.0_dp, mod(k, 2) == 0)))
    end do
    write(*,'(a,i1,a)', advance='no') 'Gauss ', ng, ' points: '
    call check_le('int xi^m on [-1,1], m <= 2n-1 (ref 2/(m+1) or 0)', e1, tol_round, nfail)
  end do
  call gauss1(4, xg, wg, ierr)
  call check_le('GAUSS1 with 4 points returns IERR = 2', real(abs(ierr - 2), dp), 0.0_dp, nfail)
  area = 0.5_dp*((xe(1,3) - xe(1,1))*(xe(2,4) - xe(2,2)) - (xe(2,3) - xe(2,1))*(xe(1,4) - xe(1,2)))
  do ng = 2, 3
    call gauss1(ng, xg, wg, ierr)
    wsum = 0.0_dp
    do ig = 1, ng
      do jg = 1, ng
        call shp4q(xg(ig), xg(jg), sn, dnxi, d2nxi)
        call jac4q(xe, dnxi, d2nxi, dnx, d2nx, detj, ierr)
        wsum = wsum + wg(ig)*wg(jg)*detj
      end do
    end do
    write(*,'(a,i1,a,i1,a,f8.5,a)', advance='no') 'Gauss ', ng, 'x', ng, ' (area', area, ' m^2): '
    call check_le('sum w det J - area (rel.)', abs(wsum - area)/area, tol_round, nfail)
  end do
  call finish_checks(nfail)

contains

  !> Stop the test with a failure if a kernel returned an error code.
  subroutine require_ok(ierr)
    integer, intent(in) :: ierr   !< error code returned by a kernel
    if (ierr /= 0) then
      write(*,'(a,i3)') 'FAIL: kernel returned IERR =', ierr
      call exit(1)
    end if
  end subroutine require_ok

end program test_pakf77_shape
