!> Test: error returns of FLU9Q (documented in its header). Checks: clockwise (inverted) element
!> and a curved element whose midside node is pulled across the opposite side (det J < 0 inside)
!> -> IERR = 1; convection/geometry/viscous option 2 and a FLU4Q-only option (stabilisation,
!> IOPT(5) = 1, reserved here) -> 2; viscosity 0, negative density, negative time step -> 3;
!> axisymmetric element reaching r <= 0 -> 4; SKE and RE zero after every error (no partial
!> results); the valid element gives IERR = 0 and a non-zero residual (the calls are live).
program test_flu9q_errors
  use pakf77_test_kit, only: dp, check_le, straight_quad9, finish_test
  use pak_kernels, only: flu9q
  implicit none
  real(dp) :: xe(2,9), xbad(2,9), ve(2,9), pe(3), z(2,9), prm(8), pok(8), ske(21,21), re(21)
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
  call finish_test(nfail)

contains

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
