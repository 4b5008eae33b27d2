!> Purpose: the edge pressure load of interface_pressure (the follower correction of the FSI
!> interface pressure), against closed-form values and finite differences.
!> References:
!>  1. planar edge of length L, uniform p: f_a = f_b = -p L / 2 n (n the outward unit normal),
!>     the trapezoidal share of the resultant -p L n; tolerance 1e-14 relative;
!>  2. linear p on a planar edge: f_a = -L n (2 p_a + p_b) / 6, f_b = -L n (p_a + 2 p_b) / 6
!>     (int N_i N_j ds = L (1 + delta_ij) / 6); 1e-14;
!>  3. uniform p on the closed meridian of a body of revolution (a half circle from axis to
!>     axis, 32 edges, axisymmetric weights): the axial resultant -p int n_x r ds vanishes
!>     (the pressure on a closed body has no resultant) and the radial nodal forces sum to
!>     -p int n_y r ds = -p A_meridian (the meridian area, here the inscribed polygon's);
!>     tolerance 1e-12 relative to p R^2;
!>  4. the derivatives dfdx, dfdp against central differences (step 1e-7 of the size), planar
!>     and axisymmetric, for a skewed edge with unequal pressures; 1e-6 relative.
program test_interface_pressure
  use pakfsi_kinds, only: dp
  use api_test_kit, only: check_report, finish_checks
  use interface_pressure, only: edge_pressure_load
  implicit none
  real(dp), parameter :: pi = 3.14159265358979323846_dp
  integer :: nfail
  nfail = 0
  call check_uniform_planar()
  call check_linear_planar()
  call check_closed_meridian()
  call check_derivatives(.false.)
  call check_derivatives(.true.)
  call finish_checks('test_interface_pressure', nfail)

contains

  !> Check 1: uniform p on a planar edge.
  subroutine check_uniform_planar()
    real(dp) :: x(2, 2), f(2, 2), dfdx(2, 2, 2, 2), dfdp(2, 2, 2), n(2), len, p
    x = reshape([1.0_dp, 2.0_dp, 4.0_dp, 6.0_dp], [2, 2])
    p = 3.0e2_dp
    len = norm2(x(:, 2) - x(:, 1))
    n = [x(2, 2) - x(2, 1), x(1, 1) - x(1, 2)] / len
    call edge_pressure_load(x, [p, p], .false., f, dfdx, dfdp)
    call check_report('uniform p, planar edge: f_a = f_b = -p L n / 2', &
         maxval(abs(f - spread(-0.5_dp * p * len * n, 2, 2))) / (p * len), 1.0e-14_dp, nfail)
  end subroutine check_uniform_planar

  !> Check 2: linear p on a planar edge.
  subroutine check_linear_planar()
    real(dp) :: x(2, 2), f(2, 2), dfdx(2, 2, 2, 2), dfdp(2, 2, 2), n(2), len, p(2), want(2, 2)
    x = reshape([0.0_dp, 0.0_dp, 3.0_dp, -4.0_dp], [2, 2])
    p = [1.0e2_dp, -5.0e2_dp]
    len = 5.0_dp
    n = [x(2, 2) - x(2, 1), x(1, 1) - x(1, 2)] / len
    call edge_pressure_load(x, p, .false., f, dfdx, dfdp)
    want(:, 1) = -len * n * (2.0_dp * p(1) + p(2)) / 6.0_dp
    want(:, 2) = -len * n * (p(1) + 2.0_dp * p(2)) / 6.0_dp
    call check_report('linear p, planar edge: consistent nodal loads', &
         maxval(abs(f - want)) / (maxval(abs(p)) * len), 1.0e-14_dp, nfail)
  end subroutine check_linear_planar

  !> Check 3: uniform p on a half-circle meridian (axis to axis, counter-clockwise from angle 0).
  subroutine check_closed_meridian()
    integer, parameter :: nseg = 32
    real(dp), parameter :: radius = 2.0_dp, cx = 5.0_dp, p = 7.0_dp
    real(dp) :: x(2, 0:nseg), f(2, 2), dfdx(2, 2, 2, 2), dfdp(2, 2, 2), total(2), area
    integer :: k
    do k = 0, nseg
       x(:, k) = [cx + radius * cos(pi * k / nseg), radius * sin(pi * k / nseg)]
    end do
    x(2, [0, nseg]) = 0.0_dp
    total = 0.0_dp
    area = 0.0_dp
    do k = 1, nseg
       call edge_pressure_load(x(:, k - 1:k), [p, p], .true., f, dfdx, dfdp)
       total = total + sum(f, dim=2)
       ! int n_y r ds over the edge = int r dx_tangent... = (x_a - x_b) (y_a + y_b) / 2
       area = area + 0.5_dp * (x(1, k - 1) - x(1, k)) * (x(2, k - 1) + x(2, k))
    end do
    call check_report('uniform p, closed meridian: no axial resultant', abs(total(1)) / (p * radius**2), &
         1.0e-12_dp, nfail)
    call check_report('uniform p, closed meridian: radial sum -p A', abs(total(2) + p * area) / &
         (p * radius**2), 1.0e-12_dp, nfail)
  end subroutine check_closed_meridian

  !> Check 4: dfdx and dfdp against central differences.
  subroutine check_derivatives(axisymmetric)
    logical, intent(in) :: axisymmetric  !< weights r = y
    real(dp), parameter :: rel_step = 1.0e-7_dp
    real(dp) :: x(2, 2), p(2), f(2, 2), dfdx(2, 2, 2, 2), dfdp(2, 2, 2), fp(2, 2), fm(2, 2), &
         d4(2, 2, 2, 2), d3(2, 2, 2), xs(2, 2), ps(2), h, err_x, err_p, scale
    integer :: c, k, j
    x = reshape([1.0e-6_dp, 0.5e-6_dp, 1.7e-6_dp, 1.3e-6_dp], [2, 2])
    p = [-9.0e2_dp, -6.5e2_dp]
    call edge_pressure_load(x, p, axisymmetric, f, dfdx, dfdp)
    h = rel_step * 1.0e-6_dp
    do k = 1, 2
       do c = 1, 2
          xs = x
          xs(c, k) = x(c, k) + h
          call edge_pressure_load(xs, p, axisymmetric, fp, d4, d3)
          xs(c, k) = x(c, k) - h
          call edge_pressure_load(xs, p, axisymmetric, fm, d4, d3)
          err_x = maxval(abs((fp - fm) / (2.0_dp * h) - dfdx(:, :, c, k)))
          scale = maxval(abs(dfdx))
          call check_report(merge('axisym', 'planar', axisymmetric)//' dfdx column (comp, node) = ('// &
               achar(48 + c)//', '//achar(48 + k)//') vs central differences', err_x / scale, &
               1.0e-6_dp, nfail)
       end do
    end do
    do j = 1, 2
       ps = p
       h = rel_step * maxval(abs(p))
       ps(j) = p(j) + h
       call edge_pressure_load(x, ps, axisymmetric, fp, d4, d3)
       ps(j) = p(j) - h
       call edge_pressure_load(x, ps, axisymmetric, fm, d4, d3)
       err_p = maxval(abs((fp - fm) / (2.0_dp * h) - dfdp(:, :, j)))
       call check_report(merge('axisym', 'planar', axisymmetric)//' dfdp column '//achar(48 + j)// &
            ' vs central differences', err_p / maxval(abs(dfdp)), 1.0e-6_dp, nfail)
    end do
  end subroutine check_derivatives
end program test_interface_pressure
