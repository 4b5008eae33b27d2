!> Purpose: the target-shape smoothing of solid_rezone (target_smooth with rectangle_targets of
!> the mesh being smoothed, as rezone_body uses it where Laplace smoothing folds), on a grid of
!> nx x ny quads of h x h/2 in [0, 8 h] x [0, 3 h], the boundary nodes fixed, except those on
!> y = 0 (the axis), which slide along it.
!> References (the energy sum A_T |J|^2 / det J over the corners is minimal, 2 per corner, where
!> every corner is its target rectangle, and it is a barrier at det J = 0):
!>  1. the rectangular grid is left where it is (each corner its own target): moves <= 1e-12 h;
!>  2. the grid with its interior nodes displaced by a bump (x += 0.9 h sin sin: corner sines
!>     down to 0.74): corners straightened, worst sine above 0.95 after (measured 0.980; the
!>     targets are the bumped edge lengths, so the grid is not restored exactly);
!>  3. one interior node pushed 0.8 h down, through the next row (folded corners, worst sine
!>     -1): untangled, worst sine above 0.9 (measured 0.975; det J regularised);
!>  4. the nodes on the axis keep y = 0 exactly and the fixed nodes do not move.
program test_target_smooth
  use pakfsi_kinds, only: dp
  use api_test_kit, only: check_report, finish_checks
  use solid_rezone, only: target_smooth, rectangle_targets
  use quad_quality, only: worst_corner
  implicit none
  integer, parameter :: nx = 8, ny = 6
  real(dp), parameter :: h = 1.0e-6_dp, pi = 3.14159265358979323846_dp
  integer :: conn(4, nx * ny)
  real(dp) :: x_grid(2, (nx + 1) * (ny + 1)), x(2, (nx + 1) * (ny + 1))
  real(dp) :: targets(4, 4, nx * ny)
  logical :: fixed((nx + 1) * (ny + 1)), on_axis((nx + 1) * (ny + 1))
  real(dp) :: q_before
  integer :: nfail, i, j, n

  nfail = 0
  call build_grid(x_grid, conn, fixed, on_axis)

  ! 1. a rectangular grid
  x = x_grid
  call smooth(x)
  call check_report('1. rectangular grid kept (max move / h)', maxval(abs(x - x_grid)) / h, &
       1.0e-12_dp, nfail)

  ! 2. a bump in the interior
  x = x_grid
  do j = 1, ny - 1
     do i = 1, nx - 1
        n = node(i, j)
        x(1, n) = x(1, n) + 0.9_dp * h * sin(pi * i / nx) * sin(pi * j / ny)
     end do
  end do
  q_before = worst_corner(conn, x)
  print '(a,f6.3)', '      bumped grid: worst corner sine before ', q_before
  call smooth(x)
  print '(a,f6.3)', '      after ', worst_corner(conn, x)
  call check_report('2. bump straightened (0.95 - worst sine)', 0.95_dp - worst_corner(conn, x), &
       0.0_dp, nfail)
  call check_fixed('4. bump: fixed nodes kept, axis nodes on the axis', x)

  ! 3. a folded element
  x = x_grid
  n = node(4, 3)
  x(2, n) = x(2, n) - 0.8_dp * h
  q_before = worst_corner(conn, x)
  print '(a,f6.3)', '      folded grid: worst corner sine before ', q_before
  call check_report('3. the start is folded', q_before, 0.0_dp, nfail)
  call smooth(x)
  print '(a,f6.3)', '      after ', worst_corner(conn, x)
  call check_report('3. untangled (0.9 - worst sine)', 0.9_dp - worst_corner(conn, x), 0.0_dp, nfail)
  call check_fixed('4. fold: fixed nodes kept, axis nodes on the axis', x)
  call finish_checks('test_target_smooth', nfail)

contains

  !> Node number of grid point (i, j), i = 0..nx, j = 0..ny.
  pure integer function node(i, j)
    integer, intent(in) :: i, j
    node = j * (nx + 1) + i + 1
  end function node

  !> The rectangular grid, its counter-clockwise quads, fixed nodes (boundary but y = 0 inside)
  !> and axis nodes (y = 0, not the corners).
  subroutine build_grid(x, conn, fixed, on_axis)
    real(dp), intent(out) :: x(:,:)
    integer, intent(out)  :: conn(:,:)
    logical, intent(out)  :: fixed(:), on_axis(:)
    integer :: i, j, e
    do j = 0, ny
       do i = 0, nx
          x(:, node(i, j)) = [i * h, j * 0.5_dp * h]
          on_axis(node(i, j)) = j == 0 .and. i > 0 .and. i < nx
          fixed(node(i, j)) = (i == 0 .or. i == nx .or. j == ny .or. j == 0) .and. &
               .not. on_axis(node(i, j))
       end do
    end do
    e = 0
    do j = 0, ny - 1
       do i = 0, nx - 1
          e = e + 1
          conn(:, e) = [node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)]
       end do
    end do
  end subroutine build_grid

  !> target_smooth with the rectangle targets of x itself (as rezone_body does).
  subroutine smooth(x)
    real(dp), intent(inout) :: x(:,:)
    call rectangle_targets(conn, x, targets)
    call target_smooth(conn, targets, fixed, x)
  end subroutine smooth

  !> Check 4: fixed nodes at their grid places, axis nodes at y = 0 (both exactly).
  subroutine check_fixed(name, x)
    character(len=*), intent(in) :: name
    real(dp), intent(in) :: x(:,:)
    real(dp) :: err
    err = 0.0_dp
    do n = 1, size(x, 2)
       if (fixed(n)) err = max(err, maxval(abs(x(:, n) - x_grid(:, n))))
       if (on_axis(n)) err = max(err, abs(x(2, n)))
    end do
    call check_report(name, err / h, 0.0_dp, nfail)
  end subroutine check_fixed
end program test_target_smooth
