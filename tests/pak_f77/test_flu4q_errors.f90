!> Test: error returns of FLU4Q and FLU4GP, and the Gauss-point export FLU4GP.
!> Checks: clockwise (inverted), bow-tie and zero-area elements -> IERR = 1, bad IOPT -> 2,
!> bad PRM -> 3, axisymmetric element reaching r <= 0 -> 4, SKE and RE zero after an error;
!> FLU4GP: sum of weights = area (planar) and = int r dA = A * y_centroid (axisymmetric),
!> interpolated p of a linear field exact, NGP = 4 -> IERR = 2.
program test_flu4q_errors
  use pakf77_test_kit
  implicit none
  real(dp), parameter :: tol_rel = 1.0e-13_dp
  real(dp) :: xe(2,4), xbad(2,4), ue(3,4), vold(2,4), bf(2,4), prm(nprm), ske(12,12), re(12)
  real(dp) :: xg(2,9), wg(9), ug(3,9), area, ycen, err
  integer :: iopt(nopt), iok(nopt), ierr, nfail, a

  nfail = 0
  call distorted_quad(xe)
  do a = 1, 4
    ue(:,a) = [1.0_dp, 0.5_dp, 2.0_dp + 3.0_dp*xe(1,a) - xe(2,a)]
  end do
  vold = 0.0_dp
  bf = 0.0_dp
  prm = 0.0_dp
  prm(1) = 1.0_dp
  prm(2) = 0.01_dp
  iok = [1, 0, 1, 3, 1, 1, 0, 2]
  ! clockwise node order
  xbad = xe(:,[1, 4, 3, 2])
  call expect_ierr('clockwise (inverted) element', xbad, prm, iok, 1)
  ! self-intersecting (bow-tie: nodes 3 and 4 swapped)
  xbad = xe(:,[1, 2, 4, 3])
  call expect_ierr('bow-tie (self-intersecting) element', xbad, prm, iok, 1)
  ! degenerate: all nodes on one line (zero area)
  xbad = reshape([0.0_dp, 0.0_dp, 1.0_dp, 0.5_dp, 2.0_dp, 1.0_dp, 0.6_dp, 0.3_dp], [2,4])
  call expect_ierr('zero-area element (collinear nodes)', xbad, prm, iok, 1)
  ! bad options
  iopt = iok
  iopt(4) = 0
  call expect_ierr('element-size option 0', xe, prm, iopt, 2)
  iopt = iok
  iopt(8) = 1
  call expect_ierr('1 Gauss point per direction', xe, prm, iopt, 2)
  iopt = iok
  iopt(1) = 2
  call expect_ierr('convection option 2', xe, prm, iopt, 2)
  ! bad parameters
  prm(2) = 0.0_dp
  call expect_ierr('viscosity 0', xe, prm, iok, 3)
  prm(2) = 0.01_dp
  prm(3) = -1.0_dp
  call expect_ierr('negative time step', xe, prm, iok, 3)
  prm(3) = 0.0_dp
  ! axisymmetric element below the axis
  iopt = iok
  iopt(2) = 1
  xbad = xe
  xbad(2,:) = xe(2,:) - 1.0_dp
  call expect_ierr('axisymmetric element crossing r = 0', xbad, prm, iopt, 4)
  ! FLU4GP
  area = 0.5_dp*((xe(1,3) - xe(1,1))*(xe(2,4) - xe(2,2)) - (xe(2,3) - xe(2,1))*(xe(1,4) - xe(1,2)))
  call flu4gp(xe, ue, 0, 3, xg, wg, ug, ierr)
  err = abs(sum(wg) - area)/area + real(abs(ierr), dp)
  call check_le('FLU4GP 3x3 planar: |sum WG - area|/area', err, tol_rel, nfail)
  err = maxval(abs(ug(3,:) - (2.0_dp + 3.0_dp*xg(1,:) - xg(2,:))))
  call check_le('FLU4GP: interpolated linear p exact at Gauss points [Pa]', err, tol_rel*10, nfail)
  ycen = centroid_y(xe)
  call flu4gp(xe, ue, 1, 2, xg, wg, ug, ierr)
  err = abs(sum(wg) - area*ycen)/(area*ycen) + real(abs(ierr), dp)
  call check_le('FLU4GP 2x2 axisymmetric: |sum WG - A y_c|/(A y_c)', err, tol_rel, nfail)
  call flu4gp(xe, ue, 0, 4, xg, wg, ug, ierr)
  call check_le('FLU4GP with NGP = 4 returns IERR = 2', real(abs(ierr - 2), dp), 0.0_dp, nfail)
  call finish_checks(nfail)

contains

  !> Call FLU4Q and check the expected error code and zeroed outputs.
  subroutine expect_ierr(what, xe, prm, iopt, iexp)
    character(len=*), intent(in) :: what   !< description of the bad input
    real(dp), intent(in) :: xe(2,4)        !< node coordinates [m]
    real(dp), intent(in) :: prm(8)         !< FLU4Q parameters
    integer, intent(in) :: iopt(8)         !< FLU4Q options
    integer, intent(in) :: iexp            !< expected IERR
    call flu4q(xe, ue, vold, fixed_mesh, bf, prm, iopt, ske, re, ierr)
    write(*,'(a,i2,a,i2)') what//': IERR =', ierr, ', expected', iexp
    call check_le(what//': |IERR - expected| + max|SKE| + max|RE|', &
                  real(abs(ierr - iexp), dp) + maxval(abs(ske)) + maxval(abs(re)), 0.0_dp, nfail)
  end subroutine expect_ierr

  !> y coordinate of the centroid of a quadrilateral (two triangles 1-2-3 and 1-3-4).
  real(dp) function centroid_y(xe)
    real(dp), intent(in) :: xe(2,4)   !< node coordinates [m]
    real(dp) :: a1, a2
    a1 = 0.5_dp*((xe(1,2) - xe(1,1))*(xe(2,3) - xe(2,1)) - (xe(2,2) - xe(2,1))*(xe(1,3) - xe(1,1)))
    a2 = 0.5_dp*((xe(1,3) - xe(1,1))*(xe(2,4) - xe(2,1)) - (xe(2,3) - xe(2,1))*(xe(1,4) - xe(1,1)))
    centroid_y = (a1*(xe(2,1) + xe(2,2) + xe(2,3)) + a2*(xe(2,1) + xe(2,3) + xe(2,4)))/(3.0_dp*(a1 + a2))
  end function centroid_y

end program test_flu4q_errors
