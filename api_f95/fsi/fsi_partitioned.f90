!> Purpose: the partitioned variant of an FSI step (*COUPLING, TYPE=PARTITIONED; explicit
!> Dirichlet-Neumann, for the stability study only): the fluid with the interface velocity
!> prescribed from the solid at the step's start, then the solid under the fluid forces of that
!> solution. Unstable when the added mass is large (rho_s / rho_f ~ 1).
module fsi_partitioned
  use pakfsi_kinds, only: dp
  use model_types, only: model
  use fsi_problem, only: fsi_state
  use fsi_step_types, only: fsi_step_state
  use fsi_fluid_step, only: start_fluid_on_step_mesh, set_interface_velocity
  use linear_solver, only: sparse_solver, solver_set_pattern
  use newton_solver, only: newton_report, newton_solve
  use run_timers, only: phase_times, wall_time
  implicit none
  private
  public :: partitioned_step

contains

  !> One loosely coupled step on the step's mesh st%q; st%rep: the iterations of both solves.
  subroutine partitioned_step(m, m_walls, c, st, solver, solver_s, context, times)
    type(model), intent(in)             :: m         !< the model
    type(model), intent(in)             :: m_walls   !< the model with the interfaces as walls
    type(fsi_state), intent(inout)      :: c         !< fluid and solid states
    type(fsi_step_state), intent(inout) :: st        !< the step (mesh, old fields, clock); rep set
    type(sparse_solver), intent(inout)  :: solver    !< fluid solver
    type(sparse_solver), intent(inout)  :: solver_s  !< solid solver
    character(len=*), intent(in)        :: context   !< the step, for messages
    type(phase_times), intent(inout)    :: times     !< timers
    type(newton_report) :: rep_s
    real(dp) :: t0
    t0 = wall_time()
    call start_fluid_on_step_mesh(m, m_walls, c, st, times)
    call set_interface_velocity(c, st%map)
    times%numbering = times%numbering + wall_time() - t0
    call solver_set_pattern(solver, c%f%sys%pat)
    call newton_solve(c%f, solver, m%newton, context//' (fluid)', times, st%rep)
    call load_solids_with_fluid_forces(c, st)
    call newton_solve(c%s, solver_s, m%newton, context//' (solid)', times, rep_s)
    st%rep%iterations = st%rep%iterations + rep_s%iterations
    c%neq = c%f%d%neq + c%s%neq
  end subroutine partitioned_step

  !> The external force on each solid contour node = minus the fluid residual at its fluid node.
  subroutine load_solids_with_fluid_forces(c, st)
    type(fsi_state), intent(inout)   :: c   !< the coupled system (solid f_ext set)
    type(fsi_step_state), intent(in) :: st  !< the step (interface map)
    integer :: b, k
    do b = 1, size(c%s%bodies)
       c%s%bodies(b)%f_ext = 0.0_dp
       do k = 1, st%map%ncontour(b)
          if (st%map%fluid_node(k, b) == 0) cycle
          c%s%bodies(b)%f_ext(:, c%s%bodies(b)%mesh%contour(k)) = &
               -c%f%sys%resid(1:2, st%map%fluid_node(k, b))
       end do
    end do
  end subroutine load_solids_with_fluid_forces
end module fsi_partitioned
