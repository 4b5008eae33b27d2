!> Purpose: carry nodal fields from an old quad mesh to a new one (the paper's section 2.3):
!> each new node is located in the old mesh (bucket grid, barycentric test on the quad's two
!> triangles, Newton inversion of the bilinear map) and the old fields are interpolated there.
!> Nodes that lie in no old element (the zone a moving solid has just left) are returned to the
!> caller, which gives them values from the solid (fill_from_nearest is the fallback of last
!> resort); no node is left without a value.
module field_transfer
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh
  use point_location, only: bucket_grid, build_bucket_grid, locate_point, interpolate_nodal
  implicit none
  private
  public :: transfer_report, transfer_fields, fill_from_nearest

  !> How the new nodes got their values.
  type :: transfer_report
     integer :: interpolated = 0   !< located in an old element
     integer :: unresolved = 0     !< in no old element (to be filled by the caller)
  end type transfer_report

contains

  !> f_new(:, i) = old fields interpolated at new node i; found(i) = .false. where no old
  !> element holds the node (f_new left 0 there).
  subroutine transfer_fields(q_old, f_old, q_new, f_new, found, rep)
    type(quad_mesh), intent(in)        :: q_old       !< old mesh
    real(dp), intent(in)               :: f_old(:,:)  !< (ncomp, old nnode) old nodal fields
    type(quad_mesh), intent(in)        :: q_new       !< new mesh
    real(dp), intent(out)              :: f_new(:,:)  !< (ncomp, new nnode) transferred fields
    logical, intent(out)               :: found(:)    !< (new nnode)
    type(transfer_report), intent(out) :: rep         !< counts
    type(bucket_grid) :: grid
    integer :: i, e
    real(dp) :: xi(2)
    call build_bucket_grid(q_old, grid)
    f_new = 0.0_dp
    do i = 1, q_new%nnode
       call locate_point(q_old, grid, q_new%x(:, i), e, xi)
       found(i) = e > 0
       if (found(i)) then
          f_new(:, i) = interpolate_nodal(q_old, e, xi, f_old)
          rep%interpolated = rep%interpolated + 1
       else
          rep%unresolved = rep%unresolved + 1
       end if
    end do
  end subroutine transfer_fields

  !> Give every node with found = .false. the values of the nearest node that has them
  !> (brute force over the found nodes; the unresolved set is a thin band, so this is cheap).
  subroutine fill_from_nearest(x, f, found)
    real(dp), intent(in)    :: x(:,:)   !< (2, nnode) node coordinates [m]
    real(dp), intent(inout) :: f(:,:)   !< (ncomp, nnode) fields
    logical, intent(inout)  :: found(:) !< (nnode) all .true. on return (if any was)
    integer :: i, j, best
    real(dp) :: d, dbest
    logical :: had(size(found))
    had = found
    do i = 1, size(found)
       if (had(i)) cycle
       best = 0
       dbest = huge(1.0_dp)
       do j = 1, size(found)
          if (.not. had(j)) cycle
          d = sum((x(:, j) - x(:, i))**2)
          if (d < dbest) then
             dbest = d
             best = j
          end if
       end do
       if (best > 0) then
          f(:, i) = f(:, best)
          found(i) = .true.
       end if
    end do
  end subroutine fill_from_nearest
end module field_transfer
