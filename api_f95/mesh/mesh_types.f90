!> Purpose: the fluid mesh as the solver holds it (4- or 9-node quads from tri2quad) and the PSLG
!> handed to meshgen. Plain data; the routines that fill them live in mesh_io and pslg_builder.
module mesh_types
  use pakfsi_kinds, only: dp
  implicit none
  private

  !> A planar straight-line graph: the input of meshgen (format pakfsi-pslg 1).
  type, public :: pslg
     integer :: nnode = 0
     real(dp), allocatable :: x(:,:)           !< (2, nnode) node coordinates [m]
     integer :: nseg = 0
     integer, allocatable :: seg(:,:)          !< (2, nseg) node ids of each segment
     integer, allocatable :: seg_marker(:)     !< (nseg) part index of each segment (>= 1)
     integer :: nhole = 0
     real(dp), allocatable :: hole(:,:)        !< (2, nhole) a point inside each hole [m]
     real(dp) :: size = 0.0_dp                 !< global target triangle edge length [m]
     real(dp) :: min_angle = 28.0_dp           !< minimum triangle angle [deg]
     integer :: nrefine = 0
     integer, allocatable :: refine_marker(:)  !< (nrefine) part index of each refine entry
     real(dp), allocatable :: refine(:,:)      !< (3, nrefine) size [m], distance [m], growth [-]
  end type pslg

  !> A quad mesh: 4-node quads (format pakfsi-quadmesh 1) or 9-node quads (pakfsi-quadmesh 2;
  !> local order of SHP9Q: corners 1-4, midsides 5-8 on 12, 23, 34, 41, centre 9).
  type, public :: quad_mesh
     integer :: nnode = 0
     real(dp), allocatable :: x(:,:)           !< (2, nnode) node coordinates [m]
     integer, allocatable :: node_marker(:)    !< (nnode) 0 interior, else a part index
     integer :: nen = 4                        !< nodes per element: 4 or 9
     integer :: nen_edge = 2                   !< nodes per boundary edge: 2 (nen 4) or 3 (nen 9)
     integer :: nelem = 0
     integer, allocatable :: conn(:,:)         !< (nen, nelem) node ids, corners counter-clockwise
     integer :: nedge = 0
     integer, allocatable :: edge(:,:)         !< (nen_edge, nedge) boundary edges: end nodes 1, 2
                                               !< (fluid domain on the left), midside 3 (nen 9)
     integer, allocatable :: edge_marker(:)    !< (nedge) part index of each boundary edge
  end type quad_mesh

  !> A structured solid mesh, built once from the deck and moving with the material
  !> (reference coordinates; the displacements live in the solid's state).
  type, public :: solid_mesh
     integer :: nnode = 0
     real(dp), allocatable :: x0(:,:)          !< (2, nnode) reference coordinates [m]
     real(dp), allocatable :: x_built(:,:)     !< (2, nnode) the nodes as built (the output mesh;
                                               !< x0 moves off them when the solid is rezoned) [m]
     integer :: nelem = 0
     integer, allocatable :: conn(:,:)         !< (4, nelem) counter-clockwise node ids
     integer :: nedge = 0
     integer, allocatable :: edge(:,:)         !< (2, nedge) boundary edges, the solid on their left
     integer, allocatable :: edge_set(:)       !< (nedge) index into set_names
     character(len=16), allocatable :: set_names(:)  !< names of the edge sets (left, right, ..., contour, axis)
     integer, allocatable :: contour(:)        !< the outer contour nodes in counter-clockwise order
                                               !< (FSI interface; a disk on the axis: from axis to axis)
  end type solid_mesh
end module mesh_types
