!> Purpose: repair of a fluid quad mesh whose elements were inverted by placing the interface
!> midpoints on the solid contour nodes (a strongly curved contour across a thin film): the
!> interior nodes of the bad elements and their interior neighbours are moved, boundary nodes
!> fixed, first to the mean of their edge neighbours (Laplacian smoothing), then, where that
!> does not untangle them, each by a pattern search that maximises the smallest corner cross
!> product of its elements, until every element has positive corner Jacobians or the sweeps run
!> out (then the caller's check fails).
module mesh_repair
  use pakfsi_kinds, only: dp
  use mesh_types, only: quad_mesh
  use quad_quality, only: corner_cross
  implicit none
  private
  public :: repair_inverted_elements, count_inverted_elements, first_bad_element

  integer, parameter :: max_sweeps = 30           !< smoothing sweeps at most
  real(dp), parameter :: min_corner_ratio = 1.0e-3_dp  !< corner cross product / (mean edge length)^2

contains

  !> Smooth around inverted elements of q; nbad_after is 0 when the repair succeeded.
  subroutine repair_inverted_elements(q, nbad_before, nbad_after, nmoved)
    type(quad_mesh), intent(inout) :: q            !< the mesh (interior nodes may move)
    integer, intent(out)           :: nbad_before  !< inverted or degenerate elements found
    integer, intent(out)           :: nbad_after   !< left after the repair
    integer, intent(out)           :: nmoved       !< distinct nodes moved
    integer, allocatable :: nb_start(:), nb(:), el_start(:), el(:)
    logical, allocatable :: bad(:), moved(:)
    allocate (bad(q%nelem), moved(q%nnode))
    call mark_bad(q, bad)
    nbad_before = count(bad)
    nbad_after = nbad_before
    nmoved = 0
    if (nbad_before == 0) return
    call node_elements(q, el_start, el)
    call node_neighbours(q, el_start, el, nb_start, nb)
    moved = .false.
    call sweep_until_valid(q, bad, nb_start, nb, el_start, el, .false., moved)
    if (any(bad)) call sweep_until_valid(q, bad, nb_start, nb, el_start, el, .true., moved)
    nbad_after = count(bad)
    nmoved = count(moved)
  end subroutine repair_inverted_elements

  !> Up to max_sweeps sweeps over the nodes around the bad elements, Laplacian (untangle false)
  !> or by the compass search (untangle true), until no element is bad; bad and moved updated.
  subroutine sweep_until_valid(q, bad, nb_start, nb, el_start, el, untangle, moved)
    type(quad_mesh), intent(inout) :: q                   !< the mesh
    logical, intent(inout)         :: bad(:)              !< (nelem) bad elements
    integer, intent(in)            :: nb_start(:), nb(:)  !< node neighbours
    integer, intent(in)            :: el_start(:), el(:)  !< node elements
    logical, intent(in)            :: untangle            !< compass search instead of Laplacian
    logical, intent(inout)         :: moved(:)            !< (nnode) nodes moved so far
    logical :: active(q%nnode)
    integer :: sweep
    do sweep = 1, max_sweeps
       call active_nodes(q, bad, nb_start, nb, active)
       if (.not. any(active)) exit
       if (untangle) then
          call untangle_nodes(q, el_start, el, active)
       else
          call smooth_nodes(q, nb_start, nb, active)
       end if
       moved = moved .or. active
       call mark_bad(q, bad)
       if (.not. any(bad)) exit
    end do
  end subroutine sweep_until_valid

  !> The first inverted or degenerate element of q (0 if none).
  integer function first_bad_element(q) result(e)
    type(quad_mesh), intent(in) :: q  !< the mesh
    logical :: bad(q%nelem)
    call mark_bad(q, bad)
    e = findloc(bad, .true., dim=1)
  end function first_bad_element

  !> Number of inverted or degenerate elements of q.
  integer function count_inverted_elements(q) result(n)
    type(quad_mesh), intent(in) :: q  !< the mesh
    logical :: bad(q%nelem)
    call mark_bad(q, bad)
    n = count(bad)
  end function count_inverted_elements

  !> bad(e): some corner of element e has a cross product of its edges below
  !> min_corner_ratio times the squared mean edge length (inverted or nearly degenerate).
  subroutine mark_bad(q, bad)
    type(quad_mesh), intent(in) :: q         !< the mesh
    logical, intent(out)        :: bad(:)    !< (nelem)
    real(dp) :: x(2, 4), lmean
    integer :: e, a
    do e = 1, q%nelem
       x = q%x(:, q%conn(:, e))
       lmean = 0.25_dp * sum([(norm2(x(:, modulo(a, 4) + 1) - x(:, a)), a = 1, 4)])
       bad(e) = any([(corner_cross(x, a) <= min_corner_ratio * lmean**2, a = 1, 4)])
    end do
  end subroutine mark_bad

  !> Edge neighbours of every node (CSR: nb(nb_start(i):nb_start(i+1)-1)), duplicates kept: the
  !> two corners next to the node in each of its elements.
  subroutine node_neighbours(q, el_start, el, nb_start, nb)
    type(quad_mesh), intent(in)       :: q                   !< the mesh
    integer, intent(in)               :: el_start(:), el(:)  !< node elements (node_elements)
    integer, allocatable, intent(out) :: nb_start(:)         !< (nnode + 1) offsets
    integer, allocatable, intent(out) :: nb(:)               !< neighbour node ids
    integer :: i, k, a, n
    nb_start = 2 * el_start - 1
    allocate (nb(2 * (el_start(q%nnode + 1) - 1)))
    n = 0
    do i = 1, q%nnode
       do k = el_start(i), el_start(i + 1) - 1
          a = findloc(q%conn(:, el(k)), i, dim=1)
          nb(n + 1) = q%conn(modulo(a + 2, 4) + 1, el(k))
          nb(n + 2) = q%conn(modulo(a, 4) + 1, el(k))
          n = n + 2
       end do
    end do
  end subroutine node_neighbours

  !> Interior nodes of the bad elements and their interior edge neighbours.
  subroutine active_nodes(q, bad, nb_start, nb, active)
    type(quad_mesh), intent(in) :: q                    !< the mesh
    logical, intent(in)         :: bad(:)               !< (nelem) bad elements
    integer, intent(in)         :: nb_start(:), nb(:)   !< node neighbours
    logical, intent(out)        :: active(:)            !< (nnode) nodes to move
    logical :: seed(q%nnode)
    integer :: e, i, k
    seed = .false.
    do e = 1, q%nelem
       if (bad(e)) seed(q%conn(:, e)) = .true.
    end do
    active = seed
    do i = 1, q%nnode
       if (.not. seed(i)) cycle
       do k = nb_start(i), nb_start(i + 1) - 1
          active(nb(k)) = .true.
       end do
    end do
    active = active .and. q%node_marker == 0
  end subroutine active_nodes

  !> Elements of every node (CSR: el(el_start(i):el_start(i+1)-1)).
  subroutine node_elements(q, el_start, el)
    type(quad_mesh), intent(in)       :: q            !< the mesh
    integer, allocatable, intent(out) :: el_start(:)  !< (nnode + 1) offsets
    integer, allocatable, intent(out) :: el(:)        !< element ids
    integer, allocatable :: fill(:)
    integer :: e, a, i
    allocate (el_start(q%nnode + 1), fill(q%nnode))
    el_start = 0
    do e = 1, q%nelem
       do a = 1, 4
          el_start(q%conn(a, e) + 1) = el_start(q%conn(a, e) + 1) + 1
       end do
    end do
    el_start(1) = 1
    do i = 1, q%nnode
       el_start(i + 1) = el_start(i + 1) + el_start(i)
    end do
    allocate (el(el_start(q%nnode + 1) - 1))
    fill = el_start(1:q%nnode)
    do e = 1, q%nelem
       do a = 1, 4
          i = q%conn(a, e)
          el(fill(i)) = e
          fill(i) = fill(i) + 1
       end do
    end do
  end subroutine node_elements

  !> Each active node in turn by a compass search (8 directions, step halved on failure) to the
  !> position that maximises the smallest corner cross product of its elements.
  subroutine untangle_nodes(q, el_start, el, active)
    type(quad_mesh), intent(inout) :: q                   !< the mesh
    integer, intent(in)            :: el_start(:), el(:)  !< node elements
    logical, intent(in)            :: active(:)           !< (nnode) nodes to move
    integer, parameter :: max_halvings = 12
    real(dp), parameter :: dirs(2, 8) = reshape([1.0_dp, 0.0_dp, -1.0_dp, 0.0_dp, 0.0_dp, 1.0_dp, &
         0.0_dp, -1.0_dp, 0.7071_dp, 0.7071_dp, -0.7071_dp, 0.7071_dp, 0.7071_dp, -0.7071_dp, &
         -0.7071_dp, -0.7071_dp], [2, 8])
    real(dp) :: best, trial, step, x0(2)
    integer :: i, k, h
    logical :: improved
    do i = 1, q%nnode
       if (.not. active(i)) cycle
       step = 0.5_dp * local_length(q, el_start, el, i)
       best = worst_corner(q, el_start, el, i)
       do h = 1, max_halvings
          improved = .false.
          do k = 1, 8
             x0 = q%x(:, i)
             q%x(:, i) = x0 + step * dirs(:, k)
             trial = worst_corner(q, el_start, el, i)
             if (trial > best) then
                best = trial
                improved = .true.
             else
                q%x(:, i) = x0
             end if
          end do
          if (.not. improved) step = 0.5_dp * step
       end do
    end do
  end subroutine untangle_nodes

  !> Smallest corner cross product of the elements of node i [m^2].
  real(dp) function worst_corner(q, el_start, el, i) result(w)
    type(quad_mesh), intent(in) :: q                   !< the mesh
    integer, intent(in)         :: el_start(:), el(:)  !< node elements
    integer, intent(in)         :: i                   !< the node
    integer :: k, a
    w = huge(1.0_dp)
    do k = el_start(i), el_start(i + 1) - 1
       w = min(w, minval([(corner_cross(q%x(:, q%conn(:, el(k))), a), a = 1, 4)]))
    end do
  end function worst_corner

  !> Mean edge length of the elements of node i [m].
  real(dp) function local_length(q, el_start, el, i) result(l)
    type(quad_mesh), intent(in) :: q                   !< the mesh
    integer, intent(in)         :: el_start(:), el(:)  !< node elements
    integer, intent(in)         :: i                   !< the node
    integer :: k, a
    l = 0.0_dp
    do k = el_start(i), el_start(i + 1) - 1
       do a = 1, 4
          l = l + norm2(q%x(:, q%conn(modulo(a, 4) + 1, el(k))) - q%x(:, q%conn(a, el(k))))
       end do
    end do
    l = l / (4 * max(1, el_start(i + 1) - el_start(i)))
  end function local_length

  !> One Jacobi sweep: every active node to the mean of its edge neighbours.
  subroutine smooth_nodes(q, nb_start, nb, active)
    type(quad_mesh), intent(inout) :: q                   !< the mesh
    integer, intent(in)            :: nb_start(:), nb(:)  !< node neighbours
    logical, intent(in)            :: active(:)           !< (nnode) nodes to move
    real(dp) :: xnew(2, q%nnode)
    integer :: i, k
    xnew = q%x
    do i = 1, q%nnode
       if (.not. active(i)) cycle
       xnew(:, i) = 0.0_dp
       do k = nb_start(i), nb_start(i + 1) - 1
          xnew(:, i) = xnew(:, i) + q%x(:, nb(k))
       end do
       xnew(:, i) = xnew(:, i) / (nb_start(i + 1) - nb_start(i))
    end do
    q%x = xnew
  end subroutine smooth_nodes
end module mesh_repair
