!> Purpose: test of api_f95/solid/solid_meshes (build_solid_mesh). Rectangles: node, quad and edge
!> counts, area exact (1e-12 relative), edge sets complete, on their sides and oriented (solid
!> on the left), contour counter-clockwise from corner0. Disks (CONTOUR 8..128, LAYERS 1, 4, 8):
!> mesh area = area of the contour polygon (1e-12), which is the inscribed N-gon
!> (N/2) R^2 sin(2 pi/N) (1e-12) and tends to pi R^2 at order 2 (observed order 2 +- 0.05);
!> contour nodes at distance R (1e-12) and angle 2 pi k/N (1e-12); minimum scaled Jacobian
!> > 0.3, also over every CONTOUR 8..256 (multiples of 4) x LAYERS 1..12. Half disks: area half
!> the full disk's (1e-12), axis nodes at y = 0 exactly, contour from angle 0 to pi.
!> Elliptic disks (*DISK RY: semi-axes a = R along x, b = RY along y; a = 2 m, b = 1 m and 3 m;
!> CONTOUR 64, LAYERS 4, contour spacing about 0.15-0.25 m): mesh area vs the inscribed
!> polygon (N/2) a b sin(2 pi/N) (1e-12) and vs pi a b within 2e-3 (the polygon's defect
!> 1 - N sin(2 pi/N)/(2 pi) = 1.6e-3 at N = 64); contour nodes on the ellipse
!> (x/a)^2 + (y/b)^2 = 1 (1e-12); minimum scaled Jacobian > 0.3; half ellipse (axisymmetric):
!> area half the full one's (1e-12), axis nodes at y = 0.
!> Exit 0 if every check passes, 1 otherwise.
program test_solid_meshes
  use pakfsi_kinds, only: dp
  use model_types, only: solid_spec, shape_disk, shape_rectangle
  use mesh_types, only: solid_mesh
  use solid_meshes, only: build_solid_mesh, edge_set_index
  implicit none
  real(dp), parameter :: pi = 3.14159265358979323846264338327950288_dp
  real(dp), parameter :: rtol_exact = 1.0e-12_dp    !< relative tolerance of exact identities
  real(dp), parameter :: min_jacobian_bound = 0.3_dp !< required minimum scaled Jacobian
  real(dp), parameter :: order_tolerance = 0.05_dp   !< tolerance on the observed order 2
  integer, parameter :: disk_contours(5) = [8, 16, 32, 64, 128]
  integer, parameter :: disk_layers(3) = [1, 4, 8]
  integer, parameter :: sweep_max_contour = 256, sweep_max_layers = 12
  real(dp), parameter :: disk_center(2) = [0.5_dp, -0.25_dp]  !< [m]
  real(dp), parameter :: disk_radius = 2.0_dp                  !< [m]
  integer :: failures

  failures = 0
  call test_rectangles(failures)
  call test_disks(failures)
  call test_disk_convergence(failures)
  call test_half_disks(failures)
  call test_quality_sweep(failures)
  call test_ellipses(failures)
  if (failures == 0) then
     print '(a)', 'PASS'
  else
     print '(a,i0,a)', 'FAIL: ', failures, ' checks failed'
     error stop 1
  end if

