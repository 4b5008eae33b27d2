!> Purpose: the solids' meshes after a converged FSI step (*SOLID REZONE): a mesh whose contour
!> has stretched, or whose elements have sharp corners, is smoothed (solid_rezone) or, with
!> REZONE_MODE=REMESH, replaced by a new mesh of the body's current shape (solid_remesh_step).
module fsi_solid_rezone
  use pakfsi_kinds, only: dp
  use model_types, only: model, geom_axisymmetric
  use solid_problem, only: solid_state
  use solid_rezone, only: contour_stretch, worst_corner_now, rezone_body
  use solid_remesh, only: transfer_stats
  use solid_remesh_step, only: remesh_body, spacing_ratio, pole_segment_length, &
       contour_creased, crease_cuts
  use solid_output, only: track_nodes
  use error_handling, only: info_message, warning_message
  implicit none
  private
  public :: rezone_solids

  !> A mesh is also rezoned when an element corner's sine falls below this (a surface layer
  !> sheared flat along the capillary wall) [-].
  real(dp), parameter :: rezone_min_corner = 0.15_dp
  !> REZONE_MODE=REMESH: a cell is also remeshed when its mean contour segment has grown beyond
  !> this many times the spacing of its mesh as built (the remesh restores that spacing) [-].
  real(dp), parameter :: remesh_spacing_limit = 1.25_dp

contains

  !> Rezone every solid whose contour has stretched beyond its *SOLID REZONE ratio, or whose
  !> mesh has a corner sharper than asin(rezone_min_corner): by smoothing (solid_rezone) or, with
  !> REZONE_MODE=REMESH, by a new mesh (remesh_solid; also when the mean contour segment has
  !> grown beyond remesh_spacing_limit times the built spacing).
  subroutine rezone_solids(m, s, workdir, context, tracks)
    type(model), intent(in)          :: m          !< the model
    type(solid_state), intent(inout) :: s          !< the solids at the end of a converged step
    character(len=*), intent(in)     :: workdir    !< folder for the mesher's work files
    character(len=*), intent(in)     :: context    !< the step, for messages
    integer, allocatable, intent(inout) :: tracks(:)  !< tracked nodes (*TRACK)
    real(dp) :: ratio, corner, spacing
    integer :: b
    logical :: ok
    character(len=400) :: why
    character(len=16) :: method
    character(len=320) :: text
    real(dp) :: pole
    pole = pole_segment_length(m, m%fluid%geometry == geom_axisymmetric)
    do b = 1, size(s%bodies)
       associate (spec => m%solids(s%bodies(b)%spec))
         if (spec%rezone <= 0.0_dp) cycle
         corner = worst_corner_now(s%bodies(b))
         if (spec%rezone_remesh) then
            ratio = contour_stretch(s%bodies(b), pole)
            spacing = spacing_ratio(s%bodies(b))
            if (ratio > spec%rezone .or. corner < rezone_min_corner .or. &
                 spacing > remesh_spacing_limit .or. contour_creased(s%bodies(b))) &
                 call remesh_solid(m, s, b, workdir, context, ratio, corner, spacing, pole, &
                 tracks)
            cycle
         end if
         ratio = contour_stretch(s%bodies(b))
         if (ratio <= spec%rezone .and. corner >= rezone_min_corner) cycle
         call rezone_body(s%bodies(b), ratio > spec%rezone, spec%rezone_best, ok, why, method)
         if (ok) then
            write (text, '(a,f0.2,a,f0.2,a,f0.3,a)') context//': solid '//trim(spec%name)// &
                 ' rezoned by '//trim(method)//' smoothing (longest contour segment ', ratio, &
                 ' times the mean, now ', contour_stretch(s%bodies(b)), &
                 '; worst corner sine now ', worst_corner_now(s%bodies(b)), ')'
            call info_message(trim(text))
         else
            call warning_message('rezone_solids', context//': solid '//trim(spec%name)// &
                 ' not rezoned: '//trim(why))
         end if
       end associate
    end do
  end subroutine rezone_solids

  !> Remesh solid b (REZONE_MODE=REMESH, solid_remesh_step), find the tracked nodes anew and
  !> report it; a failed remesh is a warning (the body goes on with its mesh).
  subroutine remesh_solid(m, s, b, workdir, context, ratio, corner, spacing, pole, tracks)
    type(model), intent(in)          :: m          !< the model
    type(solid_state), intent(inout) :: s          !< the solids at the end of a converged step
    integer, intent(in)              :: b          !< the body
    character(len=*), intent(in)     :: workdir    !< folder for the mesher's work files
    character(len=*), intent(in)     :: context    !< the step, for messages
    real(dp), intent(in)             :: ratio      !< longest over mean contour segment before
                                                   !< (pole segments against their clearance) [-]
    real(dp), intent(in)             :: corner     !< worst corner sine before [-]
    real(dp), intent(in)             :: spacing    !< mean contour segment before over the
                                                   !< built one [-]
    real(dp), intent(in)             :: pole       !< length a pole segment may have
                                                   !< (pole_segment_length) [m]
    integer, allocatable, intent(inout) :: tracks(:)  !< tracked nodes (*TRACK)
    type(transfer_stats) :: stats
    type(crease_cuts) :: cuts
    logical :: ok
    character(len=400) :: why
    character(len=700) :: text
    character(len=120) :: creases
    character(len=:), allocatable :: name
    name = trim(m%solids(s%bodies(b)%spec)%name)
    call remesh_body(s, b, m%fluid%geometry == geom_axisymmetric, workdir, context, stats, cuts, &
         ok, why)
    if (.not. ok) then
       call warning_message('rezone_solids', context//': solid '//name//' not remeshed: '// &
            trim(why))
       return
    end if
    call track_nodes(m, s, tracks)
    associate (body => s%bodies(b))
      write (text, '(a,i0,3(a,f0.3),3(a,i0),3(a,f0.3),a,i0,a,es9.2,a,f0.3,a)') context// &
           ': solid '// &
           name//' remeshed (mesh ', body%generation, '; longest contour segment ', ratio, &
           ' x the mean, mean ', spacing, ' x the built spacing, worst corner sine ', corner, &
           '; now ', body%mesh%nelem, ' elements, ', body%mesh%nnode, ' nodes, ', &
           size(body%mesh%contour), ' on the contour; longest segment ', contour_stretch(body, pole), &
           ' x the mean, mean ', spacing_ratio(body), ' x built, worst corner sine ', &
           worst_corner_now(body), '; ', stats%n_outside, &
           ' points clamped, largest det V0 correction ', stats%max_det_correction, &
           '; shear strain energy kept ', 100.0_dp * stats%strain_after / &
           max(stats%strain_before, tiny(1.0_dp)), ' %'
    end associate
    creases = ''
    if (cuts%n_cut > 0) write (creases, '(a,i0,a,i0,a,es9.2,a,es9.2,a)') '; ', cuts%n_cut, &
         ' contour crease(s) cut, ', cuts%n_dropped, ' points dropped, widest ', cuts%widest, &
         ' m, area ', cuts%area, ' m^2'
    text = trim(text)//trim(creases)//')'
    call info_message(trim(text))
  end subroutine remesh_solid
end module fsi_solid_rezone
