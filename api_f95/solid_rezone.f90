!> Purpose: rezoning of a solid's Lagrangian mesh in its current configuration (*SOLID REZONE;
!> docs/theory.md, "Solid rezoning"), for cells stretched many-fold along a capillary.
!>
!> The mesh keeps its nodes and elements; only where the nodes sit changes: the contour nodes
!> are redistributed along the current contour polyline (spacing from a monitor that grows with
!> the contour's curvature, so the caps stay finer than the straight flanks), the interior nodes
!> are smoothed (Laplace, Jacobi sweeps; nodes on the axis slide along it), and at every new node
!> the material (reference) coordinates X and the velocity are interpolated from the old mesh:
!> bilinearly in the old element that holds the node, linearly along the old contour segment for
!> contour nodes. The body then carries x0 := X(new nodes) and u := x_new - x0, so the element
!> kinematics (F = dx/dX) and the incompressibility constraint continue from the same material
!> state. Valid for the backward-Euler solid (no stored force of the step's start) and for
!> materials without history variables (neo-Hookean, Kelvin-Voigt); the element pressures are
!> kept per element.
module solid_rezone
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh
  use solid_problem, only: solid_body
  use solid_meshes, only: contour_closed
  use point_location, only: bucket_grid, build_bucket_grid, locate_point, interpolate_nodal
  implicit none
  private
  public :: contour_stretch, worst_corner_now, rezone_body

  !> Jacobi sweeps of the interior smoothing, tried in turn until no element folds.
  integer, parameter :: smoothing_sweeps(4) = [300, 60, 12, 3]
  !> Fractions of the contour nodes' move to their equidistributed places, tried in turn.
  real(dp), parameter :: contour_blends(3) = [1.0_dp, 0.5_dp, 0.25_dp]
  real(dp), parameter :: curvature_weight = 3.0_dp !< monitor 1 + w kappa h_mean
  integer, parameter :: monitor_passes = 2         !< neighbour averages of the monitor

contains

  !> Longest contour segment over the mean one, in the current configuration [-].
  function contour_stretch(body) result(ratio)
    type(solid_body), intent(in) :: body  !< the body
    real(dp) :: ratio
    real(dp), allocatable :: xc(:,:), seg(:)
    allocate (xc(2, size(body%mesh%contour)), seg(size(body%mesh%contour) - 1))
    xc = contour_positions(body)
    seg = segment_lengths(xc)
    ratio = maxval(seg) / (sum(seg) / size(seg))
  end function contour_stretch

  !> Smallest sine of a corner angle of the body's current mesh [-] (negative: a folded corner).
  function worst_corner_now(body) result(q)
    type(solid_body), intent(in) :: body  !< the body
    real(dp) :: q
    q = worst_corner(body%mesh%conn, body%mesh%x0 + body%u)
  end function worst_corner_now

  !> Rezone body (its state at the end of a converged step: u = u_t, v = v_t). ok = .false.
  !> (body unchanged) when every try folds an element corner worse than the old mesh did, or a
  !> new node lies in no old element; why says which.
  subroutine rezone_body(body, move_contour, ok, why)
    type(solid_body), intent(inout) :: body  !< x0, u, u_t, v, v_t replaced
    logical, intent(in)             :: move_contour  !< redistribute the contour nodes too (else
                                                     !< only the interior: the volume is kept)
    logical, intent(out)            :: ok    !< rezoned
    character(len=*), intent(out)   :: why   !< reason when not rezoned
    real(dp), allocatable :: x_old(:,:), x_new(:,:), x_contour(:,:), mat_new(:,:), v_new(:,:)
    logical, allocatable :: on_contour(:)
    real(dp) :: quality_old(2)  ! worst corner of the old mesh: current, material
    integer :: nn, k, ib
    nn = body%mesh%nnode
    allocate (x_old(2, nn), x_new(2, nn), x_contour(2, nn), on_contour(nn), mat_new(2, nn), &
         v_new(2, nn))
    x_old = body%mesh%x0 + body%u
    x_new = x_old
    on_contour = .false.
    on_contour(body%mesh%contour) = .true.
    quality_old = [worst_corner(body%mesh%conn, x_old), worst_corner(body%mesh%conn, body%mesh%x0)]
    ! A smaller move of the contour nodes, or fewer sweeps, where the full ones fold an element
    ! corner of the current mesh or of its image in the material (reference) coordinates.
    ok = .false.
    why = 'the smoothed mesh would fold an element corner'
    tries: do ib = 1, size(contour_blends)
       x_contour = x_old
       mat_new = body%mesh%x0
       v_new = body%v
       if (move_contour) then
          call redistribute_contour(body, x_old, contour_blends(ib), x_contour, mat_new, v_new)
       else if (ib > 1) then
          exit tries
       end if
       do k = 1, size(smoothing_sweeps)
          x_new = x_contour
          call smooth_interior(body%mesh%conn, on_contour, smoothing_sweeps(k), x_new)
          if (.not. acceptable(worst_corner(body%mesh%conn, x_new), 1)) cycle
          call interpolate_interior(body, x_old, x_new, on_contour, mat_new, v_new, ok)
          if (.not. ok) then
             why = 'a smoothed node lies in no element of the old mesh'
             cycle
          end if
          ok = acceptable(worst_corner(body%mesh%conn, mat_new), 2)
          if (ok) exit tries
          why = 'the material coordinates of the smoothed mesh would fold an element corner'
       end do
    end do tries
    if (.not. ok) return
    why = ' '
    body%mesh%x0 = mat_new
    body%u = x_new - mat_new
    body%u_t = body%u
    body%v = v_new
    body%v_t = v_new
  contains
    !> No folded corner, or none worse than the old mesh had (a fold it may straighten).
    pure logical function acceptable(quality, which)
      real(dp), intent(in) :: quality  !< worst corner sine of a candidate mesh [-]
      integer, intent(in)  :: which    !< 1 current positions, 2 material coordinates
      acceptable = quality > 0.0_dp .or. quality >= quality_old(which)
    end function acceptable
  end subroutine rezone_body

  ! ---------------------------------------------------------------- contour

  !> Current positions of the contour nodes, in contour order.
  function contour_positions(body) result(xc)
    type(solid_body), intent(in) :: body  !< the body
    real(dp), allocatable :: xc(:,:)      !< (2, ncontour) [m]
    xc = body%mesh%x0(:, body%mesh%contour) + body%u(:, body%mesh%contour)
  end function contour_positions

  !> Lengths of the segments between consecutive points of an open polyline [m].
  pure function segment_lengths(xc) result(seg)
    real(dp), intent(in) :: xc(:,:)   !< (2, n) points
    real(dp) :: seg(size(xc, 2) - 1)
    integer :: k
    do k = 1, size(seg)
       seg(k) = norm2(xc(:, k + 1) - xc(:, k))
    end do
  end function segment_lengths

  !> New contour node positions on the old polyline (its end nodes kept): each node moves the
  !> fraction `blend` of the way (in arc length) to where equidistributing the curvature monitor
  !> puts it; material coordinates and velocities interpolated along the old segments. The
  !> contour is taken as an open polyline from its first to its last node (a half disk: axis
  !> to axis; a closed contour: its node 1 kept and the closing segment included).
  subroutine redistribute_contour(body, x_old, blend, x_new, mat_new, v_new)
    type(solid_body), intent(in) :: body           !< the body
    real(dp), intent(in)         :: x_old(:,:)     !< (2, nnode) old current positions [m]
    real(dp), intent(in)         :: blend          !< fraction of the move, in (0, 1] [-]
    real(dp), intent(inout)      :: x_new(:,:)     !< contour nodes set [m]
    real(dp), intent(inout)      :: mat_new(:,:)   !< contour nodes set [m]
    real(dp), intent(inout)      :: v_new(:,:)     !< contour nodes set [m/s]
    integer, allocatable :: path(:)
    real(dp), allocatable :: s(:), m(:), cum(:), seg(:), s_new(:)
    real(dp) :: target, t
    integer :: n, k, j
    ! A closed contour is walked once round, back to its first node.
    if (contour_closed(body%mesh)) then
       path = [body%mesh%contour, body%mesh%contour(1)]
    else
       path = body%mesh%contour
    end if
    n = size(path)
    allocate (seg(n - 1), s(n), m(n), cum(n), s_new(n))
    seg = segment_lengths(x_old(:, path))
    s(1) = 0.0_dp
    do k = 2, n
       s(k) = s(k - 1) + seg(k - 1)
    end do
    m = curvature_monitor(x_old(:, path), seg)
    ! cum: integral of the monitor (trapezoidal) along the old polyline.
    cum(1) = 0.0_dp
    do k = 2, n
       cum(k) = cum(k - 1) + 0.5_dp * (m(k - 1) + m(k)) * seg(k - 1)
    end do
    s_new = s
    j = 1
    do k = 2, n - 1
       target = cum(n) * real(k - 1, dp) / real(n - 1, dp)
       do while (cum(j + 1) < target .and. j < n - 1)
          j = j + 1
       end do
       t = max(0.0_dp, min(1.0_dp, (target - cum(j)) / max(cum(j + 1) - cum(j), tiny(1.0_dp))))
       s_new(k) = (1.0_dp - blend) * s(k) + blend * (s(j) + t * seg(j))
    end do
    j = 1
    do k = 2, n - 1
       do while (s(j + 1) < s_new(k) .and. j < n - 1)
          j = j + 1
       end do
       t = max(0.0_dp, min(1.0_dp, (s_new(k) - s(j)) / max(seg(j), tiny(1.0_dp))))
       x_new(:, path(k)) = (1.0_dp - t) * x_old(:, path(j)) + t * x_old(:, path(j + 1))
       mat_new(:, path(k)) = (1.0_dp - t) * body%mesh%x0(:, path(j)) + t * body%mesh%x0(:, path(j + 1))
       v_new(:, path(k)) = (1.0_dp - t) * body%v(:, path(j)) + t * body%v(:, path(j + 1))
    end do
    do k = 1, n, max(1, n - 1)
       x_new(:, path(k)) = x_old(:, path(k))
       mat_new(:, path(k)) = body%mesh%x0(:, path(k))
       v_new(:, path(k)) = body%v(:, path(k))
    end do
  end subroutine redistribute_contour

  !> Monitor 1 + w kappa h_mean at the polyline's points (kappa: turning angle over the mean of
  !> the two adjacent segments; 0 at the ends), averaged with its neighbours.
  pure function curvature_monitor(xc, seg) result(m)
    real(dp), intent(in) :: xc(:,:)  !< (2, n) points [m]
    real(dp), intent(in) :: seg(:)   !< (n - 1) segment lengths [m]
    real(dp) :: m(size(xc, 2))
    real(dp) :: h_mean, turn, a(2), b(2), prev(size(xc, 2))
    integer :: k, n, pass
    n = size(xc, 2)
    h_mean = sum(seg) / size(seg)
    m = 1.0_dp
    do k = 2, n - 1
       a = xc(:, k) - xc(:, k - 1)
       b = xc(:, k + 1) - xc(:, k)
       turn = abs(atan2(a(1) * b(2) - a(2) * b(1), dot_product(a, b)))
       m(k) = 1.0_dp + curvature_weight * turn / max(0.5_dp * (seg(k - 1) + seg(k)), &
            1.0e-3_dp * h_mean) * h_mean
    end do
    do pass = 1, monitor_passes
       prev = m
       do k = 2, n - 1
          m(k) = 0.25_dp * prev(k - 1) + 0.5_dp * prev(k) + 0.25_dp * prev(k + 1)
       end do
    end do
  end function curvature_monitor

  ! ---------------------------------------------------------------- interior

  !> Jacobi Laplace smoothing of the nodes not on the contour: each moves to the mean of its
  !> edge neighbours; a node on the axis (y = 0) keeps y = 0.
  subroutine smooth_interior(conn, on_contour, nsweep, x)
    integer, intent(in)     :: conn(:,:)      !< (4, nelem) connectivity
    logical, intent(in)     :: on_contour(:)  !< (nnode) fixed nodes
    integer, intent(in)     :: nsweep         !< Jacobi sweeps
    real(dp), intent(inout) :: x(:,:)         !< (2, nnode) positions [m]
    real(dp), allocatable :: acc(:,:), prev(:,:)
    integer, allocatable :: cnt(:)
    integer :: sweep, e, a, i, j
    allocate (acc(2, size(x, 2)), cnt(size(x, 2)))
    do sweep = 1, nsweep
       prev = x
       acc = 0.0_dp
       cnt = 0
       do e = 1, size(conn, 2)
          do a = 1, 4
             i = conn(a, e)
             j = conn(modulo(a, 4) + 1, e)
             acc(:, i) = acc(:, i) + prev(:, j)
             acc(:, j) = acc(:, j) + prev(:, i)
             cnt(i) = cnt(i) + 1
             cnt(j) = cnt(j) + 1
          end do
       end do
       do i = 1, size(x, 2)
          if (on_contour(i) .or. cnt(i) == 0) cycle
          if (prev(2, i) == 0.0_dp) then
             x(1, i) = acc(1, i) / cnt(i)
          else
             x(:, i) = acc(:, i) / cnt(i)
          end if
       end do
    end do
  end subroutine smooth_interior

  !> Smallest sine of a corner angle over all quads (negative: a corner folded) [-].
  pure real(dp) function worst_corner(conn, x)
    integer, intent(in)  :: conn(:,:)  !< (4, nelem)
    real(dp), intent(in) :: x(:,:)     !< (2, nnode) [m]
    real(dp) :: a(2), b(2)
    integer :: e, k
    worst_corner = 1.0_dp
    do e = 1, size(conn, 2)
       do k = 1, 4
          a = x(:, conn(modulo(k, 4) + 1, e)) - x(:, conn(k, e))
          b = x(:, conn(modulo(k + 2, 4) + 1, e)) - x(:, conn(k, e))
          worst_corner = min(worst_corner, (a(1) * b(2) - a(2) * b(1)) / &
               max(norm2(a) * norm2(b), tiny(1.0_dp)))
       end do
    end do
  end function worst_corner

  !> Material coordinates and velocities of the interior nodes at their new positions, by
  !> bilinear interpolation in the old current mesh; ok = .false. if a node lies outside it.
  subroutine interpolate_interior(body, x_old, x_new, on_contour, mat_new, v_new, ok)
    type(solid_body), intent(in) :: body           !< the body (old state)
    real(dp), intent(in)         :: x_old(:,:)     !< (2, nnode) old current positions [m]
    real(dp), intent(in)         :: x_new(:,:)     !< (2, nnode) new positions [m]
    logical, intent(in)          :: on_contour(:)  !< contour nodes (already set)
    real(dp), intent(inout)      :: mat_new(:,:)   !< interior nodes set [m]
    real(dp), intent(inout)      :: v_new(:,:)     !< interior nodes set [m/s]
    logical, intent(out)         :: ok             !< every node located
    type(quad_mesh) :: q
    type(bucket_grid) :: g
    real(dp) :: xi(2)
    integer :: i, e
    q%nnode = body%mesh%nnode
    q%x = x_old
    q%nelem = body%mesh%nelem
    q%conn = body%mesh%conn
    call build_bucket_grid(q, g)
    ok = .true.
    do i = 1, q%nnode
       if (on_contour(i)) cycle
       call locate_point(q, g, x_new(:, i), e, xi)
       if (e == 0) then
          ok = .false.
          return
       end if
       mat_new(:, i) = interpolate_nodal(q, e, xi, body%mesh%x0)
       v_new(:, i) = interpolate_nodal(q, e, xi, body%v)
       ! A node on the axis stays a material point of the axis (its radial dofs are prescribed).
       if (x_new(2, i) == 0.0_dp) then
          mat_new(2, i) = 0.0_dp
          v_new(2, i) = 0.0_dp
       end if
    end do
  end subroutine interpolate_interior
end module solid_rezone
