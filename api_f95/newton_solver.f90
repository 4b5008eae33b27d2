!> Purpose: Newton's method on the assembled fluid system for one time step (or a steady
!> state), the paper's incremental-iterative form (eq. 4): K dU = -R(U), U <- U + dU.
!> Convergence test (stated in docs/theory.md):
!>   ||R_free||_2 <= atol + rtol * ||R_free(U_0)||_2, and, unless the equations are linear
!>   (Stokes), also max|dv| <= utol * max|v| and max|dp| <= utol * max|p| for the last increment.
!> Factorisation reuse (*NEWTON, REUSE=YES, the default): after an iteration whose residual fell
!> below reuse_ratio times the previous one, the next increment is solved with the factors of
!> the last tangent (a chord step: one assembly and one solve, no factorisation); as soon as a
!> chord step reduces the residual by less than that ratio, the tangent is factorised again.
!> This changes the path, never the converged solution (the residual test is exact).
module newton_solver
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  use pakfsi_kinds, only: dp, ik
  use model_types, only: model, eq_stokes
  use mesh_types, only: quad_mesh
  use fluid_dofs, only: dof_map
  use fluid_assembly, only: fluid_system, assemble_fluid
  use linear_solver, only: sparse_solver, solver_factorize, solver_solve
  use run_timers, only: phase_times, wall_time
  use error_handling, only: fatal_error, exit_numerical
  implicit none
  private
  public :: newton_report, newton_solve

  !> Residual reduction per iteration below which the last factorisation is kept.
  real(dp), parameter :: reuse_ratio = 0.05_dp

  !> What one Newton solve did.
  type :: newton_report
     integer :: iterations = 0          !< linear solves
     integer :: factorizations = 0      !< of which with a new factorisation
     real(dp) :: resid0 = 0.0_dp        !< ||R_free|| at the first iterate
     real(dp) :: resid = 0.0_dp         !< ||R_free|| at the last iterate
  end type newton_report

