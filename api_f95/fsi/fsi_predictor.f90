!> Purpose: the first Newton iterate of a monolithic FSI step, extrapolated from the last two
!> converged steps instead of the start-of-step state (docs/theory.md 3.6, "Predictor"):
!>   v^0 = v_n + r (v_n - v_{n-1}),  r = dt / dt_{n-1}   (solid velocities, fluid v and p),
!> the solid displacement consistent with v^0 by the time rule (u^0 = u_t + dt v^0 for Euler),
!> the fluid change of the last step carried to the step's mesh by the field transfer, the
!> interface nodes given the predicted solid velocity and the prescribed values reapplied.
!> Without a last step (the first step, or the first after a restart from an older
!> checkpoint) r = 0: the old velocities with a consistent displacement. The predictor changes
!> the Newton path only; the converged state is the solution of the same equations.
module fsi_predictor
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use fsi_problem, only: fsi_state
  use fsi_step_types, only: fsi_step_state, step_change
  use fsi_fluid_step, only: set_interface_velocity
  use fluid_dofs, only: apply_dirichlet
  use solid_problem, only: solid_state, displacement_from_velocity
  use field_transfer, only: transfer_report, transfer_fields
  use run_timers, only: phase_times, wall_time
  implicit none
  private
  public :: keep_solid_change, keep_fluid_change, predict_step_start

contains

  !> After a converged step of size dt (before any rezoning of the solids): keep each solid's
  !> velocity change v - v_t over it.
  subroutine keep_solid_change(s, dt, change)
    type(solid_state), intent(in)    :: s       !< the solids at the step's end
    real(dp), intent(in)             :: dt      !< the step [s]
    type(step_change), intent(inout) :: change  !< solid(:)%dv and dt set
    integer :: b
    if (.not. allocated(change%solid)) allocate (change%solid(size(s%bodies)))
    do b = 1, size(s%bodies)
       change%solid(b)%dv = s%bodies(b)%v - s%bodies(b)%v_t
    end do
    change%dt = dt
  end subroutine keep_solid_change

  !> After a converged step: keep the fluid's change u - u_old on the step's mesh.
  subroutine keep_fluid_change(c, change)
    type(fsi_state), intent(in)      :: c       !< the coupled system after the step
    type(step_change), intent(inout) :: change  !< du set
    change%du = c%f%u - c%f%uold
  end subroutine keep_fluid_change

  !> Replace the step's initial iterate (set up by set_up_coupled_system: old fields on st%q,
  !> solids at the step's start) by the extrapolation of the module header.
  subroutine predict_step_start(m, c, st, times)
    type(model), intent(in)          :: m      !< the model (the fluid's prescribed values)
    type(fsi_state), intent(inout)   :: c      !< the coupled system, its state predicted
    type(fsi_step_state), intent(in) :: st     !< the step (clock, meshes, last change)
    type(phase_times), intent(inout) :: times  !< transfer time added
    real(dp) :: r, t0
    r = 0.0_dp
    if (st%change%dt > 0.0_dp) r = st%clock%dt / st%change%dt
    call predict_solids(c%s, st%change, r)
    if (r > 0.0_dp .and. allocated(st%change%du)) then
       t0 = wall_time()
       call predict_fluid(c, st, r)
       times%transfer = times%transfer + wall_time() - t0
    end if
    call set_interface_velocity(c, st%map)
    call apply_dirichlet(m, st%q, c%f%d, c%f%t, .false., c%f%u)
  end subroutine predict_step_start

  !> v = v_t + r dv per body (a body whose node count changed since, by a solid remesh, keeps
  !> v_t), then u from v by the time rule.
  subroutine predict_solids(s, change, r)
    type(solid_state), intent(inout) :: s       !< the solids (prepared for the step)
    type(step_change), intent(in)    :: change  !< the last step's change
    real(dp), intent(in)             :: r       !< dt / dt of the last step; 0 = none [-]
    integer :: b
    do b = 1, size(s%bodies)
       associate (body => s%bodies(b))
         body%v = body%v_t
         if (r > 0.0_dp .and. allocated(change%solid)) then
            if (size(change%solid(b)%dv, 2) == size(body%v, 2)) &
                 body%v = body%v_t + r * change%solid(b)%dv
         end if
         call displacement_from_velocity(s, body)
       end associate
    end do
  end subroutine predict_solids

  !> Fluid u += r du, du carried from st%q_old to st%q (the same nodes when the mesh was moved,
  !> not rebuilt; 0 at new nodes outside the old mesh).
  subroutine predict_fluid(c, st, r)
    type(fsi_state), intent(inout)   :: c   !< the coupled system (fluid state predicted)
    type(fsi_step_state), intent(in) :: st  !< the step (meshes, last change)
    real(dp), intent(in)             :: r   !< dt / dt of the last step [-]
    real(dp), allocatable :: du(:,:)
    logical, allocatable :: found(:)
    type(transfer_report) :: rep
    if (.not. st%remeshed) then
       if (size(st%change%du, 2) /= size(c%f%u, 2)) return
       c%f%u = c%f%u + r * st%change%du
       return
    end if
    allocate (du(size(c%f%u, 1), st%q%nnode), found(st%q%nnode))
    call transfer_fields(st%q_old, st%change%du, st%q, du, found, rep)
    c%f%u = c%f%u + r * du
  end subroutine predict_fluid
end module fsi_predictor
