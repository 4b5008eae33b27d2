!> Purpose: the fluid mesh between two remeshes of an FSI run (*REMESH, STRATEGY=ON_DEMAND;
!> docs/theory.md section 3.7). The mesh made at the last remesh is the reference; at every step
!> its interface nodes are put on the solids' current contour nodes, the other boundary nodes
!> stay, and every interior node moves by the inverse-distance weighted (IDW) mean of the
!> boundary displacements (interface: solid displacement since the remesh; walls: 0). The
!> remesh criterion compares the interface motion with the local element size (and, in fsi_run,
!> the worst element quality of quad_quality with a bound).
module mesh_motion
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh
  implicit none
  private
  public :: motion_reference, start_motion_reference, move_mesh, interface_motion_ratio, &
       mesh_velocity

  integer, parameter :: nen = 4                !< nodes per quad
  ! The IDW weights are 1/r^3 (idw_weight): power 3 keeps the motion of a solid rigid close to
  ! it and lets the walls take over at distances comparable to the solid-wall gap (a power <= 2
  ! in 2D would let the far boundary nodes dominate by their number).

  !> The mesh at the last remesh: what the motion and the criterion are measured from.
  type :: motion_reference
     integer :: remesh_count = 0            !< remeshes so far (the first mesh counts)
     real(dp), allocatable :: x_ref(:,:)    !< (2, nnode) node positions when the mesh was made [m]
     real(dp), allocatable :: h_ref(:)      !< (nnode) local size: mean length of the element
                                            !< sides at the node, then [m]
  end type motion_reference

