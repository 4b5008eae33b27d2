!> Purpose: what an FSI run reports per step: the solids' measures (centroid, velocity, fluid
!> force, volume ratio, deformation, contact), the *PASSAGE decisions, the row of history.csv
!> and the progress line.
module fsi_report
  use pakfsi_kinds, only: dp, ik
  use model_types, only: model
  use fsi_problem, only: fsi_state
  use fsi_step_types, only: fsi_step_state, fsi_clock
  use interface_pressure, only: interface_pressure_force
  use fluid_postprocess, only: circumference_factor
  use solid_output, only: body_volume, body_centroid, tracked_displacement
  use passage_watch, only: watch_step, deformation_index, contact_measures
  use newton_solver, only: newton_report
  use run_output, only: col_len
  use error_handling, only: info_message
  implicit none
  private
  public :: report_bodies, watch_passages, fsi_history_columns, fsi_history_row, fsi_progress

contains

  !> st%rep_b of every solid: centroid, mean velocity, fluid force (minus the fluid residual at
  !> the interface nodes, plus the pressure follower correction), volume ratio, deformation
  !> index, smallest support gap and support force.
  subroutine report_bodies(m, c, st)
    type(model), intent(in)             :: m   !< the model
    type(fsi_state), intent(in)         :: c   !< the coupled system after the step
    type(fsi_step_state), intent(inout) :: st  !< rep_b set (map, vol0 read)
    integer :: b, k
    do b = 1, size(c%s%bodies)
       associate (rep => st%rep_b(b))
         call body_centroid(m, c%s%bodies(b), rep%xc, rep%vc)
         rep%force = 0.0_dp
         do k = 1, st%map%ncontour(b)
            if (st%map%fluid_node(k, b) == 0) cycle
            rep%force = rep%force - c%f%sys%resid(1:2, st%map%fluid_node(k, b))
         end do
         rep%force = (rep%force + interface_pressure_force(c%edges, c%s, c%f%u(3, :), b)) * &
              circumference_factor(m)
         rep%volume_ratio = body_volume(m, c%s%bodies(b)) / st%vol0(b)
         rep%deformation = deformation_index(m, c%s%bodies(b))
         call contact_measures(c%s, b, rep%gap, rep%contact_force)
         rep%contact_force = rep%contact_force * circumference_factor(m)
       end associate
    end do
  end subroutine report_bodies

  !> Update the *PASSAGE watches after a converged step ending at st%clock%t; report what was
  !> decided.
  subroutine watch_passages(m, c, st)
    type(model), intent(in)             :: m   !< the model
    type(fsi_state), intent(in)         :: c   !< the coupled system
    type(fsi_step_state), intent(inout) :: st  !< watch updated (rep_b, clock read)
    character(len=200) :: line
    integer :: k, b
    logical :: before
    real(dp) :: t
    t = st%clock%t
    do k = 1, size(m%passages)
       b = m%passages(k)%solid
       associate (w => st%watch(k), rep => st%rep_b(b))
         before = w%passed .or. w%arrested
         call watch_step(m%passages(k), c%s%bodies(b), rep%xc, rep%vc, rep%deformation, t, w)
         if (before) cycle
         if (w%passed) then
            write (line, '(3a,es12.5,a)') 'pakfsi: solid ', trim(m%solids(b)%name), &
                 ' passed at t = ', t, ' s'
            call info_message(trim(line))
         else if (w%arrested) then
            write (line, '(3a,es12.5,a,es12.5,a)') 'pakfsi: solid ', trim(m%solids(b)%name), &
                 ' arrested at t = ', t, ' s, centroid x = ', rep%xc(1), ' m'
            call info_message(trim(line))
         end if
       end associate
    end do
  end subroutine watch_passages

  !> Columns of history.csv of an FSI run.
  subroutine fsi_history_columns(m, cols)
    type(model), intent(in) :: m  !< the model
    character(len=col_len), allocatable, intent(out) :: cols(:)  !< column names
    integer :: k
    character(len=:), allocatable :: n
    cols = [character(len=col_len) :: 'step', 'time', 'dofs', 'newton_iterations', 'residual', &
         'remeshed']
    do k = 1, size(m%solids)
       n = trim(m%solids(k)%name)
       cols = [character(len=col_len) :: cols, 'x_'//n, 'y_'//n, 'vx_'//n, 'vy_'//n, 'fx_'//n, &
            'fy_'//n, 'volume_ratio_'//n, 'deformation_'//n]
       if (m%contact%active) cols = [character(len=col_len) :: cols, 'gap_min_'//n, &
            'contact_fx_'//n, 'contact_fy_'//n]
    end do
    do k = 1, size(m%tracks)
       cols = [character(len=col_len) :: cols, 'ux_'//trim(m%tracks(k)%name), &
            'uy_'//trim(m%tracks(k)%name)]
    end do
    do k = 1, size(m%forces)
       cols = [character(len=col_len) :: cols, 'force_'//trim(m%forces(k)%name)//'_x', &
            'force_'//trim(m%forces(k)%name)//'_y']
    end do
    do k = 1, size(m%parts)
       cols = [character(len=col_len) :: cols, 'flux_'//trim(m%parts(k)%name)]
    end do
  end subroutine fsi_history_columns

  !> The history row of the step just done.
  function fsi_history_row(m, c, st) result(row)
    type(model), intent(in)          :: m   !< the model
    type(fsi_state), intent(in)      :: c   !< the coupled system
    type(fsi_step_state), intent(in) :: st  !< the run's state after the step
    real(dp), allocatable :: row(:)
    integer :: k
    row = [real(st%clock%step, dp), st%clock%t, real(c%neq, dp), real(st%rep%iterations, dp), &
         st%rep%resid, merge(1.0_dp, 0.0_dp, st%remeshed)]
    do k = 1, size(st%rep_b)
       associate (rep => st%rep_b(k))
         row = [row, rep%xc, rep%vc, rep%force, rep%volume_ratio, rep%deformation]
         if (m%contact%active) row = [row, rep%gap, rep%contact_force]
       end associate
    end do
    do k = 1, size(m%tracks)
       row = [row, tracked_displacement(c%s%bodies(m%tracks(k)%solid), st%tracks(k))]
    end do
    do k = 1, size(m%forces)
       row = [row, st%fforce(:, k)]
    end do
    row = [row, st%flux]
  end function fsi_history_row

  !> Progress line of an FSI step. The steps are adaptive, so the time left is estimated from
  !> the simulated time this process has advanced (after a restart only that since t_begin) at
  !> the mean rate of its step loop (set-up and checkpoint reading left out). When a *PASSAGE
  !> rule may stop the run before END the estimate is an upper bound ("left <= ..., may end
  !> earlier"); at the step where it stops the run, nothing is left.
  subroutine fsi_progress(m, clock, rep, neq, elapsed, stepping, decided)
    type(model), intent(in)         :: m         !< the model (END, *PASSAGE)
    type(fsi_clock), intent(in)     :: clock     !< the clock after the step
    type(newton_report), intent(in) :: rep       !< Newton's report
    integer(ik), intent(in)         :: neq       !< equations
    real(dp), intent(in)            :: elapsed   !< wall time of this process so far [s]
    real(dp), intent(in)            :: stepping  !< wall time of its step loop so far [s]
    logical, intent(in)             :: decided   !< the *PASSAGE rule ends the run at this step
    character(len=200) :: line
    character(len=:), allocatable :: bound, note
    real(dp) :: left
    left = 0.0_dp
    if (clock%t > clock%t_begin .and. .not. decided) left = stepping / (clock%t - &
         clock%t_begin) * max(0.0_dp, m%time%end_time - clock%t)
    bound = ''
    note = ''
    if (decided) then
       note = ' (ended by *PASSAGE)'
    else if (m%stop_when_decided .and. size(m%passages) > 0 .and. left > 0.0_dp) then
       bound = '<='
       note = ' (may end earlier: *PASSAGE)'
    end if
    write (line, '(a,i0,a,es11.4,a,es10.3,a,i0,a,i0,a,f9.1,2a,f9.1,2a)') 'step ', clock%step, &
         '  t = ', clock%t, ' of ', m%time%end_time, ' s  dofs ', neq, '  newton ', &
         rep%iterations, '  elapsed ', elapsed, ' s  left ', bound, left, ' s', note
    call info_message(trim(line))
  end subroutine fsi_progress
end module fsi_report
