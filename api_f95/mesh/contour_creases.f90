!> Purpose: find and cut the creases of a body's contour polyline that are narrower than the
!> mesh can resolve (REZONE_MODE=REMESH; docs/theory.md 3.9).
!>
!> Where a cell wraps the capillary entrance corner its surface can fold: the contour runs a
!> fraction of a micrometre into the cell and back out within less than one contour spacing (a
!> crease), or crosses itself. A resampling at the built spacing cannot follow such a fold (the
!> resampled contour crosses itself and the mesher refuses it), and the cell model has neither
!> the bending stiffness of a real cortex nor self-contact to stop it. Before a remesh the
!> crease is cut: the points between its two lips are dropped, the chord between the lips
!> closes it (the few points of the new mesh in the closed pocket take the state of the old
!> mesh's nearest element), and restore_volume keeps the body's volume.
!>
!> A crease: points i < j of the polyline, j >= i + 2, with |x_j - x_i| < width while the
!> contour between them is at least min_arc_ratio times longer than that chord (a V-notch of
!> opening angle below 2 asin(1 / min_arc_ratio) = 39 degrees) and at most max_arc long (and at
!> most a quarter of the whole polyline); or two segments that cross within that reach. A sharp
!> but open corner (90 degrees: arc / chord <= sqrt 2) and a finely sampled straight stretch
!> (ratio 1) are not creases; of a deeper slot narrower than width, the bottom max_arc is.
module contour_creases
  use pakfsi_kinds, only: dp
  use boundary_geometry, only: segments_cross, polygon_volume
  implicit none
  private
  public :: without_creases, has_crease

  !> Contour between a crease's lips over the chord between them, at least [-].
  real(dp), parameter :: min_arc_ratio = 3.0_dp

  !> What without_creases cut.
  type, public :: crease_cuts
     integer :: n_cut = 0             !< creases cut
     integer :: n_dropped = 0         !< points dropped with them
     real(dp) :: widest = 0.0_dp      !< widest chord that closed one [m]
     real(dp) :: area = 0.0_dp        !< sum of the |areas| between dropped arcs and chords [m^2]
  end type crease_cuts

contains

  !> The polyline xp without the inner points of its creases (its first and last point always
  !> kept): each crease from the first point on is cut at its outermost lips.
  function without_creases(xp, width, max_arc, cuts) result(xq)
    real(dp), intent(in)           :: xp(:,:)  !< (2, n) polyline [m]
    real(dp), intent(in)           :: width    !< widest chord that closes a crease [m]
    real(dp), intent(in)           :: max_arc  !< longest contour a crease may hold [m]
    type(crease_cuts), intent(out) :: cuts     !< what was cut
    real(dp), allocatable          :: xq(:,:)  !< (2, m <= n) the polyline cut [m]
    logical :: keep(size(xp, 2))
    real(dp) :: reach
    integer :: i, j, n
    n = size(xp, 2)
    reach = crease_reach(xp, max_arc)
    keep = .true.
    i = 1
    do while (i < n - 1)
       j = outer_lip(xp, i, width, reach)
       if (j == 0) then
          i = i + 1
          cycle
       end if
       keep(i + 1:j - 1) = .false.
       cuts%n_cut = cuts%n_cut + 1
       cuts%n_dropped = cuts%n_dropped + (j - i - 1)
       cuts%widest = max(cuts%widest, norm2(xp(:, j) - xp(:, i)))
       cuts%area = cuts%area + abs(polygon_volume(xp(:, i:j), .false.))
       i = j
    end do
    allocate (xq(2, count(keep)))
    xq(1, :) = pack(xp(1, :), keep)
    xq(2, :) = pack(xp(2, :), keep)
  end function without_creases

  !> Whether the polyline xp has a crease (see the module header).
  logical function has_crease(xp, width, max_arc) result(yes)
    real(dp), intent(in) :: xp(:,:)  !< (2, n) polyline [m]
    real(dp), intent(in) :: width    !< widest chord that closes a crease [m]
    real(dp), intent(in) :: max_arc  !< longest contour a crease may hold [m]
    real(dp) :: reach
    integer :: i
    reach = crease_reach(xp, max_arc)
    yes = .false.
    do i = 1, size(xp, 2) - 2
       yes = outer_lip(xp, i, width, reach) > 0
       if (yes) return
    end do
  end function has_crease

  !> Longest contour a crease of xp may hold: max_arc, at most a quarter of xp's length [m].
  pure real(dp) function crease_reach(xp, max_arc) result(reach)
    real(dp), intent(in) :: xp(:,:)  !< (2, n) polyline [m]
    real(dp), intent(in) :: max_arc  !< longest contour a crease may hold [m]
    reach = min(max_arc, 0.25_dp * sum(norm2(xp(:, 2:) - xp(:, :size(xp, 2) - 1), dim=1)))
  end function crease_reach

  !> The farthest point j > i + 1 within max_arc along the polyline that closes a crease with
  !> point i (a narrow chord, or the end j of a segment (j - 1, j) that crosses segment
  !> (i, i + 1)); 0 when there is none.
  pure integer function outer_lip(xp, i, width, max_arc) result(jbest)
    real(dp), intent(in) :: xp(:,:)  !< (2, n) polyline [m]
    integer, intent(in)  :: i        !< the first lip
    real(dp), intent(in) :: width    !< widest chord that closes a crease [m]
    real(dp), intent(in) :: max_arc  !< longest contour a crease may hold [m]
    real(dp) :: arc, chord
    integer :: j
    jbest = 0
    arc = norm2(xp(:, i + 1) - xp(:, i))
    do j = i + 2, size(xp, 2)
       arc = arc + norm2(xp(:, j) - xp(:, j - 1))
       if (arc > max_arc) exit
       chord = norm2(xp(:, j) - xp(:, i))
       if (chord < width .and. arc >= min_arc_ratio * chord) jbest = j
       if (j >= i + 3) then
          if (segments_cross(xp(:, i), xp(:, i + 1), xp(:, j - 1), xp(:, j))) jbest = j
       end if
    end do
  end function outer_lip
end module contour_creases