contains

  !> Make mesh q the reference of the motion (after a remesh, or at a restart with x_ref read
  !> back: then pass x_ref in q%x); counts a remesh when count_it.
  subroutine start_motion_reference(q, count_it, ref)
    type(quad_mesh), intent(in)           :: q         !< the mesh just made
    logical, intent(in)                   :: count_it  !< add one to remesh_count
    type(motion_reference), intent(inout) :: ref       !< reset to q
    ref%x_ref = q%x
    call local_sizes(q, ref%h_ref)
    if (count_it) ref%remesh_count = ref%remesh_count + 1
  end subroutine start_motion_reference

  !> Mean length of the element sides meeting at each node [m].
  subroutine local_sizes(q, h)
    type(quad_mesh), intent(in)        :: q     !< the mesh
    real(dp), allocatable, intent(out) :: h(:)  !< (nnode) local size [m]
    integer, allocatable :: nside(:)
    integer :: e, a, i, j
    real(dp) :: len_side
    allocate (h(q%nnode), nside(q%nnode))
    h = 0.0_dp
    nside = 0
    do e = 1, q%nelem
       do a = 1, nen
          i = q%conn(a, e)
          j = q%conn(modulo(a, nen) + 1, e)
          len_side = norm2(q%x(:, j) - q%x(:, i))
          h(i) = h(i) + len_side
          h(j) = h(j) + len_side
          nside(i) = nside(i) + 1
          nside(j) = nside(j) + 1
       end do
    end do
    where (nside > 0) h = h / nside
  end subroutine local_sizes

  !> Largest interface motion since the last remesh relative to the local size there,
  !> max_k |x_k - x_ref(node_k)| / h_ref(node_k) [-].
  real(dp) function interface_motion_ratio(ref, nodes, x_target) result(ratio)
    type(motion_reference), intent(in) :: ref            !< the mesh at the last remesh
    integer, intent(in)                :: nodes(:)       !< (nmov) interface node ids
    real(dp), intent(in)               :: x_target(:,:)  !< (2, nmov) their current positions [m]
    integer :: k
    ratio = 0.0_dp
    do k = 1, size(nodes)
       ratio = max(ratio, norm2(x_target(:, k) - ref%x_ref(:, nodes(k))) / ref%h_ref(nodes(k)))
    end do
  end function interface_motion_ratio

  !> Move mesh q (same topology as the reference): interface nodes exactly to x_target, the
  !> other boundary nodes (node_marker /= 0) to their reference positions, interior nodes to
  !> x_ref + the IDW mean of the boundary displacements. Cost: interior nodes x boundary nodes.
  subroutine move_mesh(ref, nodes, x_target, q)
    type(motion_reference), intent(in) :: ref            !< the mesh at the last remesh
    integer, intent(in)                :: nodes(:)       !< (nmov) interface node ids
    real(dp), intent(in)               :: x_target(:,:)  !< (2, nmov) their positions [m]
    type(quad_mesh), intent(inout)     :: q              !< moved in place
    logical :: moving(q%nnode)
    integer, allocatable :: fixed(:)
    real(dp), allocatable :: disp(:,:)
    integer :: i, k
    moving = .false.
    moving(nodes) = .true.
    fixed = pack([(i, i = 1, q%nnode)], q%node_marker /= 0 .and. .not. moving)
    allocate (disp(2, size(nodes)))
    do k = 1, size(nodes)
       disp(:, k) = x_target(:, k) - ref%x_ref(:, nodes(k))
    end do
    do i = 1, q%nnode
       if (q%node_marker(i) /= 0) then
          q%x(:, i) = ref%x_ref(:, i)
       else
          q%x(:, i) = ref%x_ref(:, i) + idw_displacement(ref%x_ref, ref%x_ref(:, i), nodes, &
               disp, fixed)
       end if
    end do
    ! Last, so the interface positions are the solid's bit for bit.
    do k = 1, size(nodes)
       q%x(:, nodes(k)) = x_target(:, k)
    end do
  end subroutine move_mesh

  !> IDW mean at point x of the displacements disp of the nodes `nodes` and of zero at the
  !> nodes `fixed`, weights 1/r^3, r measured in the reference positions [m].
  pure function idw_displacement(x_ref, x, nodes, disp, fixed) result(d)
    real(dp), intent(in) :: x_ref(:,:)   !< (2, nnode) reference positions [m]
    real(dp), intent(in) :: x(2)         !< the interior point [m]
    integer, intent(in)  :: nodes(:)     !< nodes with a displacement
    real(dp), intent(in) :: disp(:,:)    !< (2, size(nodes)) their displacements [m]
    integer, intent(in)  :: fixed(:)     !< nodes that stay
    real(dp) :: d(2)
    real(dp) :: wsum, w
    integer :: k
    d = 0.0_dp
    wsum = 0.0_dp
    do k = 1, size(nodes)
       w = idw_weight(x_ref(:, nodes(k)) - x)
       d = d + w * disp(:, k)
       wsum = wsum + w
    end do
    do k = 1, size(fixed)
       wsum = wsum + idw_weight(x_ref(:, fixed(k)) - x)
    end do
    d = d / wsum
  end function idw_displacement

  !> IDW weight 1/r^3 of a point at offset dx (no real-valued power: this is the inner loop).
  pure real(dp) function idw_weight(dx) result(w)
    real(dp), intent(in) :: dx(2)   !< offset [m], non-zero
    real(dp) :: r2
    r2 = dx(1) * dx(1) + dx(2) * dx(2)
    w = 1.0_dp / (r2 * sqrt(r2))
  end function idw_weight

  !> Nodal mesh velocity w = (x_new - x_old) / dt of a mesh moved from x_old to x_new [m/s].
  subroutine mesh_velocity(x_old, x_new, dt, w)
    real(dp), intent(in)               :: x_old(:,:)  !< (2, nnode) positions before [m]
    real(dp), intent(in)               :: x_new(:,:)  !< (2, nnode) positions after [m]
    real(dp), intent(in)               :: dt          !< the step [s]
    real(dp), allocatable, intent(out) :: w(:,:)      !< (2, nnode) mesh velocity [m/s]
    w = (x_new - x_old) / dt
  end subroutine mesh_velocity
end module mesh_motion