contains

  !> Solve R(u) = 0 for the free dofs of u (prescribed entries of u must be set by the caller).
  subroutine newton_solve(m, q, d, sys, solver, u, uold, dt, t, steady, context, times, rep, &
       bforce)
    type(model), intent(in)            :: m          !< the model
    type(quad_mesh), intent(in)        :: q          !< the mesh
    type(dof_map), intent(in)          :: d          !< the numbering
    type(fluid_system), intent(inout)  :: sys        !< assembled system (work)
    type(sparse_solver), intent(inout) :: solver     !< the linear solver (pattern set)
    real(dp), intent(inout)            :: u(:,:)     !< (3, nnode) state, updated to the solution
    real(dp), intent(in)               :: uold(:,:)  !< (3, nnode) state at the start of the step
    real(dp), intent(in)               :: dt         !< time step [s], 0 = steady
    real(dp), intent(in)               :: t          !< time at the end of the step [s]
    logical, intent(in)                :: steady     !< steady run
    character(len=*), intent(in)       :: context    !< e.g. 'step 12 (t = 0.12 s)', for messages
    type(phase_times), intent(inout)   :: times      !< assembly time accumulated here
    type(newton_report), intent(out)   :: rep        !< iterations and residual norms
    real(dp), intent(in), optional     :: bforce(:,:) !< (2, nnode) nodal body force [N/m^3]
    real(dp), allocatable :: r(:)
    real(dp) :: t0, dvmax, dpmax, resid_prev
    integer :: bad
    logical :: linear, refactor
    character(len=160) :: msg
    allocate (r(d%neq))
    linear = m%fluid%equations == eq_stokes
    dvmax = huge(1.0_dp)
    dpmax = huge(1.0_dp)
    resid_prev = huge(1.0_dp)
    do
       t0 = wall_time()
       call assemble_fluid(m, q, u, uold, dt, t, steady, sys, bad, bforce)
       times%assembly = times%assembly + wall_time() - t0
       if (bad > 0) then
          write (msg, '(a,i0,a)') 'element ', bad, ' has a non-positive Jacobian (inverted or degenerate)'
          call fatal_error('newton_solve', trim(context)//': '//trim(msg), exit_numerical)
       end if
       call gather_free(d, sys%resid, r)
       rep%resid = norm2(r)
       if (rep%iterations == 0) rep%resid0 = rep%resid
       if (.not. ieee_is_finite(rep%resid)) call fatal_error('newton_solve', trim(context)// &
            ': the residual is not finite (diverging Newton iteration)', exit_numerical)
       if (converged(m, rep, linear, dvmax, dpmax, u)) exit
       if (rep%iterations >= m%newton%max_iter) then
          write (msg, '(a,i0,a,es10.3,a,es10.3)') 'Newton did not converge in ', rep%iterations, &
               ' iterations: ||R|| = ', rep%resid, ', ||R_0|| = ', rep%resid0
          call fatal_error('newton_solve', trim(context)//': '//trim(msg), exit_numerical)
       end if
       refactor = .not. (m%newton%reuse .and. rep%factorizations > 0 .and. &
            rep%resid <= reuse_ratio * resid_prev)
       if (refactor) then
          call solver_factorize(solver, sys%vals, context)
          rep%factorizations = rep%factorizations + 1
       end if
       resid_prev = rep%resid
       r = -r
       call solver_solve(solver, r, context)
       call scatter_increment(d, r, u, dvmax, dpmax)
       rep%iterations = rep%iterations + 1
    end do
  end subroutine newton_solve

  !> The convergence test stated in the module header.
  logical function converged(m, rep, linear, dvmax, dpmax, u)
    type(model), intent(in)         :: m       !< the model (tolerances)
    type(newton_report), intent(in) :: rep     !< residual norms so far
    logical, intent(in)             :: linear  !< Stokes: the residual test suffices
    real(dp), intent(in)            :: dvmax, dpmax  !< last increments' max norms
    real(dp), intent(in)            :: u(:,:)  !< current state
    logical :: small_residual
    small_residual = rep%resid <= m%newton%atol + m%newton%rtol * rep%resid0
    if (rep%iterations == 0) then
       converged = rep%resid <= m%newton%atol
    else if (linear) then
       converged = small_residual
    else
       converged = small_residual .and. dvmax <= m%newton%utol * maxval(abs(u(1:2, :))) &
            .and. dpmax <= m%newton%utol * max(maxval(abs(u(3, :))), tiny(1.0_dp))
    end if
  end function converged

  !> r(id) = R(dof) for every free dof.
  subroutine gather_free(d, resid, r)
    type(dof_map), intent(in) :: d           !< the numbering
    real(dp), intent(in)      :: resid(:,:)  !< (3, nnode) nodal residual
    real(dp), intent(out)     :: r(:)        !< (neq) free part
    integer :: node, k
    do node = 1, size(resid, 2)
       do k = 1, size(resid, 1)
          if (d%id(k, node) > 0) r(d%id(k, node)) = resid(k, node)
       end do
    end do
  end subroutine gather_free

  !> u(dof) += du(id) for every free dof; returns the max velocity and pressure increments.
  subroutine scatter_increment(d, du, u, dvmax, dpmax)
    type(dof_map), intent(in) :: d        !< the numbering
    real(dp), intent(in)      :: du(:)    !< (neq) increment
    real(dp), intent(inout)   :: u(:,:)   !< (3, nnode) state
    real(dp), intent(out)     :: dvmax, dpmax  !< max |dv| [m/s], max |dp| [Pa]
    integer :: node, k
    integer(ik) :: i
    dvmax = 0.0_dp
    dpmax = 0.0_dp
    do node = 1, size(u, 2)
       do k = 1, size(u, 1)
          i = d%id(k, node)
          if (i == 0) cycle
          u(k, node) = u(k, node) + du(i)
          if (k == 3) then
             dpmax = max(dpmax, abs(du(i)))
          else
             dvmax = max(dvmax, abs(du(i)))
          end if
       end do
    end do
  end subroutine scatter_increment
end module newton_solver
