!> Purpose: the fluid-solid interface of an FSI step (DESIGN.md section 3). The current contour
!> of every solid becomes part of the fluid PSLG through every other contour node: a free solid
!> is a hole; a solid clamped to a circle obstacle (a flag on a cylinder) is spliced into the
!> obstacle's loop, its clamped edge hidden inside; a half disk on the axis of an axisymmetric
!> model interrupts the axis of the outer boundary. After meshgen + tri2quad the edge midpoints
!> of those segments are placed exactly on the contour nodes in between, so every fluid node on
!> a solid contour is a solid contour node and vice versa. The map fluid node <-> contour node is
!> what the numbering shares equations through.
module fsi_interface
  use pakfsi_kinds, only: dp
  use model_types, only: model, boundary_part, bc_interface, obstacle_circle, size_source
  use mesh_types, only: pslg, quad_mesh, solid_mesh
  use pslg_builder, only: build_fluid_pslg, obstacle_splice, loop_splice
  use solid_problem, only: solid_state
  use error_handling, only: fatal_error, exit_internal, exit_bad_input, exit_numerical, &
       warning_message
  use mesh_repair, only: repair_inverted_elements, first_bad_element
  implicit none
  private
  public :: interface_map, add_interface_parts, build_fsi_pslg, match_interface

  !> Where the fluid mesh meets each solid.
  type, public :: interface_map
     integer, allocatable :: part(:)          !< (nsolid) part index of each solid's interface
     integer, allocatable :: ncontour(:)      !< (nsolid) contour nodes of each solid
     integer, allocatable :: fluid_node(:,:)  !< (max contour, nsolid) fluid node of contour node
                                              !< k of solid b; 0 where the node is hidden (clamped)
     !> (PSLG nodes) the solid whose contour node PSLG node i is (0: a wall or obstacle node),
     !> and that contour index; the fluid mesh's nodes 1..PSLG nodes are the PSLG's nodes in
     !> order (docs/mesh_formats.md), so this also names its interface nodes' contour nodes
     integer, allocatable :: pslg_body(:)
     integer, allocatable :: pslg_contour(:)
  end type interface_map

  !> Relative tolerance for "a point lies on the obstacle's circle".
  real(dp), parameter :: on_circle_tol = 1.0e-9_dp

