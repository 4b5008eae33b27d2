!> Purpose: the one owner of an FSI run's clock (fsi_clock: step, t, dt) and its step-size
!> control: a step begins at t with dt cut to END; a failed step is retried with half the step
!> (down to DT_MIN) from the same start t; a converged step advances t, after which the step
!> grows back towards DT and, with MAX_MOVE > 0, is limited by the fastest solid node.
module fsi_step_control
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use fsi_problem, only: fsi_state
  use fsi_step_types, only: fsi_clock, step_failure
  use solid_problem, only: solid_state, solid_body, solid_prepare_step, solid_restore_step
  use error_handling, only: warning_message
  implicit none
  private
  public :: start_clock, resume_clock, begin_step, retry_smaller_step, stop_at_step, &
       advance_time, choose_next_step, end_reached, step_label, excess_solid_motion

contains

  !> The clock of a new run: step 0 at t = 0, the first step of size DT.
  subroutine start_clock(clock, m)
    type(fsi_clock), intent(out) :: clock  !< the clock
    type(model), intent(in)      :: m      !< the model (*TRANSIENT)
    clock%dt = m%time%dt
  end subroutine start_clock

  !> The clock of a restart: after `step` at time t, the next step of size dt.
  subroutine resume_clock(clock, step, t, dt)
    type(fsi_clock), intent(out) :: clock  !< the clock
    integer, intent(in)          :: step   !< the step the checkpoint ends [-]
    real(dp), intent(in)         :: t, dt  !< its time and the next step's size [s]
    clock%step = step
    clock%t = t
    clock%dt = dt
    clock%step0 = step
    clock%t_begin = t
  end subroutine resume_clock

  !> Begin the next step (its size cut so as not to pass END) and prepare the solids for it.
  subroutine begin_step(clock, m, s)
    type(fsi_clock), intent(inout)   :: clock  !< the clock
    type(model), intent(in)          :: m      !< the model
    type(solid_state), intent(inout) :: s      !< the solids
    clock%step = clock%step + 1
    clock%dt = min(clock%dt, m%time%end_time - clock%t)
    call solid_prepare_step(s, clock%t + clock%dt, clock%dt, 1.0_dp)
  end subroutine begin_step

  !> After a failed step: restore the solids, halve the step and prepare it again from the same
  !> start; below DT_MIN the failure is recorded instead (the caller stops the run, exit 3).
  subroutine retry_smaller_step(clock, m, s, why, failure)
    type(fsi_clock), intent(inout)    :: clock    !< the clock
    type(model), intent(in)           :: m        !< the model (DT_MIN)
    type(solid_state), intent(inout)  :: s        !< the solids, restored to the step's start
    character(len=*), intent(in)      :: why      !< why the step failed
    type(step_failure), intent(inout) :: failure  !< set when no smaller step is allowed
    character(len=32) :: num
    character(len=:), allocatable :: context
    context = step_label(clock)
    call solid_restore_step(s)
    if (0.5_dp * clock%dt < m%time%dt_min) then
       call stop_at_step(clock, context//': '//trim(why)//'; no smaller step allowed (DT_MIN)', &
            failure)
       return
    end if
    clock%dt = 0.5_dp * clock%dt
    write (num, '(es10.3)') clock%dt
    call warning_message('run_fsi_model', context//': '//trim(why)// &
         '; retrying with dt = '//trim(adjustl(num))//' s')
    call solid_prepare_step(s, clock%t + clock%dt, clock%dt, 1.0_dp)
  end subroutine retry_smaller_step

  !> Record that the step under way cannot be done (the caller stops the run, exit 3).
  subroutine stop_at_step(clock, why, failure)
    type(fsi_clock), intent(in)       :: clock    !< the clock
    character(len=*), intent(in)      :: why      !< the step and why it cannot be done
    type(step_failure), intent(inout) :: failure  !< set
    failure%failed = .true.
    failure%step = clock%step
    failure%t = clock%t + clock%dt
    failure%message = trim(why)//', run stopped (last checkpoint kept)'
  end subroutine stop_at_step

  !> A step converged: the clock moves to its end.
  subroutine advance_time(clock)
    type(fsi_clock), intent(inout) :: clock  !< the clock
    clock%t = clock%t + clock%dt
  end subroutine advance_time

  !> The size of the step after a converged one: it grows back by at most 2 towards DT (after a
  !> cut step) and, with MAX_MOVE > 0, is the size at which the fastest solid node would move
  !> MAX_MOVE times its body's mean contour spacing, never below DT_MIN.
  subroutine choose_next_step(clock, m, c)
    type(fsi_clock), intent(inout) :: clock  !< the clock (dt: the step just done on entry)
    type(model), intent(in)        :: m      !< the model
    type(fsi_state), intent(in)    :: c      !< the coupled system after the step
    real(dp) :: vmax, dt_next
    integer :: b
    dt_next = min(m%time%dt, 2.0_dp * clock%dt)
    if (m%time%max_move > 0.0_dp) then
       do b = 1, size(c%s%bodies)
          vmax = maxval(norm2(c%s%bodies(b)%v, dim=1))
          if (vmax > 0.0_dp) dt_next = min(dt_next, m%time%max_move * &
               mean_contour_spacing(c%s%bodies(b)) / vmax)
       end do
       dt_next = max(dt_next, m%time%dt_min)
    end if
    clock%dt = dt_next
  end subroutine choose_next_step

  !> True when the clock has reached the deck's END (to 1e-9 DT).
  logical function end_reached(clock, m) result(reached)
    type(fsi_clock), intent(in) :: clock  !< the clock
    type(model), intent(in)     :: m      !< the model (*TRANSIENT)
    reached = clock%t >= m%time%end_time - 1.0e-9_dp * m%time%dt
  end function end_reached

  !> 'step N (t = end of the step under way s)', for messages.
  function step_label(clock) result(label)
    type(fsi_clock), intent(in) :: clock  !< the clock
    character(len=:), allocatable :: label
    character(len=64) :: line
    write (line, '(a,i0,a,es12.5,a)') 'step ', clock%step, ' (t = ', clock%t + clock%dt, ' s)'
    label = trim(line)
  end function step_label

  !> With MAX_MOVE > 0: why a converged step is not accepted ('' if it is): a solid node moved
  !> more than move_excess x MAX_MOVE x its body's mean contour spacing in the step (the step
  !> size was chosen for MAX_MOVE: a jump far beyond it is a sudden fold, e.g. a cell's tip
  !> shooting along the axis, that a smaller step may avoid).
  function excess_solid_motion(m, c) result(failure)
    type(model), intent(in)     :: m        !< the model
    type(fsi_state), intent(in) :: c        !< the coupled system after Newton
    character(len=200) :: failure
    real(dp), parameter :: move_excess = 4.0_dp
    real(dp) :: jump   ! the largest nodal motion of the step / mean contour spacing [-]
    integer :: b, node
    failure = ''
    if (m%time%max_move <= 0.0_dp) return
    do b = 1, size(c%s%bodies)
       associate (body => c%s%bodies(b))
         node = maxloc(norm2(body%u - body%u_t, dim=1), dim=1)
         jump = norm2(body%u(:, node) - body%u_t(:, node)) / mean_contour_spacing(body)
         if (jump > move_excess * m%time%max_move) then
            write (failure, '(a,i0,3a,f0.2,a,f0.2,a)') 'node ', node, ' of solid ', &
                 trim(m%solids(body%spec)%name), ' moved ', jump, &
                 ' contour spacings in the step (MAX_MOVE ', m%time%max_move, ')'
            return
         end if
       end associate
    end do
  end function excess_solid_motion

  !> Mean distance between consecutive contour nodes of a body in its current position [m].
  real(dp) function mean_contour_spacing(body) result(spacing)
    type(solid_body), intent(in) :: body  !< the body
    integer :: k, n
    associate (ct => body%mesh%contour)
      n = size(ct)
      spacing = sum([(norm2(body%mesh%x0(:, ct(modulo(k, n) + 1)) + body%u(:, ct(modulo(k, n) &
           + 1)) - body%mesh%x0(:, ct(k)) - body%u(:, ct(k))), k = 1, n)]) / n
    end associate
  end function mean_contour_spacing
end module fsi_step_control
