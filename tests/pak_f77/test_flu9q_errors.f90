!> Test: error returns of FLU9Q (documented in its header), and the Gauss-point export FLU9GP.
!> FLU9Q checks: clockwise (inverted) element
!> and a curved element whose midside node is pulled across the opposite side (det J < 0 inside)
!> -> IERR = 1; convection/geometry/viscous option 2 and a FLU4Q-only option (stabilisation,
!> IOPT(5) = 1, reserved here) -> 2; viscosity 0, negative density, negative time step -> 3;
!> axisymmetric element reaching r <= 0 -> 4; SKE and RE zero after every error (no partial
!> results); the valid element gives IERR = 0 and a non-zero residual (the calls are live).
!> FLU9GP checks (straight-sided distorted element): sum of weights = area (shoelace formula,
!> planar) and = int r dA = A y_c (axisymmetric, y_c the polygon centroid); interpolated quadratic
!> velocity and linear pressure exact at the Gauss points (round-off, tol 1e-13 relative); IERR = 1
!> for the inverted and 4 for the axis-crossing element.
program test_flu9q_errors
  use pakf77_test_kit, only: dp, check_le, straight_quad9, finish_checks, quad_area_moment
  use pak_kernels, only: flu9q, flu9gp
  implicit none
  real(dp) :: xe(2,9), xbad(2,9), ve(2,9), pe(3), z(2,9), prm(8), pok(8), ske(21,21), re(21)
  real(dp) :: xg(2,9), wg(9), ug(3,9)
  integer :: iopt(8), iok(8), ierr, nfail, a

  nfail = 0
  call straight_quad9(xe)
  do a = 1, 9
    ve(:,a) = [1.0_dp + 0.2_dp*xe(2,a), 0.5_dp - 0.1_dp*xe(1,a)]
  end do
  pe = [2.0_dp, 3.0_dp, -1.0_dp]
  z = 0.0_dp
  pok = 0.0_dp
  pok(1:3) = [1.0_dp, 0.01_dp, 0.1_dp]
  iok = 0
  iok(1:3) = [1, 0, 1]
  call flu9q(xe, ve, pe, z, z, z, pok, iok, ske, re, ierr)
  call check_le('valid element: IERR = 0 and max|RE| > 0 (measured |IERR| + (max|RE| == 0))', &
                real(abs(ierr), dp) + merge(1.0_dp, 0.0_dp, maxval(abs(re)) == 0.0_dp), 0.0_dp, nfail)
  ! clockwise node order: mirror x (corners, midsides and centre keep their roles)
  xbad = xe
  xbad(1,:) = -xe(1,:)
  call expect_ierr('clockwise (inverted) element', xbad, pok, iok, 1)
  ! midside node 5 pulled across the element: the map folds
  xbad = xe
  xbad(:,5) = xe(:,7) + 0.3_dp*(xe(:,7) - xe(:,5))
  call expect_ierr('curved element folded by its midside node', xbad, pok, iok, 1)
  do a = 1, 3
    iopt = iok
    iopt(a) = 2
    call expect_ierr('option IOPT(k) = 2, k = 1..3', xe, pok, iopt, 2)
  end do
  iopt = iok
  iopt(5) = 1
  call expect_ierr('reserved IOPT(5) = 1 (FLU4Q''s stabilisation)', xe, pok, iopt, 2)
  prm = pok
  prm(2) = 0.0_dp
  call expect_ierr('viscosity 0', xe, prm, iok, 3)
  prm = pok
  prm(1) = -1.0_dp
  call expect_ierr('negative density', xe, prm, iok, 3)
  prm = pok
  prm(3) = -1.0_dp
  call expect_ierr('negative time step', xe, prm, iok, 3)
  iopt = iok
  iopt(2) = 1
  xbad = xe
  xbad(2,:) = xe(2,:) - 1.0_dp
  call expect_ierr('axisymmetric element crossing r = 0', xbad, pok, iopt, 4)
  call check_gauss_points(xe, nfail)
  call flu9gp(xbad, ve, pe, 1, xg, wg, ug, ierr)
  call check_le('FLU9GP, axisymmetric element crossing r = 0: |IERR - 4|', real(abs(ierr - 4), dp), &
                0.0_dp, nfail)
  xbad = xe
  xbad(1,:) = -xe(1,:)
  call flu9gp(xbad, ve, pe, 0, xg, wg, ug, ierr)
  call check_le('FLU9GP, clockwise element: |IERR - 1|', real(abs(ierr - 1), dp), 0.0_dp, nfail)
  call finish_checks(nfail)

contains

  !> FLU9GP on the valid element: weights against the area and int r dA, interpolation exactness.
  subroutine check_gauss_points(xe, nfail)
    real(dp), intent(in) :: xe(2,9)        !< straight-sided element [m]
    integer, intent(inout) :: nfail        !< failure counter
    real(dp), parameter :: tol_rel = 1.0e-13_dp
    real(dp) :: vq(2,9), pq(3), xg(2,9), wg(9), ug(3,9), area, moment(2), ry, err
    integer :: k, ierr
    call quad_area_moment(xe(:,1:4), area, moment)
    ry = moment(2)
    do k = 1, 9
      vq(:,k) = [0.3_dp + xe(1,k)**2 - 0.5_dp*xe(1,k)*xe(2,k), -1.0_dp + 0.7_dp*xe(2,k)**2]
    end do
    pq = [2.0_dp, 3.0_dp, -1.0_dp]
    call flu9gp(xe, vq, pq, 0, xg, wg, ug, ierr)
    err = abs(sum(wg) - area)/area + real(abs(ierr), dp)
    call check_le('FLU9GP planar: |sum WG - area|/area', err, tol_rel, nfail)
    err = maxval(abs(ug(1,:) - (0.3_dp + xg(1,:)**2 - 0.5_dp*xg(1,:)*xg(2,:)))) &
        + maxval(abs(ug(2,:) - (-1.0_dp + 0.7_dp*xg(2,:)**2))) &
        + maxval(abs(ug(3,:) - (2.0_dp + 3.0_dp*(xg(1,:) - xe(1,9)) - (xg(2,:) - xe(2,9)))))
    call check_le('FLU9GP: interpolated quadratic v and linear p exact at the Gauss points', err, &
                  10*tol_rel, nfail)
    call flu9gp(xe, vq, pq, 1, xg, wg, ug, ierr)
    err = abs(sum(wg) - ry)/ry + real(abs(ierr), dp)
    call check_le('FLU9GP axisymmetric: |sum WG - A y_c|/(A y_c)', err, tol_rel, nfail)
  end subroutine check_gauss_points

  !> Call FLU9Q and check the expected error code and zeroed outputs.
  subroutine expect_ierr(what, xe, prm, iopt, iexp)
    character(len=*), intent(in) :: what   !< description of the bad input
    real(dp), intent(in) :: xe(2,9)        !< node coordinates [m]
    real(dp), intent(in) :: prm(8)         !< parameters
    integer, intent(in) :: iopt(8)         !< options
    integer, intent(in) :: iexp            !< expected IERR
    call flu9q(xe, ve, pe, z, z, z, prm, iopt, ske, re, ierr)
    write(*,'(a,i2,a)', advance='no') 'IERR =', ierr, ' '
    call check_le(what//': |IERR - expected| + max|SKE| + max|RE|', &
                  real(abs(ierr - iexp), dp) + maxval(abs(ske)) + maxval(abs(re)), 0.0_dp, nfail)
  end subroutine expect_ierr

end program test_flu9q_errors
