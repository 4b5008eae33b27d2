!> Purpose: place the nodes of a 9-node fluid mesh (pakfsi-quadmesh 2) on curved walls
!> (isoparametric): the nodes of boundary edges on arcs and circles on the curve, every other
!> midside node at the midpoint of its two corners, every centre node at the blend of its
!> element's edges, so that a straight-sided element stays the bilinear image of the square.
module nine_node_geometry
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use mesh_types, only: quad_mesh
  use boundary_geometry, only: project_on_curved_part
  implicit none
  private
  public :: snap_curved_midsides, place_inner_nodes

contains

  !> Put the midside node of every boundary edge of a curved part at the projection of the
  !> midpoint of its end nodes (already on the curve; radially on circles and arcs: half-way in
  !> angle); then place_inner_nodes.
  subroutine snap_curved_midsides(m, curved, q)
    type(model), intent(in)        :: m          !< the model (its curves)
    logical, intent(in)            :: curved(:)  !< (number of parts) the part has a curve
    type(quad_mesh), intent(inout) :: q          !< 9-node mesh (q%nen = 9), end nodes snapped
    logical :: on_curve(q%nnode)
    integer :: e, ipart
    on_curve = .false.
    do e = 1, q%nedge
       ipart = q%edge_marker(e)
       if (.not. curved(ipart)) cycle
       q%x(:, q%edge(3, e)) = project_on_curved_part(m, ipart, &
            0.5_dp * (q%x(:, q%edge(1, e)) + q%x(:, q%edge(2, e))))
       on_curve(q%edge(3, e)) = .true.
    end do
    call place_inner_nodes(on_curve, q)
  end subroutine snap_curved_midsides

  !> Put every midside node not flagged in on_curve at the midpoint of its edge's corners and
  !> every centre node at x9 = (x5 + x6 + x7 + x8) / 2 - (x1 + x2 + x3 + x4) / 4, the centre of
  !> the blend (serendipity) map of the element's edges: the bilinear centre of a straight-sided
  !> element, and a centre that follows a curved edge.
  subroutine place_inner_nodes(on_curve, q)
    logical, intent(in)            :: on_curve(:)  !< (nnode) midside nodes kept where they are
    type(quad_mesh), intent(inout) :: q            !< 9-node mesh (q%nen = 9)
    integer :: e, k
    do e = 1, q%nelem
       associate (c => q%conn(:, e))
         do k = 1, 4
            if (.not. on_curve(c(4 + k))) &
                 q%x(:, c(4 + k)) = 0.5_dp * (q%x(:, c(k)) + q%x(:, c(mod(k, 4) + 1)))
         end do
       end associate
    end do
    do e = 1, q%nelem
       associate (c => q%conn(:, e))
         q%x(:, c(9)) = 0.5_dp * (q%x(:, c(5)) + q%x(:, c(6)) + q%x(:, c(7)) + q%x(:, c(8))) &
              - 0.25_dp * (q%x(:, c(1)) + q%x(:, c(2)) + q%x(:, c(3)) + q%x(:, c(4)))
       end associate
    end do
  end subroutine place_inner_nodes
end module nine_node_geometry
