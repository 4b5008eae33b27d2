!> Purpose: the fluid mesh of an FSI step: a new one around the solids' current contours, or,
!> with *REMESH STRATEGY=ON_DEMAND, the previous one moved with the solids until the remesh
!> criterion trips; and the step's mesh moved to the step's end for the output.
module fsi_fluid_mesh
  use pakfsi_kinds, only: dp
  use model_types, only: model, remesh_on_demand
  use mesh_types, only: pslg, quad_mesh
  use mesh_motion, only: motion_reference, start_motion_reference, move_mesh, interface_motion_ratio
  use quad_quality, only: worst_quality
  use fluid_mesh_builder, only: mesh_pslg
  use fsi_interface, only: interface_map, build_fsi_pslg, match_interface
  use fsi_problem, only: fsi_state
  use fsi_step_types, only: fsi_step_state
  use run_timers, only: phase_times, wall_time
  use error_handling, only: info_message
  implicit none
  private
  public :: remesh_fluid, mesh_at_step_end

contains

  !> The step's fluid mesh st%q. EVERY_STEP (and the first step): a new mesh around the solids'
  !> current contours, the interface midpoints placed on the solid nodes, the curved walls
  !> snapped. ON_DEMAND: the previous mesh moved with the solids (mesh_motion), unless an
  !> interface node has moved more than MOVE_FRACTION x its local size since the last remesh,
  !> or the worst element quality is below MIN_QUALITY (or <= 0: inverted): then a new mesh.
  !> A new mesh that cannot be made is returned in `failure` (the step and the cause): meshgen
  !> refusing the graph after the solids moved, or a mesh left inverted by the midpoint
  !> placement. Only the run's first mesh, the deck's own geometry, stops the run at once when
  !> meshgen refuses it (bad input, exit 2).
  subroutine remesh_fluid(m, c, st, workdir, context, times, failure)
    type(model), intent(in)             :: m        !< the model (with interface parts)
    type(fsi_state), intent(in)         :: c        !< the coupled system (solid positions)
    type(fsi_step_state), intent(inout) :: st       !< q, remeshed, motion and (on a remesh)
                                                    !< map set; q_old read
    character(len=*), intent(in)        :: workdir  !< mesh folder
    character(len=*), intent(in)        :: context  !< the step, for messages
    type(phase_times), intent(inout)    :: times    !< timers (motion counts as transfer)
    character(len=*), intent(out)       :: failure  !< why no mesh was made ('' = made)
    type(pslg) :: g
    integer, allocatable :: nodes(:)
    real(dp), allocatable :: x_target(:,:)
    real(dp) :: t0, ratio, qual
    integer :: worst_elem
    character(len=200) :: why
    failure = ''
    if (allocated(st%u_old) .and. m%remesh%strategy == remesh_on_demand .and. &
         same_contour_counts(c, st%map)) then
       t0 = wall_time()
       call interface_targets(c, st%map, nodes, x_target)
       st%q = st%q_old
       call move_mesh(st%motion, nodes, x_target, st%q)
       ratio = interface_motion_ratio(st%motion, nodes, x_target)
       call worst_quality(st%q, qual, worst_elem)
       times%transfer = times%transfer + wall_time() - t0
       st%remeshed = .not. (ratio <= m%remesh%move_fraction .and. qual >= m%remesh%min_quality &
            .and. qual > 0.0_dp)
       if (.not. st%remeshed) return
       write (why, '(a,a,f7.3,a,f7.3,a,i0,a)') context, ': remeshing (interface moved', ratio, &
            ' x local size, worst quality', qual, ' at element ', worst_elem, ')'
       call info_message(trim(why))
    end if
    t0 = wall_time()
    call build_fsi_pslg(m, c%s, st%map, g)
    times%pslg = times%pslg + wall_time() - t0
    if (allocated(st%u_old)) then
       call mesh_pslg(m, g, workdir, context, st%q, times, failure=failure)
       if (len_trim(failure) > 0) return
    else
       call mesh_pslg(m, g, workdir, context, st%q, times)
    end if
    call match_interface(c%s, st%map, st%q, g%nseg, context, failure)
    if (len_trim(failure) > 0) return
    st%remeshed = .true.
    call start_motion_reference(st%q, .true., st%motion)
  end subroutine remesh_fluid

  !> True when every solid still has the contour node count of the interface map (a remeshed
  !> solid may have another; the fluid must then be remeshed).
  logical function same_contour_counts(c, map) result(same)
    type(fsi_state), intent(in)     :: c    !< the coupled system
    type(interface_map), intent(in) :: map  !< the interface of the previous mesh
    integer :: b
    same = .true.
    do b = 1, size(c%s%bodies)
       same = same .and. size(c%s%bodies(b)%mesh%contour) == map%ncontour(b)
    end do
  end function same_contour_counts

  !> The step's fluid mesh moved with the solids to the end of the step, for the output: the
  !> interface nodes onto the contour at t_n, the interior nodes by the motion of *REMESH
  !> ON_DEMAND, the walls fixed; so fluid and solids in results.h5 are at the same time.
  function mesh_at_step_end(c, map, q) result(q_end)
    type(fsi_state), intent(in)     :: c      !< the coupled system after the step
    type(interface_map), intent(in) :: map    !< the interface of q
    type(quad_mesh), intent(in)     :: q      !< the step's mesh (solids at the step start)
    type(quad_mesh) :: q_end
    type(motion_reference) :: ref
    integer, allocatable :: nodes(:)
    real(dp), allocatable :: x_target(:,:)
    q_end = q
    call start_motion_reference(q, .false., ref)
    call interface_targets(c, map, nodes, x_target)
    call move_mesh(ref, nodes, x_target, q_end)
  end function mesh_at_step_end

  !> The fluid interface nodes and the current positions of their solid contour nodes (the
  !> positions the PSLG of a remesh would use, bit for bit).
  subroutine interface_targets(c, map, nodes, x_target)
    type(fsi_state), intent(in)        :: c              !< the coupled system
    type(interface_map), intent(in)    :: map            !< the interface
    integer, allocatable, intent(out)  :: nodes(:)       !< fluid node ids
    real(dp), allocatable, intent(out) :: x_target(:,:)  !< (2, size(nodes)) positions [m]
    integer :: b, k, n, kc
    allocate (nodes(count(map%fluid_node > 0)), x_target(2, count(map%fluid_node > 0)))
    n = 0
    do b = 1, size(c%s%bodies)
       do k = 1, map%ncontour(b)
          if (map%fluid_node(k, b) == 0) cycle
          n = n + 1
          kc = c%s%bodies(b)%mesh%contour(k)
          nodes(n) = map%fluid_node(k, b)
          x_target(:, n) = c%s%bodies(b)%mesh%x0(:, kc) + c%s%bodies(b)%u(:, kc)
       end do
    end do
  end subroutine interface_targets
end module fsi_fluid_mesh
