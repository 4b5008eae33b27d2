!> Purpose: rezoning of a solid's Lagrangian mesh in its current configuration (*SOLID REZONE;
!> docs/theory.md, "Solid rezoning"), for cells stretched many-fold along a capillary.
!>
!> The mesh keeps its nodes and elements; only where the nodes sit changes: the contour nodes
!> are redistributed along the current contour polyline (spacing from a monitor that grows with
!> the contour's curvature, so the caps stay finer than the straight flanks), the interior nodes
!> are smoothed (by Laplace sweeps, or with *SOLID REZONE_SMOOTHING=BEST also by a target-shape
!> optimisation that cannot fold, which helps where Laplace folds, as at the concave corner of a
!> cell flowing into a capillary, the result with the better worst corner kept; nodes on the axis
!> slide along it), and at every new node the material (reference) coordinates X and the
!> velocity are interpolated from the old mesh: bilinearly in the old element that holds the
!> node, linearly along the old contour segment for contour nodes. The body then carries
!> x0 := X(new nodes) and u := x_new - x0, so the element kinematics (F = dx/dX) and the
!> incompressibility constraint continue from the same material state. Valid for the
!> backward-Euler solid (no stored force of the step's start) and for materials without history
!> variables (neo-Hookean, Kelvin-Voigt); the element pressures are kept per element.
module solid_rezone
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh, solid_mesh
  use solid_problem, only: solid_body
  use solid_meshes, only: contour_closed
  use point_location, only: bucket_grid, build_bucket_grid, locate_point, interpolate_nodal
  use quad_quality, only: worst_corner
  implicit none
  private
  public :: contour_stretch, worst_corner_now, rezone_body, redistribute_contour, target_smooth, &
       rectangle_targets, resampled_contour

  !> Jacobi sweeps of the Laplace smoothing, tried in turn until no element folds.
  integer, parameter :: smoothing_sweeps(4) = [300, 60, 12, 3]
  !> Fractions of the contour nodes' move to their equidistributed places, tried in turn.
  real(dp), parameter :: contour_blends(3) = [1.0_dp, 0.5_dp, 0.25_dp]
  !> Target-shape smoothing: the contour move made in contour_substeps equal parts; at most
  !> target_max_sweeps Gauss-Seidel sweeps, stopped when no node moves more than
  !> target_tolerance times the mean edge length; det J regularised as
  !> h = (d + sqrt(d^2 + 4 delta^2)) / 2 (Escobar et al., delta = target_delta), so that a start
  !> with a folded corner can still untangle; a node's Newton step halved at most
  !> line_search_halvings times.
  integer, parameter :: contour_substeps = 4
  integer, parameter :: target_max_sweeps = 300
  real(dp), parameter :: target_tolerance = 1.0e-4_dp
  real(dp), parameter :: target_delta = 1.0e-4_dp
  integer, parameter :: line_search_halvings = 20
  real(dp), parameter :: curvature_weight = 3.0_dp !< monitor 1 + w kappa h_mean
  integer, parameter :: monitor_passes = 2         !< neighbour averages of the monitor
  !> Cap of the monitor when a contour is resampled for a remesh (resampled_contour): spacing at
  !> least about 1/3 of the flanks'. Uncapped, a kink draws ever more nodes into itself from one
  !> remesh to the next (at 24 um, 70 cmH2O, the nose of the tongue where the axis supports
  !> end: spacing down to 0.01 um, then a fluid element there inverted at step 454) [-].
  real(dp), parameter :: resample_monitor_cap = 3.0_dp

  !> The element corners round each node: elem(first(i) : first(i+1) - 1) and the node's place
  !> (1-4) in each, local(...).
  type :: corner_lists
     integer, allocatable :: first(:), elem(:), local(:)
  end type corner_lists

contains

  !> Longest contour segment over the mean one, in the current configuration [-]. With
  !> pole_segment, the two segments at the poles of a half disk are measured against the larger
  !> of the mean and pole_segment (a remeshed contour starts them that long: resampled_contour).
  function contour_stretch(body, pole_segment) result(ratio)
    type(solid_body), intent(in) :: body  !< the body
    real(dp), intent(in), optional :: pole_segment  !< length a pole segment may have [m]
    real(dp) :: ratio
    real(dp), allocatable :: xc(:,:), seg(:)
    real(dp) :: mean
    integer :: n
    allocate (xc(2, size(body%mesh%contour)), seg(size(body%mesh%contour) - 1))
    xc = contour_positions(body)
    seg = segment_lengths(xc)
    n = size(seg)
    mean = sum(seg) / n
    ratio = maxval(seg) / mean
    if (.not. present(pole_segment) .or. contour_closed(body%mesh) .or. n < 3) return
    ratio = max(maxval(seg(2:n - 1)) / mean, max(seg(1), seg(n)) / max(mean, pole_segment))
  end function contour_stretch

  !> Smallest sine of a corner angle of the body's current mesh [-] (negative: a folded corner).
  function worst_corner_now(body) result(q)
    type(solid_body), intent(in) :: body  !< the body
    real(dp) :: q
    q = worst_corner(body%mesh%conn, body%mesh%x0 + body%u)
  end function worst_corner_now

  !> Rezone body (its state at the end of a converged step: u = u_t, v = v_t) by the Laplace
  !> smoothing or (best) by the better of it and the target-shape smoothing: the result with the
  !> larger worst corner that passes check_candidate. ok = .false. (body unchanged) when none
  !> does; why says why.
  subroutine rezone_body(body, move_contour, best, ok, why, method)
    type(solid_body), intent(inout) :: body  !< x0, u, u_t, v, v_t replaced
    logical, intent(in)             :: move_contour  !< redistribute the contour nodes too (else
                                                     !< only the interior: the volume is kept)
    logical, intent(in)             :: best  !< try the target-shape smoothing too
    logical, intent(out)            :: ok    !< rezoned
    character(len=*), intent(out)   :: why   !< reason when not rezoned
    character(len=*), intent(out)   :: method  !< 'Laplace' or 'target-shape': the smoothing used
    real(dp), allocatable :: x_old(:,:), x_new(:,:), mat_new(:,:), v_new(:,:)
    real(dp), allocatable :: x_t(:,:), mat_t(:,:), v_t(:,:)
    logical, allocatable :: on_contour(:)
    real(dp) :: quality_old(2)  ! worst corner of the old mesh: current, material
    logical :: ok_t, take_target
    character(len=len(why)) :: why_t
    integer :: nn
    method = 'Laplace'
    if (has_reference_stretch(body)) then
       ok = .false.
       why = 'its mesh carries reference stretches (remeshed): rezoning needs a stress-free '// &
            'reference'
       return
    end if
    nn = body%mesh%nnode
    allocate (x_old(2, nn), on_contour(nn))
    x_old = body%mesh%x0 + body%u
    on_contour = .false.
    on_contour(body%mesh%contour) = .true.
    quality_old = [worst_corner(body%mesh%conn, x_old), worst_corner(body%mesh%conn, body%mesh%x0)]
    call laplace_candidate(body, x_old, on_contour, move_contour, quality_old, x_new, mat_new, &
         v_new, ok, why)
    ok_t = .false.
    why_t = 'not tried'
    if (best) call target_candidate(body, x_old, on_contour, move_contour, quality_old, x_t, &
         mat_t, v_t, ok_t, why_t)
    if (ok_t) then
       take_target = .not. ok
       if (ok) take_target = worst_corner(body%mesh%conn, x_t) > worst_corner(body%mesh%conn, x_new)
       if (take_target) then
          call move_alloc(x_t, x_new)
          call move_alloc(mat_t, mat_new)
          call move_alloc(v_t, v_new)
          method = 'target-shape'
          ok = .true.
       end if
    end if
    if (.not. ok) then
       if (best) why = 'Laplace: '//trim(why)//'; target-shape: '//trim(why_t)
       return
    end if
    why = ' '
    body%mesh%x0 = mat_new
    body%u = x_new - mat_new
    body%u_t = body%u
    body%v = v_new
    body%v_t = v_new
  end subroutine rezone_body

  !> True if the body's elements carry a reference stretch other than the identity (after a
  !> remesh, solid_remesh): the rezone moves material coordinates and assumes none.
  pure logical function has_reference_stretch(body) result(yes)
    type(solid_body), intent(in) :: body  !< the body
    integer :: i, j
    yes = .false.
    if (.not. allocated(body%vre)) return
    do j = 1, 3
       do i = 1, 3
          yes = yes .or. any(body%vre(i, j, :, :) /= merge(1.0_dp, 0.0_dp, i == j))
       end do
    end do
  end function has_reference_stretch

  !> Laplace smoothing after the contour's move; a smaller move of the contour nodes, or fewer
  !> sweeps, where the full ones fail check_candidate.
  subroutine laplace_candidate(body, x_old, on_contour, move_contour, quality_old, x_new, &
       mat_new, v_new, ok, why)
    type(solid_body), intent(in)         :: body            !< the body (old state)
    real(dp), intent(in)                 :: x_old(:,:)      !< (2, nnode) current positions [m]
    logical, intent(in)                  :: on_contour(:)   !< (nnode) contour nodes
    logical, intent(in)                  :: move_contour    !< redistribute the contour too
    real(dp), intent(in)                 :: quality_old(2)  !< worst corner sine: current, material
    real(dp), allocatable, intent(out)   :: x_new(:,:), mat_new(:,:), v_new(:,:)  !< the result
    logical, intent(out)                 :: ok              !< a result passed
    character(len=*), intent(out)        :: why             !< reason when none did
    real(dp), allocatable :: x_contour(:,:)
    integer :: ib, k
    ok = .false.
    why = 'the smoothed mesh would fold an element corner'
    do ib = 1, size(contour_blends)
       if (ib > 1 .and. .not. move_contour) return
       x_contour = x_old
       mat_new = body%mesh%x0
       v_new = body%v
       if (move_contour) call redistribute_contour(body, x_old, contour_blends(ib), x_contour, &
            mat_new, v_new)
       do k = 1, size(smoothing_sweeps)
          x_new = x_contour
          call smooth_interior(body%mesh%conn, on_contour, smoothing_sweeps(k), x_new)
          call check_candidate(body, x_old, x_new, on_contour, quality_old, mat_new, v_new, ok, why)
          if (ok) return
       end do
    end do
  end subroutine laplace_candidate

  !> Target-shape smoothing (target_smooth, rectangle targets of the old mesh), the contour
  !> moving in contour_substeps equal parts and the interior following each part.
  subroutine target_candidate(body, x_old, on_contour, move_contour, quality_old, x_new, &
       mat_new, v_new, ok, why)
    type(solid_body), intent(in)         :: body            !< the body (old state)
    real(dp), intent(in)                 :: x_old(:,:)      !< (2, nnode) current positions [m]
    logical, intent(in)                  :: on_contour(:)   !< (nnode) contour nodes
    logical, intent(in)                  :: move_contour    !< redistribute the contour too
    real(dp), intent(in)                 :: quality_old(2)  !< worst corner sine: current, material
    real(dp), allocatable, intent(out)   :: x_new(:,:), mat_new(:,:), v_new(:,:)  !< the result
    logical, intent(out)                 :: ok              !< it passed
    character(len=*), intent(out)        :: why             !< reason when not
    real(dp), allocatable :: targets(:,:,:)
    integer :: k
    allocate (targets(4, 4, body%mesh%nelem))
    call rectangle_targets(body%mesh%conn, x_old, targets)
    x_new = x_old
    mat_new = body%mesh%x0
    v_new = body%v
    do k = 1, merge(contour_substeps, 1, move_contour)
       if (move_contour) call redistribute_contour(body, x_old, real(k, dp) / contour_substeps, &
            x_new, mat_new, v_new)
       call target_smooth(body%mesh%conn, targets, on_contour, x_new)
    end do
    call check_candidate(body, x_old, x_new, on_contour, quality_old, mat_new, v_new, ok, why)
  end subroutine target_candidate

  !> Accept a smoothed mesh x_new (ok) if it folds no element corner (or none worse than the old
  !> mesh did: a fold it may straighten), nor does its image in the material coordinates; the
  !> interior nodes' material coordinates and velocities interpolated on the way.
  subroutine check_candidate(body, x_old, x_new, on_contour, quality_old, mat_new, v_new, ok, why)
    type(solid_body), intent(in)  :: body            !< the body (old state)
    real(dp), intent(in)          :: x_old(:,:)      !< (2, nnode) old current positions [m]
    real(dp), intent(in)          :: x_new(:,:)      !< (2, nnode) smoothed positions [m]
    logical, intent(in)           :: on_contour(:)   !< (nnode) contour nodes (already set)
    real(dp), intent(in)          :: quality_old(2)  !< worst corner sine, old: current, material
    real(dp), intent(inout)       :: mat_new(:,:)    !< interior nodes set [m]
    real(dp), intent(inout)       :: v_new(:,:)      !< interior nodes set [m/s]
    logical, intent(out)          :: ok              !< accepted
    character(len=*), intent(out) :: why             !< reason when not
    ok = .false.
    if (.not. acceptable(worst_corner(body%mesh%conn, x_new), quality_old(1))) then
       why = 'the smoothed mesh would fold an element corner'
       return
    end if
    call interpolate_interior(body, x_old, x_new, on_contour, mat_new, v_new, ok)
    if (.not. ok) then
       why = 'a smoothed node lies in no element of the old mesh'
       return
    end if
    ok = acceptable(worst_corner(body%mesh%conn, mat_new), quality_old(2))
    if (.not. ok) why = 'the material coordinates of the smoothed mesh would fold an element corner'
  contains
    pure logical function acceptable(quality, old)
      real(dp), intent(in) :: quality, old  !< worst corner sine: candidate, old mesh [-]
      acceptable = quality > 0.0_dp .or. quality >= old
    end function acceptable
  end subroutine check_candidate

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
    real(dp), allocatable :: s(:), s_new(:), f_path(:,:), f_new(:,:)
    integer :: n, k
    n = size(body%mesh%contour) + merge(1, 0, contour_closed(body%mesh))
    allocate (path(n), s(n), s_new(n), f_path(6, n), f_new(6, n))
    path = contour_path(body%mesh)
    s = arc_lengths(x_old(:, path))
    s_new = equidistributed_arc_lengths(x_old(:, path), n)
    s_new(2:n - 1) = (1.0_dp - blend) * s(2:n - 1) + blend * s_new(2:n - 1)
    f_path(1:2, :) = x_old(:, path)
    f_path(3:4, :) = body%mesh%x0(:, path)
    f_path(5:6, :) = body%v(:, path)
    f_new = values_at_arc_lengths(x_old(:, path), f_path, s_new)
    do k = 2, n - 1
       x_new(:, path(k)) = f_new(1:2, k)
       mat_new(:, path(k)) = f_new(3:4, k)
       v_new(:, path(k)) = f_new(5:6, k)
    end do
    do k = 1, n, max(1, n - 1)
       x_new(:, path(k)) = x_old(:, path(k))
       mat_new(:, path(k)) = body%mesh%x0(:, path(k))
       v_new(:, path(k)) = body%v(:, path(k))
    end do
  end subroutine redistribute_contour

  !> The contour as an open polyline of node ids: a half disk from axis to axis, a closed
  !> contour once round, back to its first node.
  function contour_path(mesh) result(path)
    type(solid_mesh), intent(in) :: mesh   !< the mesh
    integer, allocatable :: path(:)
    if (contour_closed(mesh)) then
       path = [mesh%contour, mesh%contour(1)]
    else
       path = mesh%contour
    end if
  end function contour_path

  !> Arc length at the points of a polyline, from 0 at its first point [m].
  pure function arc_lengths(xp) result(s)
    real(dp), intent(in) :: xp(:,:)  !< (2, n) points [m]
    real(dp) :: s(size(xp, 2))
    real(dp) :: seg(size(xp, 2) - 1)
    integer :: k
    seg = segment_lengths(xp)
    s(1) = 0.0_dp
    do k = 2, size(xp, 2)
       s(k) = s(k - 1) + seg(k - 1)
    end do
  end function arc_lengths

  !> Arc lengths of n_new points on a polyline that equidistribute its curvature monitor (the
  !> first and last at its ends) [m].
  pure function equidistributed_arc_lengths(xp, n_new, monitor_cap) result(s_new)
    real(dp), intent(in) :: xp(:,:)  !< (2, n) polyline [m]
    integer, intent(in)  :: n_new    !< points wanted, >= 2
    real(dp), intent(in), optional :: monitor_cap  !< largest monitor value used [-]
    real(dp) :: s_new(n_new)
    real(dp) :: seg(size(xp, 2) - 1), s(size(xp, 2)), m(size(xp, 2)), cum(size(xp, 2))
    real(dp) :: target, t
    integer :: n, k, j
    n = size(xp, 2)
    seg = segment_lengths(xp)
    s = arc_lengths(xp)
    m = curvature_monitor(xp, seg)
    if (present(monitor_cap)) m = min(m, monitor_cap)
    ! cum: integral of the monitor (trapezoidal) along the polyline.
    cum(1) = 0.0_dp
    do k = 2, n
       cum(k) = cum(k - 1) + 0.5_dp * (m(k - 1) + m(k)) * seg(k - 1)
    end do
    s_new(1) = 0.0_dp
    s_new(n_new) = s(n)
    j = 1
    do k = 2, n_new - 1
       target = cum(n) * real(k - 1, dp) / real(n_new - 1, dp)
       do while (cum(j + 1) < target .and. j < n - 1)
          j = j + 1
       end do
       t = max(0.0_dp, min(1.0_dp, (target - cum(j)) / max(cum(j + 1) - cum(j), tiny(1.0_dp))))
       s_new(k) = s(j) + t * seg(j)
    end do
  end function equidistributed_arc_lengths

  !> Nodal values f along a polyline interpolated linearly at the arc lengths s_new.
  pure function values_at_arc_lengths(xp, f, s_new) result(f_new)
    real(dp), intent(in) :: xp(:,:)     !< (2, n) polyline [m]
    real(dp), intent(in) :: f(:,:)      !< (ncomp, n) values at its points
    real(dp), intent(in) :: s_new(:)    !< arc lengths, increasing [m]
    real(dp) :: f_new(size(f, 1), size(s_new))
    real(dp) :: seg(size(xp, 2) - 1), s(size(xp, 2)), t
    integer :: n, k, j
    n = size(xp, 2)
    seg = segment_lengths(xp)
    s = arc_lengths(xp)
    j = 1
    do k = 1, size(s_new)
       do while (s(j + 1) < s_new(k) .and. j < n - 1)
          j = j + 1
       end do
       t = max(0.0_dp, min(1.0_dp, (s_new(k) - s(j)) / max(seg(j), tiny(1.0_dp))))
       f_new(:, k) = (1.0_dp - t) * f(:, j) + t * f(:, j + 1)
    end do
  end function values_at_arc_lengths

  !> n_new points on the closed-or-open contour polyline xc of a mesh (contour order, as
  !> remesh_solid_interior takes them) equidistributing its curvature monitor, capped at
  !> resample_monitor_cap; the first point (and the last pole of a half disk) kept [m].
  !> A half disk's point next to a pole is at least pole_segment along the contour from it (when
  !> the equidistribution puts it nearer, the points are equidistributed between the arc lengths
  !> pole_segment from the poles instead): a point next to a pole then starts clear of the axis
  !> supports instead of inside them, where they pushed it off the axis and dented the cell's
  !> nose (docs/theory.md 3.9).
  function resampled_contour(mesh, xc, n_new, pole_segment) result(xc_new)
    type(solid_mesh), intent(in) :: mesh          !< the mesh (closed or on the axis)
    real(dp), intent(in)         :: xc(:,:)       !< (2, ncontour) current contour points [m]
    integer, intent(in)          :: n_new         !< contour points wanted
    real(dp), intent(in)         :: pole_segment  !< shortest arc from a pole to the next point (0: any) [m]
    real(dp), allocatable :: xc_new(:,:)
    real(dp), allocatable :: xp(:,:), s_new(:), xt(:,:), inner(:,:)
    real(dp) :: s_lo, s_hi, s_end
    integer :: np, first
    if (contour_closed(mesh)) then
       xp = reshape([reshape(xc, [size(xc)]), xc(:, 1)], [2, size(xc, 2) + 1])
       np = n_new + 1
    else
       xp = xc
       np = n_new
    end if
    s_new = equidistributed_arc_lengths(xp, np, resample_monitor_cap)
    s_end = s_new(np)
    s_lo = 0.0_dp
    s_hi = s_end
    if (.not. contour_closed(mesh) .and. np > 4) then
       if (s_new(2) < pole_segment) s_lo = pole_segment
       if (s_end - s_new(np - 1) < pole_segment) s_hi = s_end - pole_segment
       if (s_hi - s_lo < 0.5_dp * s_end) then   ! a contour too short for the clearance
          s_lo = 0.0_dp
          s_hi = s_end
       end if
    end if
    if (s_lo > 0.0_dp .or. s_hi < s_end) then
       xt = polyline_between(xp, s_lo, s_hi)
       np = n_new - merge(1, 0, s_lo > 0.0_dp) - merge(1, 0, s_hi < s_end)
       inner = values_at_arc_lengths(xt, xt, equidistributed_arc_lengths(xt, np, &
            resample_monitor_cap))
       first = merge(2, 1, s_lo > 0.0_dp)   ! inner's place after a kept pole
       allocate (xc_new(2, n_new))
       xc_new(:, first:first + np - 1) = inner
    else
       xt = values_at_arc_lengths(xp, xp, s_new)
       xc_new = xt(:, 1:n_new)
    end if
    xc_new(:, 1) = xp(:, 1)
    if (.not. contour_closed(mesh)) xc_new(:, n_new) = xp(:, size(xp, 2))
  end function resampled_contour

  !> The part of a polyline between the arc lengths s_lo < s_hi: the points there at its ends,
  !> the polyline's own points strictly between [m].
  pure function polyline_between(xp, s_lo, s_hi) result(xt)
    real(dp), intent(in) :: xp(:,:)      !< (2, n) polyline [m]
    real(dp), intent(in) :: s_lo, s_hi   !< arc lengths of the ends, 0 <= s_lo < s_hi [m]
    real(dp), allocatable :: xt(:,:)
    real(dp) :: s(size(xp, 2)), ends(2, 2)
    logical :: inside(size(xp, 2))
    integer :: n_in
    s = arc_lengths(xp)
    inside = s > s_lo .and. s < s_hi
    n_in = count(inside)
    ends = values_at_arc_lengths(xp, xp, [s_lo, s_hi])
    allocate (xt(2, n_in + 2))
    xt(:, 1) = ends(:, 1)
    xt(1, 2:n_in + 1) = pack(xp(1, :), inside)
    xt(2, 2:n_in + 1) = pack(xp(2, :), inside)
    xt(:, n_in + 2) = ends(:, 2)
  end function polyline_between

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

  !> Target-shape smoothing of the nodes not fixed: Gauss-Seidel sweeps in which each node
  !> takes a damped Newton step that lowers
  !>   E = sum over element corners of A_T |J|^2 / h(det J),  J = X T^-1,
  !> X the corner's two edge vectors, T its target (A_T = det T / 2, h: det J regularised).
  !> |J|^2 / det J >= 2 is the corner's shape distortion (2 when X is T rotated and scaled), a
  !> barrier that keeps a fold-free start fold-free whatever the shape of the domain (the mean-
  !> ratio / Winslow functional of Knupp's target-matrix optimisation). Nodes on the axis (y = 0)
  !> slide along it.
  subroutine target_smooth(conn, targets, fixed, x)
    integer, intent(in)     :: conn(:,:)       !< (4, nelem) connectivity
    real(dp), intent(in)    :: targets(:,:,:)  !< (4, 4, nelem) rectangle_targets
    logical, intent(in)     :: fixed(:)        !< (nnode) nodes that keep their place
    real(dp), intent(inout) :: x(:,:)          !< (2, nnode) current positions [m]
    type(corner_lists) :: lists
    real(dp) :: h_mean, largest_move, step(2)
    integer :: sweep, i
    call list_node_corners(conn, size(x, 2), lists)
    h_mean = mean_edge_length(conn, x)
    do sweep = 1, target_max_sweeps
       largest_move = 0.0_dp
       do i = 1, size(x, 2)
          if (fixed(i)) cycle
          step = target_node_step(i, x(2, i) == 0.0_dp, h_mean, conn, targets, lists, x)
          x(:, i) = x(:, i) + step
          largest_move = max(largest_move, norm2(step))
       end do
       if (largest_move <= target_tolerance * h_mean) exit
    end do
  end subroutine target_smooth

  !> Targets of every element corner k (node conn(k), edges a to the next node and b to the
  !> previous one): the rectangle |a| x |b| of the mesh x, so that the smoothing straightens
  !> skewed corners but keeps the elements' sizes and aspect ratios. Stored as G = T^-T T^-1
  !> (G11, G12, G22) and det T in targets(1:4, k, e).
  pure subroutine rectangle_targets(conn, x, targets)
    integer, intent(in)   :: conn(:,:)       !< (4, nelem)
    real(dp), intent(in)  :: x(:,:)          !< (2, nnode) [m]
    real(dp), intent(out) :: targets(:,:,:)  !< (4, 4, nelem) [1/m^2, 1/m^2, 1/m^2, m^2]
    real(dp) :: la, lb
    integer :: e, k
    do e = 1, size(conn, 2)
       do k = 1, 4
          la = norm2(x(:, conn(modulo(k, 4) + 1, e)) - x(:, conn(k, e)))
          lb = norm2(x(:, conn(modulo(k + 2, 4) + 1, e)) - x(:, conn(k, e)))
          targets(:, k, e) = [1.0_dp / la**2, 0.0_dp, 1.0_dp / lb**2, la * lb]
       end do
    end do
  end subroutine rectangle_targets

  !> The elements round every node (CSR: lists%elem(lists%first(i) : lists%first(i+1) - 1)) and
  !> the node's place (1-4) in each.
  subroutine list_node_corners(conn, nnode, lists)
    integer, intent(in)             :: conn(:,:)  !< (4, nelem)
    integer, intent(in)             :: nnode      !< nodes
    type(corner_lists), intent(out) :: lists      !< the lists
    integer, allocatable :: next(:)
    integer :: e, k, i
    allocate (lists%first(nnode + 1), lists%elem(4 * size(conn, 2)), lists%local(4 * size(conn, 2)))
    lists%first = 0
    do e = 1, size(conn, 2)
       do k = 1, 4
          lists%first(conn(k, e) + 1) = lists%first(conn(k, e) + 1) + 1
       end do
    end do
    lists%first(1) = 1
    do i = 1, nnode
       lists%first(i + 1) = lists%first(i + 1) + lists%first(i)
    end do
    next = lists%first(1:nnode)
    do e = 1, size(conn, 2)
       do k = 1, 4
          i = conn(k, e)
          lists%elem(next(i)) = e
          lists%local(next(i)) = k
          next(i) = next(i) + 1
       end do
    end do
  end subroutine list_node_corners

  !> Mean edge length of a quad mesh [m].
  pure real(dp) function mean_edge_length(conn, x) result(h)
    integer, intent(in)  :: conn(:,:)  !< (4, nelem)
    real(dp), intent(in) :: x(:,:)     !< (2, nnode) [m]
    integer :: e, k
    h = 0.0_dp
    do e = 1, size(conn, 2)
       do k = 1, 4
          h = h + norm2(x(:, conn(modulo(k, 4) + 1, e)) - x(:, conn(k, e)))
       end do
    end do
    h = h / (4 * size(conn, 2))
  end function mean_edge_length

  !> Move of node i that lowers its part of the target-shape energy: a Newton step (along the axis
  !> only if on_axis; a steepest-descent step of 0.1 h_mean where the Hessian is not positive),
  !> halved until the energy falls; zero if it never does.
  function target_node_step(i, on_axis, h_mean, conn, targets, lists, x) result(step)
    integer, intent(in)            :: i             !< the node
    logical, intent(in)            :: on_axis       !< it keeps y
    real(dp), intent(in)           :: h_mean        !< mean edge length [m]
    integer, intent(in)            :: conn(:,:)     !< (4, nelem)
    real(dp), intent(in)           :: targets(:,:,:) !< rectangle_targets
    type(corner_lists), intent(in) :: lists         !< list_node_corners
    real(dp), intent(in)           :: x(:,:)        !< (2, nnode) positions [m]
    real(dp) :: step(2)
    real(dp) :: f0, f, g(2), h(2, 2), d(2), det
    integer :: halving
    call node_energy(i, x(:, i), conn, targets, lists, x, f0, g, h)
    if (on_axis) then
       g(2) = 0.0_dp
       h(1, 2) = 0.0_dp
       h(2, 1) = 0.0_dp
       h(2, 2) = 1.0_dp
    end if
    det = h(1, 1) * h(2, 2) - h(1, 2) * h(2, 1)
    if (h(1, 1) > 0.0_dp .and. det > 0.0_dp) then
       d = -[h(2, 2) * g(1) - h(1, 2) * g(2), h(1, 1) * g(2) - h(2, 1) * g(1)] / det
    else
       d = -0.1_dp * h_mean * g / max(norm2(g), tiny(1.0_dp))
    end if
    do halving = 0, line_search_halvings
       step = d * 0.5_dp**halving
       call node_energy(i, x(:, i) + step, conn, targets, lists, x, f, g, h)
       if (f < f0) return
    end do
    step = 0.0_dp
  end function target_node_step

  !> The target-shape energy of the corners that move with node i when it sits at p, its gradient
  !> and Hessian with respect to p.
  subroutine node_energy(i, p, conn, targets, lists, x, f, g, h)
    integer, intent(in)            :: i             !< the node
    real(dp), intent(in)           :: p(2)          !< its trial position [m]
    integer, intent(in)            :: conn(:,:)     !< (4, nelem)
    real(dp), intent(in)           :: targets(:,:,:) !< rectangle_targets
    type(corner_lists), intent(in) :: lists         !< list_node_corners
    real(dp), intent(in)           :: x(:,:)        !< (2, nnode) the other nodes' positions [m]
    real(dp), intent(out)          :: f, g(2), h(2, 2)  !< energy [m^2], gradient, Hessian
    integer, parameter :: corner_shift(0:2) = [0, 3, 1]  ! corner l, l - 1, l + 1
    real(dp) :: fc, gc(2), hc(2, 2), xc(2, 4)
    integer :: j, e, l, role, k
    f = 0.0_dp
    g = 0.0_dp
    h = 0.0_dp
    do j = lists%first(i), lists%first(i + 1) - 1
       e = lists%elem(j)
       l = lists%local(j)
       xc = x(:, conn(:, e))
       xc(:, l) = p
       ! Node i is corner l's vertex (role 0), the next node of corner l - 1 (role 1) and the
       ! previous node of corner l + 1 (role 2).
       do role = 0, 2
          k = modulo(l - 1 + corner_shift(role), 4) + 1
          call corner_energy(xc(:, modulo(k, 4) + 1) - xc(:, k), &
               xc(:, modulo(k + 2, 4) + 1) - xc(:, k), targets(:, k, e), role, fc, gc, hc)
          f = f + fc
          g = g + gc
          h = h + hc
       end do
    end do
  end subroutine node_energy

  !> One corner's energy A_T |J|^2 / h(det J) (J = [a b] T^-1) and its gradient and
  !> Hessian with respect to the corner's vertex (role 0: a and b move by -dp), the end of a
  !> (role 1) or the end of b (role 2); h(d) = (d + sqrt(d^2 + 4 delta^2)) / 2.
  pure subroutine corner_energy(a, b, tg, role, f, g, h)
    real(dp), intent(in)  :: a(2), b(2)   !< edges to the next and the previous node [m]
    real(dp), intent(in)  :: tg(4)        !< the corner's target: G11, G12, G22 [1/m^2], det T [m^2]
    integer, intent(in)   :: role         !< 0, 1, 2 (above)
    real(dp), intent(out) :: f, g(2), h(2, 2)  !< energy [m^2], gradient [m], Hessian [-]
    real(dp) :: w, en, dj, dn(2), dd(2), npp, r, hh, h1, h2
    integer :: m
    w = 0.5_dp * tg(4)
    en = tg(1) * dot_product(a, a) + 2.0_dp * tg(2) * dot_product(a, b) + &
         tg(3) * dot_product(b, b)
    dj = (a(1) * b(2) - a(2) * b(1)) / tg(4)
    select case (role)
    case (0)
       dn = -2.0_dp * ((tg(1) + tg(2)) * a + (tg(2) + tg(3)) * b)
       dd = [a(2) - b(2), b(1) - a(1)] / tg(4)
       npp = 2.0_dp * (tg(1) + 2.0_dp * tg(2) + tg(3))
    case (1)
       dn = 2.0_dp * (tg(1) * a + tg(2) * b)
       dd = [b(2), -b(1)] / tg(4)
       npp = 2.0_dp * tg(1)
    case default
       dn = 2.0_dp * (tg(2) * a + tg(3) * b)
       dd = [-a(2), a(1)] / tg(4)
       npp = 2.0_dp * tg(3)
    end select
    r = sqrt(dj * dj + 4.0_dp * target_delta**2)
    hh = 0.5_dp * (dj + r)
    h1 = 0.5_dp * (1.0_dp + dj / r)
    h2 = 2.0_dp * target_delta**2 / r**3
    f = w * en / hh
    g = w * (dn / hh - en * h1 * dd / hh**2)
    do m = 1, 2
       h(:, m) = w * (-h1 * (dn * dd(m) + dd * dn(m)) / hh**2 + &
            (2.0_dp * en * h1**2 / hh**3 - en * h2 / hh**2) * dd * dd(m))
       h(m, m) = h(m, m) + w * npp / hh
    end do
  end subroutine corner_energy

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
