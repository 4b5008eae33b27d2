!> Purpose: the first Newton iterate of a monolithic FSI step, extrapolated from the last two
!> converged steps instead of the start-of-step state (docs/theory.md 3.6, "Predictor"):
!>   v^0 = v_n + r (v_n - v_{n-1}),  r = dt / dt_{n-1}   (solid velocities, fluid v and p),
!> the solid displacement consistent with v^0 by the time rule (u^0 = u_t + dt v^0 for Euler),
!> the fluid change of the last step carried to the step's mesh by the field transfer, the
!> interface nodes given the predicted solid velocity and the prescribed values reapplied.
!> Without a last step (the first step, or the first after a restart from an older
!> checkpoint) or with *NEWTON PREDICTOR=NO, r = 0: the old velocities with the consistent
!> displacement u = u_t + dt v_t. (The start-of-step state itself, u = u_t with v = v_t, is not
!> a state Newton can reach: the first increment would move u by dt v_t besides dt dv, a change
!> the tangent does not see, so the first step would not be a Newton step and a line search
!> along it could fail.)
!> Safeguard: the residual is assembled at both the r = 0 state and the extrapolation, and the
!> extrapolation is kept only if its residual norm is smaller (a step far longer than the
!> motion's time scale, e.g. FSI1's DT = 1 s towards a steady state, extrapolates past the
!> solution). The cost is two assemblies per step. The predictor changes the Newton path only;
!> the converged state is the solution of the same equations.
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
    type(model), intent(in)          :: m      !< the model (PREDICTOR; prescribed values)
    type(fsi_state), intent(inout)   :: c      !< the coupled system, its state predicted
    type(fsi_step_state), intent(in) :: st     !< the step (clock, meshes, last change)
    type(phase_times), intent(inout) :: times  !< transfer and assembly time added
    real(dp), allocatable :: u_start(:,:)
    real(dp) :: resid_start
    call predict_solids(c%s, st%change, 0.0_dp)
    if (.not. m%newton%predictor .or. st%change%dt <= 0.0_dp) return
    allocate (u_start, source=c%f%u)
    resid_start = residual_norm(c, times)
    call extrapolate_state(m, c, st, times)
    if (residual_norm(c, times) < resid_start) return
    c%f%u = u_start
    call predict_solids(c%s, st%change, 0.0_dp)
  end subroutine predict_step_start

  !> ||R|| of the coupled system at its state (huge if the assembly fails, e.g. an element
  !> inverted by the prediction).
  real(dp) function residual_norm(c, times) result(norm)
    type(fsi_state), intent(inout)   :: c      !< the coupled system
    type(phase_times), intent(inout) :: times  !< assembly time added
    real(dp), allocatable :: r(:)
    real(dp) :: t0
    character(len=200) :: bad
    allocate (r(c%equation_count()))
    t0 = wall_time()
    call c%assemble(r, bad)
    times%assembly = times%assembly + wall_time() - t0
    norm = huge(1.0_dp)
    if (len_trim(bad) == 0) norm = norm2(r)
  end function residual_norm

  !> The extrapolation of the module header, in place.
  subroutine extrapolate_state(m, c, st, times)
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
  end subroutine extrapolate_state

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