contains

  ! ---------------------------------------------------------------- the cases

  !> Rectangles of several nx x ny on [0.1, 1.3] x [-0.2, 0.5] m.
  subroutine test_rectangles(failures)
    integer, intent(inout) :: failures  !< failed checks so far
    integer, parameter :: cases(2, 5) = reshape([1, 1, 3, 2, 7, 5, 16, 4, 2, 9], [2, 5])
    character(len=8), parameter :: sides(4) = [character(len=8) :: 'left', 'right', 'bottom', 'top']
    type(solid_spec) :: s
    type(solid_mesh) :: mesh
    character(len=64) :: label
    real(dp) :: area, exact
    integer :: ic, k, nx, ny, expected(4)
    do ic = 1, size(cases, 2)
       nx = cases(1, ic)
       ny = cases(2, ic)
       s = rectangle_spec([0.1_dp, -0.2_dp], [1.3_dp, 0.5_dp], nx, ny)
       call build_solid_mesh(s, .false., mesh)
       write (label, '(a,i0,a,i0)') 'rectangle ', nx, ' x ', ny
       call check_counts(label, mesh, (nx + 1) * (ny + 1), nx * ny, 2 * (nx + ny), failures)
       exact = (s%corner1(1) - s%corner0(1)) * (s%corner1(2) - s%corner0(2))
       area = mesh_area(mesh)
       call check_close(trim(label)//': mesh area [m^2] vs (X1-X0)(Y1-Y0)', area, exact, &
            rtol_exact, failures)
       call check_boundary_edges(label, mesh, failures)
       expected = [ny, ny, nx, nx]
       do k = 1, 4
          call check_side_set(label, mesh, trim(sides(k)), expected(k), s, failures)
       end do
       call check_true(trim(label)//': contour starts at corner0 (X0, Y0)', &
            all(mesh%x0(:, mesh%contour(1)) == s%corner0), failures)
       call check_close(trim(label)//': contour polygon area (> 0: counter-clockwise) [m^2]', &
            polygon_area(mesh, mesh%contour, .true.), exact, rtol_exact, failures)
       call check_contour_is_boundary(label, mesh, .true., failures)
       call check_min_jacobian(label, mesh, 1.0_dp - 1.0e-6_dp, failures)
    end do
  end subroutine test_rectangles

  !> Full disks: CONTOUR in disk_contours x LAYERS in disk_layers.
  subroutine test_disks(failures)
    integer, intent(inout) :: failures  !< failed checks so far
    type(solid_spec) :: s
    type(solid_mesh) :: mesh
    character(len=64) :: label
    real(dp) :: inscribed
    integer :: ic, il, nc, nl, n
    do ic = 1, size(disk_contours)
       do il = 1, size(disk_layers)
          nc = disk_contours(ic)
          nl = disk_layers(il)
          n = nc / 4
          s = disk_spec(disk_center, nc, nl)
          call build_solid_mesh(s, .false., mesh)
          write (label, '(a,i0,a,i0)') 'disk CONTOUR=', nc, ' LAYERS=', nl
          call check_counts(label, mesh, (n + 1)**2 + 4 * n * nl, n**2 + 4 * n * nl, nc, failures)
          call check_close(trim(label)//': mesh area vs contour polygon area [m^2]', &
               mesh_area(mesh), polygon_area(mesh, mesh%contour, .true.), rtol_exact, failures)
          inscribed = 0.5_dp * real(nc, dp) * disk_radius**2 * sin(2.0_dp * pi / real(nc, dp))
          call check_close(trim(label)//': contour polygon area vs (N/2) R^2 sin(2 pi/N) [m^2]', &
               polygon_area(mesh, mesh%contour, .true.), inscribed, rtol_exact, failures)
          call check_contour_on_circle(label, mesh, s, nc, 0, failures)
          call check_boundary_edges(label, mesh, failures)
          call check_contour_is_boundary(label, mesh, .true., failures)
          call check_true(trim(label)//': every boundary edge is in set contour', &
               all(mesh%edge_set == edge_set_index(mesh, 'contour')) .and. &
               size(mesh%set_names) == 1, failures)
          call check_min_jacobian(label, mesh, min_jacobian_bound, failures)
          call check_layer_grading(label, mesh, s, failures)
       end do
    end do
  end subroutine test_disks

  !> The contour polygon's area tends to pi R^2 at order 2 in 1/CONTOUR.
  subroutine test_disk_convergence(failures)
    integer, intent(inout) :: failures  !< failed checks so far
    type(solid_mesh) :: mesh
    real(dp) :: error(size(disk_contours)), order
    integer :: ic
    do ic = 1, size(disk_contours)
       call build_solid_mesh(disk_spec(disk_center, disk_contours(ic), 4), .false., mesh)
       error(ic) = 1.0_dp - mesh_area(mesh) / (pi * disk_radius**2)
       print '(a,i0,a,es12.5)', 'disk CONTOUR=', disk_contours(ic), &
            ': relative area defect 1 - A/(pi R^2) = ', error(ic)
    end do
    do ic = 2, size(disk_contours)
       order = log(error(ic - 1) / error(ic)) / log(real(disk_contours(ic), dp) / &
            real(disk_contours(ic - 1), dp))
       call check_close('observed order of the area defect, CONTOUR '// &
            int_text(disk_contours(ic - 1))//' -> '//int_text(disk_contours(ic))//' (reference 2)', &
            order, 2.0_dp, order_tolerance / 2.0_dp, failures)
    end do
  end subroutine test_disk_convergence

  !> Elliptic disks (RY /= R): area vs pi a b and the inscribed polygon, contour on the ellipse,
  !> quad quality; the half ellipse of an axisymmetric model.
  subroutine test_ellipses(failures)
    integer, intent(inout) :: failures  !< failed checks so far
    integer, parameter :: nc = 64, nl = 4
    real(dp), parameter :: semi_y(2) = [1.0_dp, 3.0_dp]   !< b [m] (a = disk_radius = 2 m)
    real(dp), parameter :: rtol_pi_ab = 2.0e-3_dp
    type(solid_spec) :: s
    type(solid_mesh) :: mesh, half
    character(len=64) :: label
    real(dp) :: a, b, on_ellipse
    integer :: ib, k
    do ib = 1, size(semi_y)
       s = disk_spec(disk_center, nc, nl)
       s%radius_y = semi_y(ib)
       a = s%radius
       b = s%radius_y
       call build_solid_mesh(s, .false., mesh)
       write (label, '(a,f3.1,a,f3.1,a,i0)') 'ellipse a=', a, ' b=', b, ' CONTOUR=', nc
       print '(2a,es12.5)', trim(label), ': relative area defect 1 - A/(pi a b) = ', &
            1.0_dp - mesh_area(mesh) / (pi * a * b)
       call check_close(trim(label)//': mesh area vs pi a b [m^2]', mesh_area(mesh), &
            pi * a * b, rtol_pi_ab, failures)
       call check_close(trim(label)//': mesh area vs (N/2) a b sin(2 pi/N) [m^2]', &
            mesh_area(mesh), 0.5_dp * real(nc, dp) * a * b * sin(2.0_dp * pi / real(nc, dp)), &
            rtol_exact, failures)
       on_ellipse = 0.0_dp
       do k = 1, size(mesh%contour)
          associate (x => mesh%x0(:, mesh%contour(k)) - disk_center)
            on_ellipse = max(on_ellipse, abs((x(1) / a)**2 + (x(2) / b)**2 - 1.0_dp))
          end associate
       end do
       call check_close(trim(label)//': max |(x/a)^2 + (y/b)^2 - 1| over the contour', &
            1.0_dp + on_ellipse, 1.0_dp, rtol_exact, failures)
       call check_boundary_edges(label, mesh, failures)
       call check_contour_is_boundary(label, mesh, .true., failures)
       call check_min_jacobian(label, mesh, min_jacobian_bound, failures)
       s%center = [disk_center(1), 0.0_dp]
       call build_solid_mesh(s, .false., mesh)
       call build_solid_mesh(s, .true., half)
       call check_close(trim(label)//' half: mesh area vs half the full ellipse''s [m^2]', &
            mesh_area(half), 0.5_dp * mesh_area(mesh), rtol_exact, failures)
       call check_true(trim(label)//' half: no node below the axis', &
            all(half%x0(2, :) >= 0.0_dp), failures)
       call check_min_jacobian(trim(label)//' half', half, min_jacobian_bound, failures)
    end do
  end subroutine test_ellipses

  !> Half disks (axisymmetric) centred on the axis: area half the full disk's, the axis exact.
  subroutine test_half_disks(failures)
    integer, intent(inout) :: failures  !< failed checks so far
    real(dp), parameter :: axis_center(2) = [0.5_dp, 0.0_dp]  !< [m]
    type(solid_spec) :: s
    type(solid_mesh) :: mesh, full
    character(len=64) :: label
    integer :: ic, il, nc, nl, n, ia, k
    logical :: on_axis
    do ic = 1, size(disk_contours)
       do il = 1, size(disk_layers)
          nc = disk_contours(ic)
          nl = disk_layers(il)
          n = nc / 4
          s = disk_spec(axis_center, nc, nl)
          call build_solid_mesh(s, .true., mesh)
          call build_solid_mesh(s, .false., full)
          write (label, '(a,i0,a,i0)') 'half disk CONTOUR=', nc, ' LAYERS=', nl
          call check_counts(label, mesh, (n + 1) * (n / 2 + 1) + (2 * n + 1) * nl, &
               n * (n / 2) + 2 * n * nl, 2 * n + n + 2 * nl, failures)
          call check_close(trim(label)//': mesh area vs half the full disk''s [m^2]', &
               mesh_area(mesh), 0.5_dp * mesh_area(full), rtol_exact, failures)
          call check_contour_on_circle(label, mesh, s, nc, 1, failures)
          call check_boundary_edges(label, mesh, failures)
          call check_contour_is_boundary(label, mesh, .false., failures)
          ia = edge_set_index(mesh, 'axis')
          on_axis = ia > 0 .and. count(mesh%edge_set == ia) == n + 2 * nl
          do k = 1, mesh%nedge
             if (mesh%edge_set(k) == ia) on_axis = on_axis .and. &
                  all(mesh%x0(2, mesh%edge(:, k)) == 0.0_dp) .and. &
                  mesh%x0(1, mesh%edge(2, k)) > mesh%x0(1, mesh%edge(1, k))
          end do
          call check_true(trim(label)//': axis set: '//int_text(n + 2 * nl)// &
               ' edges, every node y = 0 exactly, running in +x (solid on the left)', &
               on_axis, failures)
          call check_true(trim(label)//': no node has y < 0, every node with y = 0 is on '// &
               'an axis edge', axis_nodes_complete(mesh, ia), failures)
          call check_min_jacobian(label, mesh, min_jacobian_bound, failures)
       end do
    end do
  end subroutine test_half_disks

  !> Minimum scaled Jacobian over every CONTOUR 8..256 (multiples of 4; half disks: of 8)
  !> and LAYERS 1..12.
  subroutine test_quality_sweep(failures)
    integer, intent(inout) :: failures  !< failed checks so far
    type(solid_mesh) :: mesh
    real(dp) :: worst(2), q
    integer :: nc, nl, worst_at(2, 2), half
    logical :: axisymmetric
    worst = huge(1.0_dp)
    worst_at = 0
    do half = 1, 2
       axisymmetric = half == 2
       do nc = 8, sweep_max_contour, 4 * half
          do nl = 1, sweep_max_layers
             call build_solid_mesh(disk_spec([0.0_dp, 0.0_dp], nc, nl), axisymmetric, mesh)
             q = min_scaled_jacobian(mesh)
             if (q < worst(half)) then
                worst(half) = q
                worst_at(:, half) = [nc, nl]
             end if
          end do
       end do
    end do
    call check_true('sweep, full disks CONTOUR 8..256 step 4 x LAYERS 1..12: min scaled '// &
         'Jacobian > 0.3, measured '//real_text(worst(1))//' at CONTOUR='// &
         int_text(worst_at(1, 1))//' LAYERS='//int_text(worst_at(2, 1)), &
         worst(1) > min_jacobian_bound, failures)
    call check_true('sweep, half disks CONTOUR 8..256 step 8 x LAYERS 1..12: min scaled '// &
         'Jacobian > 0.3, measured '//real_text(worst(2))//' at CONTOUR='// &
         int_text(worst_at(1, 2))//' LAYERS='//int_text(worst_at(2, 2)), &
         worst(2) > min_jacobian_bound, failures)
  end subroutine test_quality_sweep

  ! ---------------------------------------------------------------- specs

  !> A rectangle solid on [x0, x1] with nx x ny quads.
  function rectangle_spec(x0, x1, nx, ny) result(s)
    real(dp), intent(in) :: x0(2), x1(2)  !< lower-left and upper-right corners [m]
    integer, intent(in)  :: nx, ny        !< quads along x and y
    type(solid_spec) :: s                 !< the solid
    s%name = 'rect'
    s%shape = shape_rectangle
    s%corner0 = x0
    s%corner1 = x1
    s%nx = nx
    s%ny = ny
  end function rectangle_spec

  !> A disk solid of radius disk_radius.
  function disk_spec(center, n_contour, n_layers) result(s)
    real(dp), intent(in) :: center(2)  !< centre [m]
    integer, intent(in)  :: n_contour  !< contour nodes of the full circle
    integer, intent(in)  :: n_layers   !< ring layers
    type(solid_spec) :: s              !< the solid
    s%name = 'disk'
    s%shape = shape_disk
    s%center = center
    s%radius = disk_radius
    s%n_contour = n_contour
    s%n_layers = n_layers
  end function disk_spec

  ! ---------------------------------------------------------------- checks

  !> Node, quad and boundary-edge counts against their formulas; every node used.
  subroutine check_counts(label, mesh, nnode, nelem, nedge, failures)
    character(len=*), intent(in) :: label                !< case name
    type(solid_mesh), intent(in) :: mesh                 !< the mesh
    integer, intent(in)          :: nnode, nelem, nedge  !< expected counts
    integer, intent(inout)       :: failures             !< failed checks so far
    logical :: used(mesh%nnode)
    integer :: e
    used = .false.
    do e = 1, mesh%nelem
       used(mesh%conn(:, e)) = .true.
    end do
    call check_true(trim(label)//': counts nodes/quads/edges reference '//int_text(nnode)//'/'// &
         int_text(nelem)//'/'//int_text(nedge)//', measured '//int_text(mesh%nnode)//'/'// &
         int_text(mesh%nelem)//'/'//int_text(mesh%nedge)//'; every node in a quad', &
         mesh%nnode == nnode .and. mesh%nelem == nelem .and. mesh%nedge == nedge .and. &
         size(mesh%x0, 2) == nnode .and. all(used), failures)
  end subroutine check_counts

  !> The mesh's edge list is exactly its topological boundary (element edges whose reverse is no
  !> element edge), each once and in the direction of its element (solid on the left).
  subroutine check_boundary_edges(label, mesh, failures)
    character(len=*), intent(in) :: label     !< case name
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    integer, intent(inout)       :: failures  !< failed checks so far
    integer :: first(mesh%nnode + 1), target(4 * mesh%nelem), e, c, a, b, slot, nboundary
    logical :: listed(4 * mesh%nelem), ok
    call directed_edges(mesh, first, target)
    listed = .false.
    ok = .true.
    do e = 1, mesh%nedge
       a = mesh%edge(1, e)
       b = mesh%edge(2, e)
       slot = edge_slot(first, target, a, b)
       ok = ok .and. slot > 0 .and. edge_slot(first, target, b, a) == 0
       if (slot > 0) then
          ok = ok .and. .not. listed(slot)
          listed(slot) = .true.
       end if
    end do
    nboundary = 0
    do a = 1, mesh%nnode
       do c = first(a), first(a + 1) - 1
          if (edge_slot(first, target, target(c), a) == 0) nboundary = nboundary + 1
          ok = ok .and. edge_slot(first, target, a, target(c)) == c   ! no repeated element edge
       end do
    end do
    call check_true(trim(label)//': boundary edges complete (topological boundary '// &
         int_text(nboundary)//', listed '//int_text(mesh%nedge)//'), each once, solid on the left', &
         ok .and. nboundary == mesh%nedge, failures)
  end subroutine check_boundary_edges

  !> Edge set `name` of a rectangle: `expected` edges, all on the side's line.
  subroutine check_side_set(label, mesh, name, expected, s, failures)
    character(len=*), intent(in) :: label     !< case name
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    character(len=*), intent(in) :: name      !< left, right, bottom or top
    integer, intent(in)          :: expected  !< edges on that side
    type(solid_spec), intent(in) :: s         !< the rectangle
    integer, intent(inout)       :: failures  !< failed checks so far
    integer :: k, set, axis
    real(dp) :: value
    logical :: ok
    set = edge_set_index(mesh, name)
    select case (name)
    case ('left')
       axis = 1
       value = s%corner0(1)
    case ('right')
       axis = 1
       value = s%corner1(1)
    case ('bottom')
       axis = 2
       value = s%corner0(2)
    case default
       axis = 2
       value = s%corner1(2)
    end select
    ok = set > 0 .and. count(mesh%edge_set == set) == expected
    do k = 1, mesh%nedge
       if (mesh%edge_set(k) == set) ok = ok .and. all(mesh%x0(axis, mesh%edge(:, k)) == value)
    end do
    call check_true(trim(label)//': set '//name//': '//int_text(expected)// &
         ' edges, all on the side', ok, failures)
  end subroutine check_side_set

  !> Consecutive contour nodes are joined by listed boundary edges (closed: the last to the
  !> first too), and the contour holds each node once.
  subroutine check_contour_is_boundary(label, mesh, closed, failures)
    character(len=*), intent(in) :: label     !< case name
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    logical, intent(in)          :: closed    !< the contour is a closed loop
    integer, intent(inout)       :: failures  !< failed checks so far
    integer :: k, nc, a, b
    logical :: ok
    nc = size(mesh%contour)
    ok = .true.
    do k = 1, nc
       ok = ok .and. count(mesh%contour == mesh%contour(k)) == 1
       if (k == nc .and. .not. closed) exit
       a = mesh%contour(k)
       b = mesh%contour(modulo(k, nc) + 1)
       ok = ok .and. any(mesh%edge(1, :) == a .and. mesh%edge(2, :) == b)
    end do
    call check_true(trim(label)//': contour of '//int_text(nc)//' distinct nodes follows '// &
         'the boundary edges in their direction', ok, failures)
  end subroutine check_contour_is_boundary

  !> Contour nodes at distance R and angle 2 pi k / N from the centre, from angle 0;
  !> half = 1: the half circle, N/2 + 1 nodes from angle 0 to pi.
  subroutine check_contour_on_circle(label, mesh, s, nc, half, failures)
    character(len=*), intent(in) :: label     !< case name
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    type(solid_spec), intent(in) :: s         !< the disk
    integer, intent(in)          :: nc        !< CONTOUR
    integer, intent(in)          :: half      !< 0 full disk, 1 half disk
    integer, intent(inout)       :: failures  !< failed checks so far
    real(dp) :: d(2), worst_radius, worst_angle, angle
    integer :: k, expected
    expected = nc / (1 + half) + half
    worst_radius = 0.0_dp
    worst_angle = 0.0_dp
    do k = 1, size(mesh%contour)
       d = mesh%x0(:, mesh%contour(k)) - s%center
       worst_radius = max(worst_radius, abs(norm2(d) - s%radius) / s%radius)
       angle = modulo(atan2(d(2), d(1)), 2.0_dp * pi)
       worst_angle = max(worst_angle, abs(angle - 2.0_dp * pi * real(k - 1, dp) / real(nc, dp)))
    end do
    call check_true(trim(label)//': contour '//int_text(expected)//' nodes, |x - c| = R '// &
         '(measured worst relative '//real_text(worst_radius)//'), angle 2 pi k/N from 0 '// &
         '(measured worst '//real_text(worst_angle)//' rad), tolerance 1e-12', &
         size(mesh%contour) == expected .and. worst_radius <= rtol_exact .and. &
         worst_angle <= rtol_exact, failures)
  end subroutine check_contour_on_circle

  !> Along the ray from the centre at angle 0 (CONTOUR/4 even: a grid line): the core spacing
  !> is uniform and the ring layers grow outwards by a ratio in [1, max_growth].
  subroutine check_layer_grading(label, mesh, s, failures)
    character(len=*), intent(in) :: label     !< case name
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    type(solid_spec), intent(in) :: s         !< the disk
    integer, intent(inout)       :: failures  !< failed checks so far
    real(dp), parameter :: max_growth = 1.3_dp     !< largest accepted layer ratio [-]
    real(dp), parameter :: ray_tolerance = 1.0e-12_dp  !< |y - cy| / R on the ray
    real(dp) :: r(mesh%nnode), h(mesh%nnode), ratio_lo, ratio_hi
    integer :: k, nr, n
    n = s%n_contour / 4
    nr = 0
    do k = 1, mesh%nnode
       if (abs(mesh%x0(2, k) - s%center(2)) <= ray_tolerance * s%radius .and. &
            mesh%x0(1, k) >= s%center(1) - ray_tolerance * s%radius) then
          nr = nr + 1
          r(nr) = mesh%x0(1, k) - s%center(1)
       end if
    end do
    call sort_reals(r(1:nr))
    h(1:nr - 1) = r(2:nr) - r(1:nr - 1)
    ratio_lo = huge(1.0_dp)
    ratio_hi = 0.0_dp
    do k = n / 2 + 1, nr - 2
       ratio_lo = min(ratio_lo, h(k + 1) / h(k))
       ratio_hi = max(ratio_hi, h(k + 1) / h(k))
    end do
    if (nr - 2 < n / 2 + 1) then
       ratio_lo = 1.0_dp
       ratio_hi = 1.0_dp
    end if
    call check_true(trim(label)//': ray at angle 0: '//int_text(n / 2 + s%n_layers + 1)// &
         ' nodes, core spacing uniform, layer ratios in [1, 1.3], measured ['// &
         real_text(ratio_lo)//', '//real_text(ratio_hi)//'], first layer / core quad '// &
         real_text(h(n / 2 + 1) / h(1)), nr == n / 2 + s%n_layers + 1 .and. &
         maxval(h(1:n / 2)) - minval(h(1:n / 2)) <= ray_tolerance * s%radius .and. &
         ratio_lo >= 1.0_dp - ray_tolerance .and. ratio_hi <= max_growth + ray_tolerance, failures)
  end subroutine check_layer_grading

  !> Sort reals ascending (insertion sort: short lists).
  subroutine sort_reals(x)
    real(dp), intent(inout) :: x(:)  !< the values
    real(dp) :: v
    integer :: i, j
    do i = 2, size(x)
       v = x(i)
       j = i - 1
       do while (j >= 1)
          if (x(j) <= v) exit
          x(j + 1) = x(j)
          j = j - 1
       end do
       x(j + 1) = v
    end do
  end subroutine sort_reals

  !> Minimum scaled Jacobian of the mesh above `bound`.
  subroutine check_min_jacobian(label, mesh, bound, failures)
    character(len=*), intent(in) :: label     !< case name
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    real(dp), intent(in)         :: bound     !< required minimum
    integer, intent(inout)       :: failures  !< failed checks so far
    real(dp) :: q
    q = min_scaled_jacobian(mesh)
    call check_true(trim(label)//': min scaled Jacobian '//real_text(q)//' > '// &
         real_text(bound), q > bound, failures)
  end subroutine check_min_jacobian

  !> Half disk: no node below the axis, and the nodes on it are exactly the axis edges' nodes.
  logical function axis_nodes_complete(mesh, ia) result(ok)
    type(solid_mesh), intent(in) :: mesh  !< the mesh
    integer, intent(in)          :: ia    !< index of the axis edge set
    logical :: on_edge(mesh%nnode)
    integer :: k
    on_edge = .false.
    do k = 1, mesh%nedge
       if (mesh%edge_set(k) == ia) on_edge(mesh%edge(:, k)) = .true.
    end do
    ok = all(mesh%x0(2, :) >= 0.0_dp) .and. all(on_edge .eqv. mesh%x0(2, :) == 0.0_dp)
  end function axis_nodes_complete

  ! ---------------------------------------------------------------- measures

  !> Sum of the signed quad areas (shoelace) [m^2].
  real(dp) function mesh_area(mesh) result(area)
    type(solid_mesh), intent(in) :: mesh  !< the mesh
    integer :: e
    area = 0.0_dp
    do e = 1, mesh%nelem
       area = area + polygon_area(mesh, mesh%conn(:, e), .true.)
    end do
  end function mesh_area

  !> Signed (shoelace) area of the polygon through the nodes, closed by its last-to-first side
  !> if `closed` [m^2].
  real(dp) function polygon_area(mesh, nodes, closed) result(area)
    type(solid_mesh), intent(in) :: mesh      !< the mesh
    integer, intent(in)          :: nodes(:)  !< node ids in order
    logical, intent(in)          :: closed    !< close the polygon
    real(dp) :: a(2), b(2)
    integer :: k, n
    n = size(nodes)
    area = 0.0_dp
    do k = 1, n
       if (k == n .and. .not. closed) exit
       a = mesh%x0(:, nodes(k))
       b = mesh%x0(:, nodes(modulo(k, n) + 1))
       area = area + 0.5_dp * (a(1) * b(2) - b(1) * a(2))
    end do
  end function polygon_area

  !> Smallest scaled Jacobian over all quad corners: cross(e1, e2) / (|e1| |e2|) with e1, e2 the
  !> edges from the corner to the next and the previous node (1 for a rectangle, <= 0 inverted).
  real(dp) function min_scaled_jacobian(mesh) result(q)
    type(solid_mesh), intent(in) :: mesh  !< the mesh
    real(dp) :: e1(2), e2(2)
    integer :: e, c
    q = huge(1.0_dp)
    do e = 1, mesh%nelem
       do c = 1, 4
          e1 = mesh%x0(:, mesh%conn(modulo(c, 4) + 1, e)) - mesh%x0(:, mesh%conn(c, e))
          e2 = mesh%x0(:, mesh%conn(modulo(c + 2, 4) + 1, e)) - mesh%x0(:, mesh%conn(c, e))
          q = min(q, (e1(1) * e2(2) - e1(2) * e2(1)) / (norm2(e1) * norm2(e2)))
       end do
    end do
  end function min_scaled_jacobian

  !> The directed element edges a -> b (counter-clockwise in each quad) grouped by a:
  !> target(first(a) : first(a+1) - 1) are the b.
  subroutine directed_edges(mesh, first, target)
    type(solid_mesh), intent(in) :: mesh                    !< the mesh
    integer, intent(out)         :: first(mesh%nnode + 1)   !< start of each node's group
    integer, intent(out)         :: target(4 * mesh%nelem)  !< edge end nodes
    integer :: fill(mesh%nnode), e, c, a
    first = 0
    do e = 1, mesh%nelem
       do c = 1, 4
          first(mesh%conn(c, e) + 1) = first(mesh%conn(c, e) + 1) + 1
       end do
    end do
    first(1) = 1
    do a = 1, mesh%nnode
       first(a + 1) = first(a + 1) + first(a)
    end do
    fill = first(1:mesh%nnode)
    do e = 1, mesh%nelem
       do c = 1, 4
          a = mesh%conn(c, e)
          target(fill(a)) = mesh%conn(modulo(c, 4) + 1, e)
          fill(a) = fill(a) + 1
       end do
    end do
  end subroutine directed_edges

  !> Slot of the directed element edge a -> b in target, 0 if there is none.
  pure integer function edge_slot(first, target, a, b) result(slot)
    integer, intent(in) :: first(:)   !< group starts (directed_edges)
    integer, intent(in) :: target(:)  !< edge end nodes (directed_edges)
    integer, intent(in) :: a, b       !< the edge's nodes
    do slot = first(a), first(a + 1) - 1
       if (target(slot) == b) return
    end do
    slot = 0
  end function edge_slot

  ! ---------------------------------------------------------------- reporting

  !> Report a check "what: ok|FAIL"; count a failure.
  subroutine check_true(what, ok, failures)
    character(len=*), intent(in) :: what      !< what is checked, with reference and measurement
    logical, intent(in)          :: ok        !< the outcome
    integer, intent(inout)       :: failures  !< failed checks so far
    if (ok) then
       print '(2a)', trim(what), ': ok'
    else
       print '(2a)', trim(what), ': FAIL'
       failures = failures + 1
    end if
  end subroutine check_true

  !> Report |measured - reference| <= rtol |reference|.
  subroutine check_close(what, measured, reference, rtol, failures)
    character(len=*), intent(in) :: what       !< what is checked
    real(dp), intent(in)         :: measured   !< measured value
    real(dp), intent(in)         :: reference  !< reference value
    real(dp), intent(in)         :: rtol       !< relative tolerance
    integer, intent(inout)       :: failures   !< failed checks so far
    character(len=160) :: text
    write (text, '(a,es22.15,a,es22.15,a,es9.2)') ' reference ', reference, ', measured ', &
         measured, ', rtol ', rtol
    call check_true(what//trim(text), abs(measured - reference) <= rtol * abs(reference), failures)
  end subroutine check_close

  !> Decimal text of an integer.
  function int_text(i) result(text)
    integer, intent(in) :: i               !< the integer
    character(len=:), allocatable :: text  !< its text
    character(len=24) :: buffer
    write (buffer, '(i0)') i
    text = trim(buffer)
  end function int_text

  !> Short text of a real.
  function real_text(x) result(text)
    real(dp), intent(in) :: x              !< the number
    character(len=:), allocatable :: text  !< its text
    character(len=32) :: buffer
    write (buffer, '(es12.5)') x
    text = trim(adjustl(buffer))
  end function real_text
end program test_solid_meshes
