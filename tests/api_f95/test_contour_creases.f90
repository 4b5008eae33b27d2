!> Purpose: unit test of contour_creases (the crease cut before a solid remesh, docs/theory.md
!> 3.9). Polylines with spacing h = 0.35 um (the 20 um cell's built spacing), width h, max arc
!> 8 h. References are exact by construction (points placed by hand):
!>  1. a circle of 64 points (r = 3.6 um): no crease; without_creases returns it unchanged;
!>  2. a half circle finely sampled (h / 10): no crease (chord / arc ratio near 1 everywhere);
!>  3. a right-angle corner (two legs of 10 points, spacing h): no crease (arc / chord <= sqrt 2);
!>  4. a straight line with a V-notch 0.4 um deep and 0.2 um wide at its mouth (the fold seen
!>     at the 24 um cell's entrance corner, docs/theory.md 3.9), two points on each flank: has_crease,
!>     one cut, the 5 points between the lips dropped (two on each flank and the tip), widest
!>     chord = the mouth 0.2 um, area = the triangle 0.2 * 0.4 / 2 = 0.04 um^2 (tol 1e-12);
!>  5. a line that crosses itself in a small curl (radius 0.3 um, 6 points, the loop 2.7 um):
!>     cut, the 8 points of the loop dropped, the cut line has no crease, its end points kept;
!>  6. the same with a curl of radius 1 um (its 6.3 um beyond the max arc): not cut;
!>  7. a notch 0.5 um wide at the mouth (> h, flank half-angle 32 deg > 19.5): not cut.
program test_contour_creases
  use pakfsi_kinds, only: dp
  use contour_creases, only: without_creases, has_crease, crease_cuts
  use api_test_kit, only: check_report, finish_checks
  implicit none
  real(dp), parameter :: h = 0.35_dp, width = h, max_arc = 8.0_dp * h
  real(dp), parameter :: pi = 3.14159265358979323846_dp
  real(dp), allocatable :: xp(:,:), xq(:,:)
  type(crease_cuts) :: cuts
  integer :: nfail, k
  nfail = 0

  ! 1. circle
  allocate (xp(2, 65))
  do k = 1, 65
     xp(:, k) = 3.6_dp * [cos(2 * pi * (k - 1) / 64.0_dp), sin(2 * pi * (k - 1) / 64.0_dp)]
  end do
  xq = without_creases(xp, width, max_arc, cuts)
  call check_report('circle: no crease found', merge(1.0_dp, 0.0_dp, has_crease(xp, width, &
       max_arc)), 0.0_dp, nfail)
  call check_report('circle: points kept', real(size(xp, 2) - size(xq, 2), dp), 0.0_dp, nfail)
  deallocate (xp)

  ! 2. finely sampled half circle
  allocate (xp(2, 321))
  do k = 1, 321
     xp(:, k) = 3.6_dp * [cos(pi * (k - 1) / 320.0_dp), sin(pi * (k - 1) / 320.0_dp)]
  end do
  call check_report('fine half circle: no crease', merge(1.0_dp, 0.0_dp, has_crease(xp, width, &
       max_arc)), 0.0_dp, nfail)
  deallocate (xp)

  ! 3. right-angle corner
  allocate (xp(2, 19))
  do k = 1, 10
     xp(:, k) = [(k - 10) * h, 0.0_dp]
  end do
  do k = 11, 19
     xp(:, k) = [0.0_dp, (k - 10) * h]
  end do
  call check_report('right-angle corner: no crease', merge(1.0_dp, 0.0_dp, has_crease(xp, &
       width, max_arc)), 0.0_dp, nfail)
  deallocate (xp)

  ! 4. V-notch 0.4 deep, 0.2 wide
  xp = notched_line(0.4_dp, 0.2_dp)
  xq = without_creases(xp, width, max_arc, cuts)
  call check_report('notch: crease found', merge(0.0_dp, 1.0_dp, has_crease(xp, width, &
       max_arc)), 0.0_dp, nfail)
  call check_report('notch: one cut', abs(cuts%n_cut - 1.0_dp), 0.0_dp, nfail)
  call check_report('notch: 5 points dropped', abs(cuts%n_dropped - 5.0_dp), 0.0_dp, nfail)
  call check_report('notch: points left', abs(size(xq, 2) - (size(xp, 2) - 5.0_dp)), 0.0_dp, &
       nfail)
  call check_report('notch: widest chord = mouth 0.2 um', abs(cuts%widest - 0.2_dp), 1.0e-12_dp, &
       nfail)
  call check_report('notch: area 0.04 um^2', abs(cuts%area - 0.04_dp), 1.0e-12_dp, nfail)
  call check_report('notch: cut line has no crease', merge(1.0_dp, 0.0_dp, has_crease(xq, &
       width, max_arc)), 0.0_dp, nfail)

  ! 5. a curl: the contour crosses itself
  xp = curled_line(0.3_dp, 6)
  xq = without_creases(xp, width, max_arc, cuts)
  call check_report('curl: crease found', merge(0.0_dp, 1.0_dp, has_crease(xp, width, max_arc)), &
       0.0_dp, nfail)
  call check_report('curl: one cut', abs(cuts%n_cut - 1.0_dp), 0.0_dp, nfail)
  call check_report('curl: 8 points dropped', abs(cuts%n_dropped - 8.0_dp), 0.0_dp, nfail)
  call check_report('curl: cut line has no crease', merge(1.0_dp, 0.0_dp, has_crease(xq, width, &
       max_arc)), 0.0_dp, nfail)
  call check_report('curl: end points kept', norm2(xq(:, 1) - xp(:, 1)) + &
       norm2(xq(:, size(xq, 2)) - xp(:, size(xp, 2))), 0.0_dp, nfail)

  ! 6. a large curl (its loop longer than max_arc)
  xp = curled_line(1.0_dp, 18)
  call check_report('large curl (loop > 8 h): not cut', merge(1.0_dp, 0.0_dp, has_crease(xp, &
       width, max_arc)), 0.0_dp, nfail)

  ! 7. a wide notch
  xp = notched_line(0.4_dp, 0.5_dp)
  call check_report('wide notch (mouth > h): not cut', merge(1.0_dp, 0.0_dp, has_crease(xp, &
       width, max_arc)), 0.0_dp, nfail)

  call finish_checks('test_contour_creases', nfail)

contains

  !> A line along x with spacing h, a V-notch of the given depth and mouth width in its middle
  !> (down into -y): the mouth's lips at x = +-mouth/2, each flank sampled at 1/3 and 2/3 of the
  !> depth, the tip on the axis x = 0 [um].
  function notched_line(depth, mouth) result(x)
    real(dp), intent(in)  :: depth, mouth
    real(dp), allocatable :: x(:,:)
    real(dp) :: xl, f
    integer :: k, n
    allocate (x(2, 0))
    xl = -0.5_dp * mouth - 6 * h
    do k = 0, 6
       x = append(x, [xl + k * h, 0.0_dp])
    end do
    do k = 1, 2
       f = k / 3.0_dp
       x = append(x, [-0.5_dp * mouth * (1 - f), -depth * f])
    end do
    x = append(x, [0.0_dp, -depth])
    do k = 2, 1, -1
       f = k / 3.0_dp
       x = append(x, [0.5_dp * mouth * (1 - f), -depth * f])
    end do
    do k = 0, 6
       x = append(x, [0.5_dp * mouth + k * h, 0.0_dp])
    end do
    n = size(x, 2)
    if (n /= 19) error stop 'notched_line: wrong count'
  end function notched_line

  !> A line along x (21 points up to the origin) that makes a counter-clockwise curl of radius r
  !> with m points (its centre drifting 0.3 um back) and leaves at 45 degrees down to the right
  !> (20 points), crossing its incoming part [um].
  function curled_line(r, m) result(x)
    real(dp), intent(in)  :: r
    integer, intent(in)   :: m
    real(dp), allocatable :: x(:,:)
    real(dp) :: a, p(2)
    integer :: k
    allocate (x(2, 0))
    do k = -20, 0
       x = append(x, [k * h, 0.0_dp])
    end do
    do k = 1, m
       a = -0.5_dp * pi + 2 * pi * k / real(m + 1, dp)
       x = append(x, [r * cos(a) - 0.3_dp * k / m, r + r * sin(a)])
    end do
    p = x(:, size(x, 2))
    do k = 1, 20
       x = append(x, p + k * h * [1.0_dp, -1.0_dp] / sqrt(2.0_dp))
    end do
  end function curled_line

  !> The points x with p appended.
  function append(x, p) result(y)
    real(dp), intent(in)  :: x(:,:), p(2)
    real(dp), allocatable :: y(:,:)
    allocate (y(2, size(x, 2) + 1))
    y(:, :size(x, 2)) = x
    y(:, size(x, 2) + 1) = p
  end function append
end program test_contour_creases
