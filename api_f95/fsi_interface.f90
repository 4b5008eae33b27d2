!> Purpose: the fluid-solid interface of an FSI step (DESIGN.md section 3). The current contour
!> of every solid becomes a hole of the fluid PSLG through every other contour node; after
!> meshgen + tri2quad the edge midpoints of those segments are placed exactly on the contour
!> nodes in between, so every fluid node on a solid contour is a solid contour node and vice
!> versa. The map fluid node <-> (solid, node) is what the numbering shares equations through.
module fsi_interface
  use pakfsi_kinds, only: dp
  use model_types, only: model, boundary_part, bc_interface
  use mesh_types, only: pslg, quad_mesh
  use solid_problem, only: solid_state
  use error_handling, only: fatal_error, exit_internal, exit_bad_input
  implicit none
  private
  public :: interface_map, add_interface_parts, add_solid_holes, match_interface

  !> Where the fluid mesh meets each solid.
  type, public :: interface_map
     integer, allocatable :: part(:)          !< (nsolid) part index of each solid's interface
     integer, allocatable :: first_seg(:)     !< (nsolid) first PSLG segment of each solid's hole
     integer, allocatable :: fluid_node(:,:)  !< per solid b: fluid node of contour node k, in
                                              !< fluid_node(k, b) (k up to the longest contour)
     integer, allocatable :: ncontour(:)      !< (nsolid) contour nodes of each solid
  end type interface_map

contains

  !> Append one part per solid (name 'solid_<name>', condition bc_interface) to the model.
  subroutine add_interface_parts(m, map)
    type(model), intent(inout)        :: m    !< the model (parts extended)
    type(interface_map), intent(out)  :: map  !< part indices set
    type(boundary_part) :: p
    integer :: b
    allocate (map%part(size(m%solids)))
    do b = 1, size(m%solids)
       p%name = 'solid_'//trim(m%solids(b)%name)
       p%bc = bc_interface
       p%line = m%solids(b)%line
       m%parts = [m%parts, p]
       map%part(b) = size(m%parts)
    end do
  end subroutine add_interface_parts

  !> Append to the PSLG g one hole per solid: the current contour through its odd-numbered
  !> nodes (1, 3, ...), clockwise (fluid on the left), and a point inside it; plus a refine
  !> entry keeping the fluid size near the solid at its contour spacing.
  subroutine add_solid_holes(s, map, g)
    type(solid_state), intent(in)      :: s    !< the solids (current positions x0 + u)
    type(interface_map), intent(inout) :: map  !< first_seg, ncontour set
    type(pslg), intent(inout)          :: g    !< the fluid PSLG, extended
    integer :: b, n, k, j, node0, nseg_b
    real(dp) :: h
    allocate (map%first_seg(size(s%bodies)), map%ncontour(size(s%bodies)))
    do b = 1, size(s%bodies)
       associate (mesh => s%bodies(b)%mesh, u => s%bodies(b)%u)
         n = size(mesh%contour)
         map%ncontour(b) = n
         if (modulo(n, 2) /= 0) call fatal_error('add_solid_holes', 'solid contour with an odd '// &
              'number of nodes cannot be matched by the fluid mesh', exit_bad_input)
         nseg_b = n / 2
         node0 = g%nnode
         map%first_seg(b) = g%nseg + 1
         call grow_pslg(g, nseg_b)
         ! Hole nodes clockwise: contour nodes 1, n-1, n-3, ..., 3.
         do j = 1, nseg_b
            k = hole_contour_index(j, n)
            g%x(:, node0 + j) = mesh%x0(:, mesh%contour(k)) + u(:, mesh%contour(k))
            g%seg(:, g%nseg + j) = [node0 + j, node0 + modulo(j, nseg_b) + 1]
            g%seg_marker(g%nseg + j) = map%part(b)
         end do
         g%nnode = node0 + nseg_b
         g%nseg = g%nseg + nseg_b
         h = sum(norm2(g%x(:, node0 + 2:node0 + nseg_b) - g%x(:, node0 + 1:node0 + nseg_b - 1), &
              dim=1)) / (nseg_b - 1)
         g%hole = reshape([reshape(g%hole, [2 * g%nhole]), interior_point(s, b)], [2, g%nhole + 1])
         g%nhole = g%nhole + 1
         g%refine_marker = [g%refine_marker, map%part(b)]
         g%refine = reshape([reshape(g%refine, [3 * g%nrefine]), h, 0.0_dp, 0.2_dp], [3, g%nrefine + 1])
         g%nrefine = g%nrefine + 1
       end associate
    end do
  end subroutine add_solid_holes

  !> Contour index of the j-th hole node (clockwise): 1, n-1, n-3, ..., 3.
  pure integer function hole_contour_index(j, n) result(k)
    integer, intent(in) :: j, n  !< hole node (1..n/2), contour length
    k = modulo(1 - 2 * (j - 1) - 1, n) + 1
  end function hole_contour_index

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

  !> After meshing: find the fluid node of every contour node, move the edge midpoints onto the
  !> even-numbered contour nodes, and check the conformity both ways (a failure is fatal).
  subroutine match_interface(s, map, q, context)
    type(solid_state), intent(in)      :: s        !< the solids
    type(interface_map), intent(inout) :: map      !< fluid_node set
    type(quad_mesh), intent(inout)     :: q        !< the fluid mesh (midpoints moved)
    character(len=*), intent(in)       :: context  !< e.g. 'step 12', for messages
    integer :: b, j, n, nseg_b, e, k_start, k_mid, mid, start
    logical, allocatable :: on_solid(:)
    allocate (map%fluid_node(maxval(map%ncontour), size(s%bodies)))
    map%fluid_node = 0
    allocate (on_solid(q%nnode))
    on_solid = .false.
    do b = 1, size(s%bodies)
       n = map%ncontour(b)
       nseg_b = n / 2
       do j = 1, nseg_b
          ! Input segment i becomes the quad-mesh edges 2i-1 = (start, mid) and 2i = (mid, end).
          e = 2 * (map%first_seg(b) + j - 1) - 1
          start = q%edge(1, e)
          mid = q%edge(2, e)
          k_start = hole_contour_index(j, n)
          k_mid = modulo(k_start - 2, n) + 1
          map%fluid_node(k_start, b) = start
          map%fluid_node(k_mid, b) = mid
          associate (mesh => s%bodies(b)%mesh)
            q%x(:, mid) = mesh%x0(:, mesh%contour(k_mid)) + s%bodies(b)%u(:, mesh%contour(k_mid))
          end associate
          on_solid([start, mid]) = .true.
       end do
       if (any(map%fluid_node(1:n, b) == 0)) call fatal_error('match_interface', context// &
            ': a contour node of solid '//trim(s%m%solids(b)%name)//' has no fluid node', exit_internal)
    end do
    do e = 1, q%nedge
       if (any(map%part == q%edge_marker(e)) .and. .not. all(on_solid(q%edge(:, e)))) &
            call fatal_error('match_interface', context//': a fluid interface node is not a '// &
            'solid contour node (the fluid mesh does not conform)', exit_internal)
    end do
  end subroutine match_interface
end module fsi_interface
