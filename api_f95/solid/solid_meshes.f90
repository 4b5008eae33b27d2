!> Purpose: the structured reference meshes of the solids (model_types: solid_spec), built once
!> from the deck: rectangles (nx x ny quads) and O-grid disks (a square core of n x n quads,
!> n = CONTOUR/4, and LAYERS rings of 4n quads between the core's boundary and the circle; in
!> an axisymmetric model the upper half of it, a half disk on the axis y = 0); an elliptic disk
!> (semi-axes R, RY) is the disk of radius R scaled by RY/R in y.
!>
!> Every block of the mesh is a ruled grid x(i, j) = (1 - t_j) c0(i) + t_j c1(i) between two
!> node rows c0 and c1 (rectangle: bottom and top sides; core: bottom and top sides of the
!> square; ring: the core's boundary and the circle, t graded), so one routine places the nodes
!> and one routine makes the quads of every block. Ring node rows are paired by index: each
!> radial line joins a core-boundary node to the circle node with the same perimeter index.
!> Quads are counter-clockwise, boundary edges have the solid on their left, contour nodes lie
!> exactly on the circle (angles 2 pi k / CONTOUR from angle 0, evaluated per quadrant so that
!> nodes on the axes have an exactly zero coordinate).
module solid_meshes
  use pakfsi_kinds, only: dp
  use model_types, only: solid_spec, shape_disk, shape_rectangle
  use mesh_types, only: solid_mesh
  use error_handling, only: fatal_error, exit_internal
  implicit none
  private
  public :: build_solid_mesh, edge_set_index, contour_closed, mean_contour_segment

  character(len=*), parameter :: module_name = 'solid_meshes'
  real(dp), parameter :: pi = 3.14159265358979323846264338327950288_dp
  !> Half-width of the disk's square core / R: core quads (2 a / n) then match the ring's
  !> tangential spacing at the core and are 0.57 times the contour spacing (pi R / (2 n)).
  real(dp), parameter :: core_fraction = 0.45_dp
  !> Largest thickness ratio of successive ring layers (geometric grading).
  real(dp), parameter :: max_layer_growth = 1.3_dp
  integer, parameter :: grading_iterations = 200   !< bisection steps for the growth ratio
  integer, parameter :: set_len = 16               !< length of an edge-set name (mesh_types)
  integer, parameter :: min_disk_contour = 8       !< fewest contour nodes of a disk
  integer, parameter :: disk_contour_multiple = 4  !< CONTOUR/4 core quads per side
  integer, parameter :: half_disk_contour_multiple = 8  !< half disk: core n x n/2, n even
  ! Edge sets of a rectangle (indices into set_names) and of a disk.
  integer, parameter :: set_left = 1, set_right = 2, set_bottom = 3, set_top = 4
  integer, parameter :: set_contour = 1, set_axis = 2

contains

  !> Build the structured reference mesh of solid s: a rectangle, a disk, or (axisymmetric) the
  !> half disk y >= 0 of a disk centred on the axis.
  subroutine build_solid_mesh(s, axisymmetric, mesh)
    type(solid_spec), intent(in)  :: s             !< the solid (shape parameters in SI) [m]
    logical, intent(in)           :: axisymmetric  !< .true.: a disk becomes its half y >= 0
    type(solid_mesh), intent(out) :: mesh          !< its mesh (reference coordinates [m])
    select case (s%shape)
    case (shape_rectangle)
       call build_rectangle(s, mesh)
    case (shape_disk)
       call check_disk_parameters(s, axisymmetric)
       if (axisymmetric) then
          call build_half_disk(s, mesh)
       else
          call build_disk(s, mesh)
       end if
       call stretch_to_ellipse(s, mesh)
    case default
       call fatal_error(module_name, 'solid '''//trim(s%name)//''' has no shape', exit_internal)
    end select
  end subroutine build_solid_mesh

  !> Fail (internal error: read_disk checks them) on disk parameters the O-grid cannot take.
  subroutine check_disk_parameters(s, axisymmetric)
    type(solid_spec), intent(in) :: s             !< the disk solid
    logical, intent(in)          :: axisymmetric  !< the disk becomes its half y >= 0
    integer :: multiple
    multiple = disk_contour_multiple
    if (axisymmetric) multiple = half_disk_contour_multiple
    if (s%n_contour < min_disk_contour .or. mod(s%n_contour, multiple) /= 0 .or. &
         s%n_layers < 1 .or. s%radius <= 0.0_dp .or. s%radius_y < 0.0_dp) call fatal_error(module_name, 'solid '''// &
         trim(s%name)//''': disk parameters not checked (CONTOUR a multiple of 4, of 8 if '// &
         'axisymmetric, >= 8; LAYERS >= 1; R > 0, RY >= 0)', exit_internal)
    ! read_disk sets CY of an axisymmetric disk to exactly 0.
    if (axisymmetric .and. s%center(2) /= 0.0_dp) call fatal_error(module_name, 'solid '''// &
         trim(s%name)//''': a half disk needs its centre on the axis (CY = 0)', exit_internal)
  end subroutine check_disk_parameters

  !> An elliptic disk (semi-axes R along x, RY along y): the O-grid of the circle of radius R
  !> scaled by RY/R in y about the centre. The affine map keeps the quads counter-clockwise,
  !> puts the contour nodes on the ellipse (angle parameters 2 pi k / CONTOUR) and the axis
  !> nodes of a half disk at y = 0 exactly; the area becomes RY/R times the circle mesh's.
  subroutine stretch_to_ellipse(s, mesh)
    type(solid_spec), intent(in)    :: s     !< the disk solid (radius, radius_y [m])
    type(solid_mesh), intent(inout) :: mesh  !< its circle mesh, then the ellipse mesh [m]
    if (s%radius_y == 0.0_dp .or. s%radius_y == s%radius) return
    mesh%x0(2, :) = s%center(2) + (mesh%x0(2, :) - s%center(2)) * (s%radius_y / s%radius)
  end subroutine stretch_to_ellipse

  !> Index of the edge set called `name` (case as stored: lower case) in mesh%set_names, 0 if none.
  pure integer function edge_set_index(mesh, name) result(k)
    type(solid_mesh), intent(in) :: mesh  !< the mesh
    character(len=*), intent(in) :: name  !< edge-set name (left, right, bottom, top, contour, axis)
    do k = 1, size(mesh%set_names)
       if (mesh%set_names(k) == name) return
    end do
    k = 0
  end function edge_set_index

  !> True when the mesh's contour is a closed loop; false for a half disk on the axis, whose
  !> contour runs from axis to axis (the mesh has an 'axis' edge set).
  pure logical function contour_closed(mesh)
    type(solid_mesh), intent(in) :: mesh  !< the mesh
    contour_closed = edge_set_index(mesh, 'axis') == 0
  end function contour_closed

  !> Mean length of a mesh's contour segments with its nodes at x (a closed contour's closing
  !> segment included) [m].
  pure real(dp) function mean_contour_segment(mesh, x) result(h)
    type(solid_mesh), intent(in) :: mesh    !< the mesh
    real(dp), intent(in)         :: x(:,:)  !< (2, nnode) node positions [m]
    integer :: k, n, nseg
    n = size(mesh%contour)
    nseg = n - 1
    if (contour_closed(mesh)) nseg = n
    h = 0.0_dp
    do k = 1, nseg
       h = h + norm2(x(:, mesh%contour(modulo(k, n) + 1)) - x(:, mesh%contour(k)))
    end do
    h = h / nseg
  end function mean_contour_segment

  !> Half-width of the square core of a disk of radius `radius` [m].
  pure real(dp) function disk_core_half_width(radius) result(a)
    real(dp), intent(in) :: radius  !< disk radius [m]
    a = core_fraction * radius
  end function disk_core_half_width

  ! ---------------------------------------------------------------- the three shapes

  !> nx x ny quads on [x0, x1] x [y0, y1]; edge sets left, right, bottom, top; contour from corner0.
  subroutine build_rectangle(s, mesh)
    type(solid_spec), intent(in)    :: s     !< the solid (corners [m], nx, ny)
    type(solid_mesh), intent(inout) :: mesh  !< the mesh
    integer, allocatable :: ids(:,:)
    real(dp), allocatable :: x(:,:,:)
    integer :: nx, ny, ne, nb
    nx = s%nx
    ny = s%ny
    if (nx < 1 .or. ny < 1 .or. s%corner1(1) <= s%corner0(1) .or. s%corner1(2) <= s%corner0(2)) &
         call fatal_error(module_name, 'solid '''//trim(s%name)//''': rectangle parameters '// &
         'not checked (NX, NY >= 1, X1 > X0, Y1 > Y0)', exit_internal)
    call allocate_mesh((nx + 1) * (ny + 1), nx * ny, 2 * (nx + ny), &
         [character(len=set_len) :: 'left', 'right', 'bottom', 'top'], 2 * (nx + ny), mesh)
    allocate (ids(0:nx, 0:ny), x(2, 0:nx, 0:ny))
    call number_nodes(ids, 0)
    call ruled_grid(line_points(s%corner0, [s%corner1(1), s%corner0(2)], nx), &
         line_points([s%corner0(1), s%corner1(2)], s%corner1, nx), uniform_parameters(ny), x)
    call store_nodes(ids, x, mesh)
    ne = 0
    call grid_quads(ids, mesh, ne)
    nb = 0
    call add_boundary_path(ids(0:nx, 0), set_bottom, mesh, nb)
    call add_boundary_path(ids(nx, 0:ny), set_right, mesh, nb)
    call add_boundary_path(ids(nx:0:-1, ny), set_top, mesh, nb)
    call add_boundary_path(ids(0, ny:0:-1), set_left, mesh, nb)
    mesh%contour = [ids(0:nx - 1, 0), ids(nx, 0:ny - 1), ids(nx:1:-1, ny), ids(0, ny:1:-1)]
  end subroutine build_rectangle

  !> Full O-grid disk: core n x n, LAYERS rings of 4n quads; edge set contour; contour from angle 0.
  subroutine build_disk(s, mesh)
    type(solid_spec), intent(in)    :: s     !< the solid (centre, radius [m], CONTOUR, LAYERS)
    type(solid_mesh), intent(inout) :: mesh  !< the mesh
    integer, allocatable :: core(:,:), ring(:,:)
    real(dp) :: a, beta, corner(2, 4)
    integer :: n, nl, ne, nb, first
    n = s%n_contour / 4
    nl = s%n_layers
    call allocate_mesh((n + 1)**2 + 4 * n * nl, n**2 + 4 * n * nl, 4 * n, &
         [character(len=set_len) :: 'contour'], 4 * n, mesh)
    ! Odd n: no core node lies at angle 0; the core is turned by half a contour spacing so that
    ! its corners meet the circle nodes they are paired with on straight radial lines.
    beta = -pi / real(4 * n, dp) * real(mod(n, 2), dp)
    a = disk_core_half_width(s%radius)
    corner(:, 1) = s%center + rotated([-a, -a], beta)
    corner(:, 2) = s%center + rotated([a, -a], beta)
    corner(:, 3) = s%center + rotated([-a, a], beta)
    corner(:, 4) = s%center + rotated([a, a], beta)
    allocate (core(0:n, 0:n), ring(0:4 * n, 0:nl))
    call build_core(corner, n, n, mesh, core)
    first = (n + 1) / 2   ! right side of the core: the node at or just above the centre line
    ne = n**2
    call build_ring(s, core, first, 4 * n, .true., mesh, ring, ne)
    nb = 0
    call add_boundary_path(ring(0:4 * n, nl), set_contour, mesh, nb)
    mesh%contour = ring(0:4 * n - 1, nl)
  end subroutine build_disk

  !> Half O-grid disk y >= 0 (centre on the axis): core n x n/2, LAYERS rings of 2n quads; edge
  !> sets contour (the arc, angle 0 to pi) and axis (y = 0, from x = cx - R to cx + R).
  subroutine build_half_disk(s, mesh)
    type(solid_spec), intent(in)    :: s     !< the solid (centre on y = 0, radius [m], ...)
    type(solid_mesh), intent(inout) :: mesh  !< the mesh
    integer, allocatable :: core(:,:), ring(:,:)
    real(dp) :: a, corner(2, 4)
    integer :: n, m, nl, ne, nb
    n = s%n_contour / 4
    m = n / 2
    nl = s%n_layers
    call allocate_mesh((n + 1) * (m + 1) + (2 * n + 1) * nl, n * m + 2 * n * nl, &
         2 * n + n + 2 * nl, [character(len=set_len) :: 'contour', 'axis'], 2 * n + 1, mesh)
    a = disk_core_half_width(s%radius)
    corner(:, 1) = s%center + [-a, 0.0_dp]
    corner(:, 2) = s%center + [a, 0.0_dp]
    corner(:, 3) = s%center + [-a, a]
    corner(:, 4) = s%center + [a, a]
    allocate (core(0:n, 0:m), ring(0:2 * n, 0:nl))
    call build_core(corner, n, m, mesh, core)
    ne = n * m
    call build_ring(s, core, 0, 2 * n, .false., mesh, ring, ne)
    nb = 0
    call add_boundary_path(ring(0:2 * n, nl), set_contour, mesh, nb)
    call add_boundary_path([ring(2 * n, nl:1:-1), core(0:n, 0), ring(0, 1:nl)], set_axis, mesh, nb)
    mesh%contour = ring(0:2 * n, nl)
  end subroutine build_half_disk

  ! ---------------------------------------------------------------- disk blocks

  !> The square (or half-square) core: ni x nj quads between the corners, nodes numbered from 1.
  subroutine build_core(corner, ni, nj, mesh, ids)
    real(dp), intent(in)            :: corner(2, 4)     !< lower-left, lower-right, upper-left, upper-right [m]
    integer, intent(in)             :: ni, nj           !< quads along the bottom side and across
    type(solid_mesh), intent(inout) :: mesh             !< the mesh (nodes and quads 1..ni*nj set)
    integer, intent(out)            :: ids(0:ni, 0:nj)  !< node ids of the core grid
    real(dp), allocatable :: x(:,:,:)
    integer :: ne
    allocate (x(2, 0:ni, 0:nj))
    call number_nodes(ids, 0)
    call ruled_grid(line_points(corner(:, 1), corner(:, 2), ni), &
         line_points(corner(:, 3), corner(:, 4), ni), uniform_parameters(nj), x)
    call store_nodes(ids, x, mesh)
    ne = 0
    call grid_quads(ids, mesh, ne)
  end subroutine build_core

  !> The rings between the core's boundary and the circle: perimeter node k of the core (counted
  !> counter-clockwise from the node at perimeter position `first`) is joined to circle node k
  !> (angle 2 pi k / CONTOUR) by a radial line with the graded layer parameters.
  subroutine build_ring(s, core, first, nk, closed, mesh, ids, ne)
    type(solid_spec), intent(in)    :: s            !< the solid (centre, radius [m], CONTOUR, LAYERS)
    integer, intent(in)             :: core(0:, 0:) !< node ids of the core grid
    integer, intent(in)             :: first        !< perimeter position of ring column 0
    integer, intent(in)             :: nk           !< ring quads around (4n full, 2n half disk)
    logical, intent(in)             :: closed       !< .true.: column nk is column 0 (full disk)
    type(solid_mesh), intent(inout) :: mesh         !< the mesh (core nodes set)
    integer, intent(out)            :: ids(0:nk, 0:s%n_layers)  !< ring node ids (layer 0: core)
    integer, intent(inout)          :: ne           !< quads stored so far
    real(dp), allocatable :: inner(:,:), outer(:,:), x(:,:,:)
    integer :: k, ni, nj, ij(2), nl, next_id
    ni = ubound(core, 1)
    nj = ubound(core, 2)
    nl = s%n_layers
    allocate (inner(2, 0:nk), outer(2, 0:nk), x(2, 0:nk, 0:nl))
    do k = 0, nk
       ij = perimeter_node(ni, nj, first + k)
       ids(k, 0) = core(ij(1), ij(2))
       inner(:, k) = mesh%x0(:, ids(k, 0))
       outer(:, k) = circle_point(s%center, s%radius, k, s%n_contour)
    end do
    next_id = maxval(core)
    call number_nodes(ids(0:nk - 1, 1:nl), next_id)
    if (closed) then
       ids(nk, 1:nl) = ids(0, 1:nl)
    else
       call number_nodes(ids(nk:nk, 1:nl), maxval(ids(0:nk - 1, 1:nl)))
    end if
    call ruled_grid(inner, outer, disk_layer_parameters(s%radius, ni, nl), x)
    call store_nodes(ids, x, mesh)
    ! Ring index k runs counter-clockwise and the layer outwards: (layer, k) is right-handed.
    call grid_quads(transpose(ids), mesh, ne)
  end subroutine build_ring

  !> Layer parameters t(0:nl) along a radial line (0 at the core, 1 on the circle): geometric,
  !> the first layer as thick as a core quad (2 a / n) if a growth ratio in [1, 1.3] allows it.
  function disk_layer_parameters(radius, n, nl) result(t)
    real(dp), intent(in) :: radius  !< disk radius [m]
    integer, intent(in)  :: n       !< core quads along a side (CONTOUR/4)
    integer, intent(in)  :: nl      !< layers
    real(dp) :: t(0:nl)             !< layer parameters [-]
    real(dp) :: first_fraction, growth, lo, hi
    integer :: it, l
    first_fraction = 2.0_dp * disk_core_half_width(radius) / real(n, dp) / &
         (radius - disk_core_half_width(radius))
    growth = 1.0_dp
    if (first_fraction < 1.0_dp / real(nl, dp)) then
       lo = 1.0_dp
       hi = max_layer_growth
       if (geometric_first_fraction(hi, nl) >= first_fraction) then
          growth = hi
       else
          do it = 1, grading_iterations
             growth = 0.5_dp * (lo + hi)
             if (geometric_first_fraction(growth, nl) > first_fraction) then
                lo = growth
             else
                hi = growth
             end if
          end do
       end if
    end if
    t(0) = 0.0_dp
    do l = 1, nl
       t(l) = t(l - 1) + geometric_first_fraction(growth, nl) * growth**(l - 1)
    end do
    t(nl) = 1.0_dp
  end function disk_layer_parameters

  !> Thickness of the first of nl layers growing by `growth`, as a fraction of their total.
  pure real(dp) function geometric_first_fraction(growth, nl) result(f)
    real(dp), intent(in) :: growth  !< thickness ratio of successive layers (>= 1) [-]
    integer, intent(in)  :: nl      !< layers
    integer :: l
    f = 0.0_dp
    do l = 0, nl - 1
       f = f + growth**l
    end do
    f = 1.0_dp / f
  end function geometric_first_fraction

  !> Logical (i, j) of the node at position p (any integer, taken modulo the perimeter) of the
  !> boundary of an ni x nj grid, counted counter-clockwise from (ni, 0): right side up, top,
  !> left side down, bottom.
  pure function perimeter_node(ni, nj, p) result(ij)
    integer, intent(in) :: ni, nj  !< quads of the grid along i and j
    integer, intent(in) :: p       !< perimeter position
    integer :: ij(2)               !< (i, j)
    integer :: q
    q = modulo(p, 2 * (ni + nj))
    if (q <= nj) then
       ij = [ni, q]
    else if (q <= nj + ni) then
       ij = [ni - (q - nj), nj]
    else if (q <= 2 * nj + ni) then
       ij = [0, nj - (q - nj - ni)]
    else
       ij = [q - 2 * nj - ni, 0]
    end if
  end function perimeter_node

  !> Point k of ncircle equally spaced on a circle from angle 0, counter-clockwise (ncircle a
  !> multiple of 4; the angle is reduced to a quadrant, so points on the axes are exact).
  pure function circle_point(center, radius, k, ncircle) result(x)
    real(dp), intent(in) :: center(2)  !< centre [m]
    real(dp), intent(in) :: radius     !< radius [m]
    integer, intent(in)  :: k          !< point index (0: angle 0)
    integer, intent(in)  :: ncircle    !< points on the full circle
    real(dp) :: x(2)                   !< the point [m]
    real(dp) :: theta, u(2)
    integer :: quarter, quadrant
    quarter = ncircle / 4
    quadrant = modulo(k / quarter, 4)
    theta = 0.5_dp * pi * real(modulo(k, quarter), dp) / real(quarter, dp)
    u = [cos(theta), sin(theta)]
    select case (quadrant)
    case (1)
       u = [-u(2), u(1)]
    case (2)
       u = -u
    case (3)
       u = [u(2), -u(1)]
    end select
    x = center + radius * u
  end function circle_point

  !> The vector x turned counter-clockwise by angle beta [rad].
  pure function rotated(x, beta) result(y)
    real(dp), intent(in) :: x(2)  !< the vector [m]
    real(dp), intent(in) :: beta  !< angle [rad]
    real(dp) :: y(2)              !< the turned vector [m]
    y = [cos(beta) * x(1) - sin(beta) * x(2), sin(beta) * x(1) + cos(beta) * x(2)]
  end function rotated

  ! ---------------------------------------------------------------- generic grid tools

  !> Allocate the arrays of mesh and name its edge sets.
  subroutine allocate_mesh(nnode, nelem, nedge, names, ncontour, mesh)
    integer, intent(in)             :: nnode     !< nodes
    integer, intent(in)             :: nelem     !< quads
    integer, intent(in)             :: nedge     !< boundary edges
    character(len=*), intent(in)    :: names(:)  !< edge-set names
    integer, intent(in)             :: ncontour  !< contour nodes
    type(solid_mesh), intent(inout) :: mesh      !< the mesh
    mesh%nnode = nnode
    mesh%nelem = nelem
    mesh%nedge = nedge
    allocate (mesh%x0(2, nnode), mesh%conn(4, nelem), mesh%edge(2, nedge), mesh%edge_set(nedge))
    allocate (mesh%set_names(size(names)), mesh%contour(ncontour))
    mesh%x0 = 0.0_dp
    mesh%conn = 0
    mesh%edge = 0
    mesh%edge_set = 0
    mesh%set_names = names
    mesh%contour = 0
  end subroutine allocate_mesh

  !> Number the entries of ids last + 1, last + 2, ... (first index fastest).
  subroutine number_nodes(ids, last)
    integer, intent(out) :: ids(:,:)  !< node ids of a grid
    integer, intent(in)  :: last      !< the highest id already used
    integer :: i, j
    do j = 1, size(ids, 2)
       do i = 1, size(ids, 1)
          ids(i, j) = last + i + (j - 1) * size(ids, 1)
       end do
    end do
  end subroutine number_nodes

  !> Ruled grid x(:, i, j) = (1 - t(j)) c0(:, i) + t(j) c1(:, i) between two node rows.
  pure subroutine ruled_grid(c0, c1, t, x)
    real(dp), intent(in)  :: c0(:,0:)     !< (2, 0:ni) first row (t = 0) [m]
    real(dp), intent(in)  :: c1(:,0:)     !< (2, 0:ni) last row (t = 1) [m]
    real(dp), intent(in)  :: t(0:)        !< (0:nj) row parameters, t(0) = 0, t(nj) = 1 [-]
    real(dp), intent(out) :: x(:,0:,0:)   !< (2, 0:ni, 0:nj) grid coordinates [m]
    integer :: j
    do j = 0, ubound(t, 1)
       x(:, :, j) = interpolated(c0, c1, t(j))
    end do
  end subroutine ruled_grid

  !> a + t (b - a), evaluated from the nearer end so that it is exactly a at t = 0, exactly b
  !> at t = 1 and exactly a where a = b (nodes on a straight side stay on it).
  elemental real(dp) function interpolated(a, b, t) result(x)
    real(dp), intent(in) :: a  !< value at t = 0
    real(dp), intent(in) :: b  !< value at t = 1
    real(dp), intent(in) :: t  !< parameter in [0, 1] [-]
    real(dp), parameter :: half = 0.5_dp
    if (t <= half) then
       x = a + t * (b - a)
    else
       x = b + (1.0_dp - t) * (a - b)
    end if
  end function interpolated

  !> n + 1 equally spaced points from p0 to p1 (both exact).
  pure function line_points(p0, p1, n) result(x)
    real(dp), intent(in) :: p0(2), p1(2)  !< end points [m]
    integer, intent(in)  :: n             !< intervals
    real(dp) :: x(2, 0:n)                 !< the points [m]
    real(dp) :: t(0:n)
    integer :: i
    t = uniform_parameters(n)
    do i = 0, n
       x(:, i) = interpolated(p0, p1, t(i))
    end do
  end function line_points

  !> Parameters i / n, i = 0..n (the last exactly 1).
  pure function uniform_parameters(n) result(t)
    integer, intent(in) :: n  !< intervals
    real(dp) :: t(0:n)        !< the parameters [-]
    integer :: i
    do i = 0, n
       t(i) = real(i, dp) / real(n, dp)
    end do
  end function uniform_parameters

  !> Copy grid coordinates to the mesh nodes: x0(:, ids(i, j)) = x(:, i, j).
  subroutine store_nodes(ids, x, mesh)
    integer, intent(in)             :: ids(0:, 0:)  !< (0:ni, 0:nj) node ids
    real(dp), intent(in)            :: x(:, 0:, 0:) !< (2, 0:ni, 0:nj) coordinates [m]
    type(solid_mesh), intent(inout) :: mesh         !< the mesh
    integer :: i, j
    do j = 0, ubound(ids, 2)
       do i = 0, ubound(ids, 1)
          mesh%x0(:, ids(i, j)) = x(:, i, j)
       end do
    end do
  end subroutine store_nodes

  !> Append the quads of a grid of node ids: (i, j), (i+1, j), (i+1, j+1), (i, j+1), which is
  !> counter-clockwise when the map (i, j) -> x is right-handed.
  subroutine grid_quads(ids, mesh, ne)
    integer, intent(in)             :: ids(0:, 0:)  !< (0:ni, 0:nj) node ids
    type(solid_mesh), intent(inout) :: mesh         !< the mesh
    integer, intent(inout)          :: ne           !< quads stored so far
    integer :: i, j
    do j = 0, ubound(ids, 2) - 1
       do i = 0, ubound(ids, 1) - 1
          ne = ne + 1
          mesh%conn(:, ne) = [ids(i, j), ids(i + 1, j), ids(i + 1, j + 1), ids(i, j + 1)]
       end do
    end do
  end subroutine grid_quads

  !> Append the boundary edges nodes(k) -> nodes(k+1) of edge set `set`.
  subroutine add_boundary_path(nodes, set, mesh, nb)
    integer, intent(in)             :: nodes(:)  !< node ids along the path, solid on the left
    integer, intent(in)             :: set       !< edge-set index (into mesh%set_names)
    type(solid_mesh), intent(inout) :: mesh      !< the mesh
    integer, intent(inout)          :: nb        !< edges stored so far
    integer :: k
    do k = 1, size(nodes) - 1
       nb = nb + 1
       mesh%edge(:, nb) = [nodes(k), nodes(k + 1)]
       mesh%edge_set(nb) = set
    end do
  end subroutine add_boundary_path
end module solid_meshes