contains

  !> Append one part per solid (name 'solid_<name>', condition bc_interface) to the model.
  subroutine add_interface_parts(m, map)
    type(model), intent(inout)        :: m    !< the model (parts extended)
    type(interface_map), intent(out)  :: map  !< part indices set
    type(boundary_part) :: p
    integer :: b
    allocate (map%part(size(m%solids)), map%ncontour(size(m%solids)))
    do b = 1, size(m%solids)
       p%name = 'solid_'//trim(m%solids(b)%name)
       p%bc = bc_interface
       p%line = m%solids(b)%line
       m%parts = [m%parts, p]
       map%part(b) = size(m%parts)
    end do
  end subroutine add_interface_parts

  !> The fluid PSLG of the step: walls and obstacles of the model, attached solids spliced into
  !> their obstacle, free solids as holes (through their odd-numbered contour nodes), and a
  !> refine entry per solid keeping the fluid size near it at its contour spacing; and the
  !> table PSLG node -> (solid, contour index) in map.
  subroutine build_fsi_pslg(m, s, map, g)
    type(model), intent(in)            :: m    !< the model (with interface parts)
    type(solid_state), intent(in)      :: s    !< the solids (current positions x0 + u)
    type(interface_map), intent(inout) :: map  !< ncontour, pslg_body, pslg_contour set
    type(pslg), intent(out)            :: g    !< the graph
    type(obstacle_splice), allocatable :: splices(:)
    type(loop_splice), allocatable :: on_axis(:)
    integer, allocatable :: free(:), node_tag(:)
    integer :: b, ob, maxc
    logical, allocatable :: attached(:)
    type(size_source), allocatable :: near(:)
    allocate (splices(0), on_axis(0), attached(size(s%bodies)))
    do b = 1, size(s%bodies)
       map%ncontour(b) = size(s%bodies(b)%mesh%contour)
    end do
    maxc = maxval(map%ncontour)
    do b = 1, size(s%bodies)
       call free_contour(s, b, free)
       attached(b) = size(free) < map%ncontour(b) + 1
       if (.not. attached(b)) cycle
       if (sits_on_axis(s%bodies(b)%mesh)) then
          on_axis = [on_axis, loop_splice(chain_points(s, b, free), &
               spread(map%part(b), 1, (size(free) - 1) / 2), chain_tags(b, free, maxc))]
       else
          ob = attaching_obstacle(m, s, b, free)
          splices = [splices, obstacle_splice(ob, chain_points(s, b, free), &
               spread(map%part(b), 1, (size(free) - 1) / 2), chain_tags(b, free, maxc))]
       end if
    end do
    call contour_size_sources(s, m%mesh%solid_growth, near)
    call build_fluid_pslg(m, near, g, splices, on_axis, node_tag)
    map%pslg_body = merge((node_tag - 1) / maxc + 1, 0, node_tag > 0)
    map%pslg_contour = merge(node_tag - (map%pslg_body - 1) * maxc, 0, node_tag > 0)
    do b = 1, size(s%bodies)
       if (.not. attached(b)) call add_solid_hole(s, b, map%part(b), g, map)
       call add_solid_refine(s, b, map%part(b), g)
    end do
  end subroutine build_fsi_pslg

  !> Splice tags of the chain points of solid b (its free run's 1st, 3rd, ..., last node):
  !> (b - 1) maxc + contour index, decoded by build_fsi_pslg.
  pure function chain_tags(b, free, maxc) result(tag)
    integer, intent(in)  :: b        !< the solid
    integer, intent(in)  :: free(:)  !< its free contour run (odd length)
    integer, intent(in)  :: maxc     !< the largest contour node count of the solids
    integer, allocatable :: tag(:)
    tag = (b - 1) * maxc + free(1:size(free):2)
  end function chain_tags

  !> Contour indices of the nodes of solid b that face the fluid, in counter-clockwise order:
  !> the whole contour closed (first repeated at the end) for a free solid; for a solid with a
  !> clamped edge set, the open run from one end of the clamped run to the other.
  subroutine free_contour(s, b, free)
    type(solid_state), intent(in)     :: s        !< the solids
    integer, intent(in)               :: b        !< the solid
    integer, allocatable, intent(out) :: free(:)  !< contour indices
    logical, allocatable :: clamped(:)
    integer :: n, k, start
    associate (mesh => s%bodies(b)%mesh, spec => s%m%solids(s%bodies(b)%spec))
      n = size(mesh%contour)
      if (sits_on_axis(mesh)) then
         ! A half disk of an axisymmetric model: its contour runs from axis to axis.
         free = [(k, k = 1, n)]
         if (modulo(n - 1, 2) /= 0) call fatal_error('free_contour', 'solid '//trim(spec%name)// &
              ': its contour has an odd number of segments', exit_bad_input)
         return
      end if
      call clamped_contour_nodes(mesh, spec%clamped, clamped)
      if (.not. any(clamped)) then
         free = [(k, k = 1, n), 1]
         return
      end if
      start = 0
      do k = 1, n
         if (clamped(k) .and. .not. clamped(modulo(k, n) + 1)) start = k
      end do
      if (start == 0) call fatal_error('free_contour', 'solid '//trim(spec%name)// &
           ' is clamped all round its contour: no interface with the fluid', exit_bad_input)
      free = [start]
      k = start
      do
         k = modulo(k, n) + 1
         free = [free, k]
         if (clamped(k)) exit
      end do
      if (modulo(size(free) - 1, 2) /= 0) call fatal_error('free_contour', 'solid '// &
           trim(spec%name)//': its free contour has an odd number of segments; the fluid mesh '// &
           'needs an even one (e.g. an even NY for a rectangle clamped on LEFT)', exit_bad_input)
    end associate
  end subroutine free_contour

  !> True for a solid mesh with an 'axis' edge set (a half disk on the axis of symmetry).
  pure logical function sits_on_axis(mesh)
    type(solid_mesh), intent(in) :: mesh  !< the solid mesh
    sits_on_axis = any(mesh%set_names == 'axis')
  end function sits_on_axis

  !> Which contour nodes lie on a clamped edge set.
  subroutine clamped_contour_nodes(mesh, sets, clamped)
    type(solid_mesh), intent(in)      :: mesh        !< the solid mesh
    character(len=*), intent(in)      :: sets(:)     !< clamped edge-set names
    logical, allocatable, intent(out) :: clamped(:)  !< (ncontour)
    logical :: node_clamped(mesh%nnode)
    integer :: e
    node_clamped = .false.
    do e = 1, mesh%nedge
       if (any(sets == mesh%set_names(mesh%edge_set(e)))) node_clamped(mesh%edge(:, e)) = .true.
    end do
    clamped = node_clamped(mesh%contour)
  end subroutine clamped_contour_nodes

  !> The circle obstacle both ends of solid b's free run lie on (fatal if none).
  integer function attaching_obstacle(m, s, b, free) result(ob)
    type(model), intent(in)       :: m        !< the model
    type(solid_state), intent(in) :: s        !< the solids
    integer, intent(in)           :: b        !< the solid
    integer, intent(in)           :: free(:)  !< its free contour run
    real(dp) :: p1(2), p2(2)
    integer :: i
    p1 = contour_point(s, b, free(1))
    p2 = contour_point(s, b, free(size(free)))
    do i = 1, size(m%obstacles)
       associate (o => m%obstacles(i))
         if (o%kind /= obstacle_circle) cycle
         if (abs(norm2(p1 - o%center) - o%radius) <= on_circle_tol * o%radius .and. &
             abs(norm2(p2 - o%center) - o%radius) <= on_circle_tol * o%radius) then
            ob = i
            return
         end if
       end associate
    end do
    call fatal_error('attaching_obstacle', 'solid '//trim(m%solids(b)%name)//' is clamped, but '// &
         'its clamped edge does not end on a circle obstacle (a clamped solid must be attached '// &
         'to one, as a flag to a cylinder)', exit_bad_input)
    ob = 0
  end function attaching_obstacle

  !> Current position of contour node k of solid b [m].
  pure function contour_point(s, b, k) result(x)
    type(solid_state), intent(in) :: s     !< the solids
    integer, intent(in)           :: b, k  !< solid, contour index
    real(dp) :: x(2)
    associate (mesh => s%bodies(b)%mesh)
      x = mesh%x0(:, mesh%contour(k)) + s%bodies(b)%u(:, mesh%contour(k))
    end associate
  end function contour_point

  !> Every other node of an open free run (its 1st, 3rd, ..., last) as chain points.
  function chain_points(s, b, free) result(x)
    type(solid_state), intent(in) :: s        !< the solids
    integer, intent(in)           :: b        !< the solid
    integer, intent(in)           :: free(:)  !< the free run (odd length)
    real(dp), allocatable :: x(:,:)
    integer :: j
    allocate (x(2, (size(free) + 1) / 2))
    do j = 1, size(x, 2)
       x(:, j) = contour_point(s, b, free(2 * j - 1))
    end do
  end function chain_points

  !> Append solid b as a hole: contour nodes 1, n-1, n-3, ..., 3 (clockwise) and a point inside;
  !> their solid and contour index appended to map's PSLG node table.
  subroutine add_solid_hole(s, b, part, g, map)
    type(solid_state), intent(in)      :: s     !< the solids
    integer, intent(in)                :: b     !< the solid
    integer, intent(in)                :: part  !< its interface part
    type(pslg), intent(inout)          :: g     !< the PSLG, extended
    type(interface_map), intent(inout) :: map   !< pslg_body, pslg_contour extended
    integer :: n, j, node0, nseg_b, k
    n = size(s%bodies(b)%mesh%contour)
    if (modulo(n, 2) /= 0) call fatal_error('add_solid_hole', 'solid contour with an odd '// &
         'number of nodes cannot be matched by the fluid mesh', exit_bad_input)
    nseg_b = n / 2
    node0 = g%nnode
    call grow_pslg(g, nseg_b)
    do j = 1, nseg_b
       k = modulo(1 - 2 * (j - 1) - 1, n) + 1
       g%x(:, node0 + j) = contour_point(s, b, k)
       map%pslg_body = [map%pslg_body, b]
       map%pslg_contour = [map%pslg_contour, k]
       g%seg(:, g%nseg + j) = [node0 + j, node0 + modulo(j, nseg_b) + 1]
       g%seg_marker(g%nseg + j) = part
    end do
    g%nnode = node0 + nseg_b
    g%nseg = g%nseg + nseg_b
    g%hole = reshape([reshape(g%hole, [2 * g%nhole]), interior_point(s, b)], [2, g%nhole + 1])
    g%nhole = g%nhole + 1
  end subroutine add_solid_hole

  !> The walls are discretised finer near the solids: every solid contour becomes a size source
  !> with the size of its interface segments (a wall beside a cell, across a thin gap, gets
  !> segments like the cell's, so the film between them meshes with good triangles).
  subroutine contour_size_sources(s, growth, near)
    type(solid_state), intent(in)                 :: s        !< the solids (current positions)
    real(dp), intent(in)                          :: growth   !< size growth away from a
                                                              !< contour (*MESH SOLID_GROWTH) [-]
    type(size_source), allocatable, intent(out)   :: near(:)  !< (nsolid) the closed contours
    integer :: b, k, n
    allocate (near(size(s%bodies)))
    do b = 1, size(s%bodies)
       n = size(s%bodies(b)%mesh%contour)
       allocate (near(b)%x(2, n + 1))
       do k = 1, n + 1
          near(b)%x(:, k) = contour_point(s, b, modulo(k - 1, n) + 1)
       end do
       near(b)%size = interface_spacing(s, b)
       near(b)%growth = growth
    end do
  end subroutine contour_size_sources

  !> Length of the fluid's interface segments along solid b: two mean contour spacings [m].
  real(dp) function interface_spacing(s, b) result(h)
    type(solid_state), intent(in) :: s  !< the solids
    integer, intent(in)           :: b  !< the solid
    integer :: n, k
    n = size(s%bodies(b)%mesh%contour)
    h = 2.0_dp * sum([(norm2(contour_point(s, b, modulo(k, n) + 1) - contour_point(s, b, k)), &
         k = 1, n)]) / n
  end function interface_spacing

  !> Refine the fluid near solid b to its interface spacing (two contour spacings).
  subroutine add_solid_refine(s, b, part, g)
    type(solid_state), intent(in) :: s     !< the solids
    integer, intent(in)           :: b     !< the solid
    integer, intent(in)           :: part  !< its interface part
    type(pslg), intent(inout)     :: g     !< the PSLG, extended
    real(dp) :: h
    h = interface_spacing(s, b)
    g%refine_marker = [g%refine_marker, part]
    g%refine = reshape([reshape(g%refine, [3 * g%nrefine]), h, 0.0_dp, s%m%mesh%solid_growth], &
         [3, g%nrefine + 1])
    g%nrefine = g%nrefine + 1
  end subroutine add_solid_refine

  !> Make room for nadd more nodes and segments in g.
  subroutine grow_pslg(g, nadd)
    type(pslg), intent(inout) :: g     !< the PSLG
    integer, intent(in)       :: nadd  !< nodes (= segments) to add
    real(dp), allocatable :: x(:,:)
    integer, allocatable :: seg(:,:), mk(:)
    allocate (x(2, g%nnode + nadd), seg(2, g%nseg + nadd), mk(g%nseg + nadd))
    x(:, 1:g%nnode) = g%x(:, 1:g%nnode)
    seg(:, 1:g%nseg) = g%seg(:, 1:g%nseg)
    mk(1:g%nseg) = g%seg_marker(1:g%nseg)
    call move_alloc(x, g%x)
    call move_alloc(seg, g%seg)
    call move_alloc(mk, g%seg_marker)
  end subroutine grow_pslg

  !> A point strictly inside solid b now: the current centroid of its first element.
  function interior_point(s, b) result(x)
    type(solid_state), intent(in) :: s  !< the solids
    integer, intent(in)           :: b  !< the solid
    real(dp) :: x(2)
    associate (mesh => s%bodies(b)%mesh)
      x = sum(mesh%x0(:, mesh%conn(:, 1)) + s%bodies(b)%u(:, mesh%conn(:, 1)), dim=2) / 4.0_dp
    end associate
  end function interior_point

  !> After meshing: for every interface segment (two quad edges start-mid, mid-end) take the
  !> contour nodes of its ends from map's PSLG node table (the segment's end nodes are PSLG
  !> nodes), put the midpoint exactly on the contour node in between, and record the fluid node
  !> of every contour node; then check the conformity both ways (a failure is fatal) and repair
  !> the elements the placement inverted (repair_after_snapping; `failure` as there).
  subroutine match_interface(s, map, q, nseg, context, failure)
    type(solid_state), intent(in)      :: s        !< the solids
    type(interface_map), intent(inout) :: map      !< fluid_node set
    type(quad_mesh), intent(inout)     :: q        !< the fluid mesh (midpoints moved)
    integer, intent(in)                :: nseg     !< segments of the PSLG
    character(len=*), intent(in)       :: context  !< e.g. 'step 12', for messages
    character(len=*), intent(out), optional :: failure  !< a mesh left inverted ('' = none)
    integer :: i, b, ka, kb, kmid, a, mid, bb, n
    integer, allocatable :: free(:)
    if (allocated(map%fluid_node)) deallocate (map%fluid_node)
    allocate (map%fluid_node(maxval(map%ncontour), size(s%bodies)))
    map%fluid_node = 0
    do i = 1, nseg
       b = findloc(map%part, q%edge_marker(2 * i - 1), dim=1)
       if (b == 0) cycle
       a = q%edge(1, 2 * i - 1)
       mid = q%edge(2, 2 * i - 1)
       bb = q%edge(2, 2 * i)
       n = map%ncontour(b)
       ka = contour_index_of(map, b, a)
       kb = contour_index_of(map, b, bb)
       if (ka == 0 .or. kb == 0) call fatal_error('match_interface', context//': an interface '// &
            'node of solid '//trim(s%m%solids(b)%name)//' is not at a contour node', exit_internal)
       if (abs(ka - kb) == 2) then
          kmid = (ka + kb) / 2
       else
          kmid = modulo(max(ka, kb), n) + 1
       end if
       map%fluid_node([ka, kmid, kb], b) = [a, mid, bb]
       q%x(:, mid) = contour_point(s, b, kmid)
    end do
    do b = 1, size(s%bodies)
       call free_contour(s, b, free)
       if (any(map%fluid_node(free, b) == 0)) call fatal_error('match_interface', context// &
            ': a contour node of solid '//trim(s%m%solids(b)%name)//' has no fluid node '// &
            '(the fluid mesh does not conform)', exit_internal)
    end do
    call repair_after_snapping(q, context, failure)
  end subroutine match_interface

  !> Elements inverted by the midpoint placement are repaired by smoothing the interior nodes
  !> around them; a mesh that stays inverted is a numerical failure: returned in `failure` when
  !> present (the caller ends the run), else fatal (exit 3, last checkpoint kept).
  subroutine repair_after_snapping(q, context, failure)
    type(quad_mesh), intent(inout) :: q        !< the fluid mesh
    character(len=*), intent(in)   :: context  !< the step, for messages
    character(len=*), intent(out), optional :: failure  !< why the mesh stays inverted ('' = ok)
    integer :: nbad, nleft, nmoved, e
    character(len=160) :: line
    character(len=96) :: where
    character(len=:), allocatable :: why
    if (present(failure)) failure = ''
    call repair_inverted_elements(q, nbad, nleft, nmoved)
    if (nbad == 0) return
    write (line, '(i0,a,i0,a)') nbad, ' fluid elements inverted or degenerate after placing the '// &
         'interface midpoints; ', nmoved, ' interior nodes smoothed'
    if (nleft > 0) then
       e = first_bad_element(q)
       write (where, '(a,i0,a,es12.5,a,es12.5,a)') 'element ', e, ' at (', &
            sum(q%x(1, q%conn(:, e))) / 4, ', ', sum(q%x(2, q%conn(:, e))) / 4, ') m'
       why = context//': '//trim(line)//', still inverted: '//trim(where)// &
            '; the solid contour is too coarse for the gap (more CONTOUR nodes)'
       if (present(failure)) then
          failure = why
          return
       end if
       call fatal_error('match_interface', why, exit_numerical)
    end if
    call warning_message('match_interface', context//': '//trim(line))
  end subroutine repair_after_snapping

  !> Contour index of solid b at fluid node `node`, a node of the PSLG (0 if it is none of b's).
  pure integer function contour_index_of(map, b, node) result(k)
    type(interface_map), intent(in) :: map   !< the interface (PSLG node table)
    integer, intent(in)             :: b     !< the solid
    integer, intent(in)             :: node  !< the fluid node
    k = 0
    if (node < 1 .or. node > size(map%pslg_body)) return
    if (map%pslg_body(node) == b) k = map%pslg_contour(node)
  end function contour_index_of
end module fsi_interface
