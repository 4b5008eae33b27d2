!> Purpose: Newton's method for one time step (or a steady state) of any assembled system, the
!> paper's incremental-iterative form (eq. 4): K dU = -R(U), U <- U + dU. The system (fluid,
!> solid, or both coupled) is an extension of `nonlinear_system` that assembles itself.
!> Backtracking: when the assembly fails after an increment (an element inverted by a too long
!> Newton step), the increment is halved, at most max_backtracks times, before the step fails.
!> Line search (*NEWTON, LINE_SEARCH=YES; default NO): a Newton step with a fresh tangent that
!> does not reduce the residual norm enough, ||R(U + l dU)|| > (1 - armijo l) ||R(U)||, is
!> halved (l = 1/2, 1/4, ...) at most max_backtracks times; if none of them reduces it, the solve
!> fails (the caller halves the time step). It is skipped where the residual test is already
!> met (only the increment test is pending: ||R|| then sits near round-off and need not fall),
!> from a residual at its round-off floor (below floor_rtol times its scale, where the
!> stagnation rules below decide), and after chord steps (their direction need not descend; a chord step that does not reduce
!> the residual enough is followed by a new factorisation anyway).
!> Convergence test (stated in docs/theory.md):
!>   ||R_free||_2 <= atol + rtol * max(||R_free(U_0)||_2, S), and, unless the equations are linear
!>   (Stokes), also max|dv| <= utol * max|v| for the last increment (v: the velocity-like
!>   unknowns; pressure-like increments are reported but not tested). S is the system's residual
!>   scale, the 2-norm of the sums of absolute element contributions: round-off in R is a
!>   multiple of eps * S, so the test stays reachable when the load is small against the
!>   internal forces (a stiff beam under its own weight). At round-off (||R|| <= 100 eps S) the
!>   increment test is waived: a state at rest has no meaningful relative increment. Conversely,
!>   an increment below UTOL that no longer halves the residual means the residual is at its
!>   round-off floor (the state was exact already): converged too.
!> Factorisation reuse (*NEWTON, REUSE=YES, the default): after an iteration whose residual fell
!> below reuse_ratio times the previous one, the next increment is solved with the factors of
!> the last tangent (a chord step: one assembly and one solve, no factorisation); as soon as a
!> chord step reduces the residual by less than that ratio, the tangent is factorised again.
!> This changes the path, never the converged solution (the residual test is exact).
!> Cycles: when the residual norms of the last 2p + 1 iterates repeat with period p = 2 or 3
!> (to cycle_rtol), Newton is bouncing between p states (a kink of the residual between them:
!> docs/theory.md 4.1) and will not converge; the solve fails at once, so that the caller can
!> retry a smaller step, instead of running to the iteration limit.
module newton_solver
  use, intrinsic :: ieee_arithmetic, only: ieee_is_finite
  use pakfsi_kinds, only: dp, ik
  use model_types, only: newton_spec
  use linear_solver, only: sparse_solver, solver_solve, solver_defer_numerical, &
       solver_numerical_failure
  use run_timers, only: phase_times, wall_time
  use error_handling, only: fatal_error, exit_numerical
  implicit none
  private
  public :: newton_report, newton_solve, nonlinear_system

  !> A residual below roundoff_factor * eps * S is at round-off: no increment can improve the
  !> state, so the increment test is waived (e.g. a state that does not move, v = 0).
  real(dp), parameter :: roundoff_factor = 100.0_dp
  !> A Newton step that leaves the residual above stagnation_ratio times its value before, with an
  !> increment below UTOL, has reached the round-off floor of the discrete equations (e.g. a
  !> state that is already exact): converged.
  real(dp), parameter :: stagnation_ratio = 0.5_dp
  !> Two stagnating steps in a row end the iteration when the residual is below floor_rtol times
  !> its scale (the round-off floor; see newton_solve).
  real(dp), parameter :: floor_rtol = 1.0e-6_dp
  !> Two residual norms this close (relative) count as the same state of a cycle.
  real(dp), parameter :: cycle_rtol = 1.0e-3_dp
  !> Longest cycle looked for; the residual history kept is 2 * max_period + 1 long.
  integer, parameter :: max_period = 3
  !> Residual reduction per iteration below which the last factorisation is kept.
  real(dp), parameter :: reuse_ratio = 0.05_dp
  !> An increment after which the assembly fails (an inverted element) is halved, at most this
  !> many times, before the step counts as failed.
  integer, parameter :: max_backtracks = 4
  !> Sufficient decrease of the line search: ||R|| must fall by armijo * l of itself [-].
  real(dp), parameter :: armijo = 1.0e-4_dp

  !> What one Newton solve did.
  type :: newton_report
     integer :: iterations = 0          !< linear solves
     integer :: factorizations = 0      !< of which with a new factorisation
     real(dp) :: resid0 = 0.0_dp        !< ||R_free|| at the first iterate
     real(dp) :: resid = 0.0_dp         !< ||R_free|| at the last iterate
  end type newton_report

  !> A system Newton can solve: it assembles its residual and tangent at its current state,
  !> factorises the tangent and takes increments.
  type, abstract :: nonlinear_system
   contains
     procedure(equation_count_iface), deferred :: equation_count
     procedure(assemble_iface), deferred :: assemble
     procedure(factorize_iface), deferred :: factorize
     procedure(increment_iface), deferred :: apply_increment
     procedure(norms_iface), deferred :: state_norms
     procedure(linear_iface), deferred :: is_linear
     procedure(scale_iface), deferred :: residual_scale
  end type nonlinear_system

  abstract interface
     !> Number of free equations.
     function equation_count_iface(self) result(n)
       import :: nonlinear_system, ik
       class(nonlinear_system), intent(in) :: self
       integer(ik) :: n
     end function equation_count_iface
     !> Assemble at the current state: r(neq) the free residual; bad /= '' names a failure
     !> (e.g. an inverted element), which is fatal.
     subroutine assemble_iface(self, r, bad)
       import :: nonlinear_system, dp
       class(nonlinear_system), intent(inout) :: self
       real(dp), intent(out) :: r(:)
       character(len=*), intent(out) :: bad
     end subroutine assemble_iface
     !> Factorise the tangent of the last assembly.
     subroutine factorize_iface(self, solver, context)
       import :: nonlinear_system, sparse_solver
       class(nonlinear_system), intent(inout) :: self
       type(sparse_solver), intent(inout) :: solver
       character(len=*), intent(in) :: context
     end subroutine factorize_iface
     !> State += du; returns the max velocity-like and pressure-like increments.
     subroutine increment_iface(self, du, dvmax, dpmax)
       import :: nonlinear_system, dp
       class(nonlinear_system), intent(inout) :: self
       real(dp), intent(in) :: du(:)
       real(dp), intent(out) :: dvmax, dpmax
     end subroutine increment_iface
     !> Max |velocity-like| and |pressure-like| values of the state.
     subroutine norms_iface(self, vmax, pmax)
       import :: nonlinear_system, dp
       class(nonlinear_system), intent(in) :: self
       real(dp), intent(out) :: vmax, pmax
     end subroutine norms_iface
     !> The residual scale S of the last assembly (see the module header).
     real(dp) function scale_iface(self)
       import :: nonlinear_system, dp
       class(nonlinear_system), intent(in) :: self
     end function scale_iface
     !> True when the residual is linear in the state (one solve suffices).
     logical function linear_iface(self)
       import :: nonlinear_system
       class(nonlinear_system), intent(in) :: self
     end function linear_iface
  end interface

contains

  !> Solve R(state) = 0 for the free unknowns of `sys` (prescribed values set by the caller).
  !> A numerical failure (inverted element, non-finite residual, no convergence, a singular
  !> tangent) is fatal (exit 3), unless `failure` is present: then its text is returned there
  !> (blank on success) and the caller may retry, e.g. with a smaller time step.
  subroutine newton_solve(sys, solver, tol, context, times, rep, failure)
    class(nonlinear_system), intent(inout) :: sys      !< the system, state updated to the solution
    type(sparse_solver), intent(inout)     :: solver   !< linear solver (pattern set)
    type(newton_spec), intent(in)          :: tol      !< tolerances, iteration limit, reuse
    character(len=*), intent(in)           :: context  !< e.g. 'step 12 (t = 0.12 s)', for messages
    type(phase_times), intent(inout)       :: times    !< assembly time accumulated here
    type(newton_report), intent(out)       :: rep      !< iterations and residual norms
    character(len=*), intent(out), optional :: failure !< why it failed ('' = converged)
    real(dp), allocatable :: r(:), du(:)
    real(dp) :: t0, dvmax, dpmax, resid_prev
    real(dp) :: history(2 * max_period + 1)
    integer :: stagnations, backtracks, period
    logical :: fresh_tangent
    character(len=200) :: bad
    character(len=160) :: msg
    allocate (r(sys%equation_count()))
    if (present(failure)) failure = ''
    call solver_defer_numerical(solver, present(failure))
    dvmax = huge(1.0_dp)
    dpmax = huge(1.0_dp)
    resid_prev = huge(1.0_dp)
    stagnations = 0
    backtracks = 0
    fresh_tangent = .false.
    history = -1.0_dp
    do
       t0 = wall_time()
       call sys%assemble(r, bad)
       times%assembly = times%assembly + wall_time() - t0
       if (len_trim(bad) > 0) then
          if (rep%iterations > 0 .and. backtracks < max_backtracks) then
             ! The full Newton step went too far (e.g. it inverted an element): go back half of it.
             call halve_increment()
             cycle
          end if
          call give_up(trim(bad))
          return
       end if
       rep%resid = norm2(r)
       if (rep%iterations == 0) rep%resid0 = rep%resid
       if (.not. ieee_is_finite(rep%resid) .and. rep%iterations == 0) then
          call give_up('the residual is not finite (diverging Newton iteration)')
          return
       end if
       if (converged(sys, tol, rep, dvmax, resid_prev)) exit
       if (tol%line_search .and. fresh_tangent .and. .not. sufficient_decrease()) then
          if (backtracks < max_backtracks) then
             call halve_increment()
             cycle
          end if
          write (msg, '(a,i0,a,es10.3,a,es10.3)') 'line search failed: no decrease of ||R|| in ', &
               max_backtracks, ' halvings of the Newton step: ||R|| = ', rep%resid, &
               ', before ', resid_prev
          call give_up(trim(msg))
          return
       end if
       if (.not. ieee_is_finite(rep%resid)) then
          call give_up('the residual is not finite (diverging Newton iteration)')
          return
       end if
       backtracks = 0
       if (rep%iterations > 0 .and. rep%resid > stagnation_ratio * resid_prev) then
          stagnations = stagnations + 1
       else
          stagnations = 0
       end if
       if (stagnations >= 2 .and. rep%resid <= floor_rtol * max(rep%resid0, sys%residual_scale())) then
          ! Two Newton steps in a row did not reduce a residual that is already 1e-6 of its
          ! scale: it sits at the round-off floor of the discrete equations (e.g. a stiff,
          ! incompressible solid at rest, whose velocities are ~0 so no relative increment test
          ! can pass); further iterations cannot improve the state.
          exit
       end if
       if (rep%iterations >= tol%max_iter) then
          write (msg, '(a,i0,a,es10.3,a,es10.3)') 'Newton did not converge in ', rep%iterations, &
               ' iterations: ||R|| = ', rep%resid, ', ||R_0|| = ', rep%resid0
          call give_up(trim(msg))
          return
       end if
       history = [history(2:), rep%resid]
       period = cycle_period(history)
       if (period > 0) then
          write (msg, '(a,i0,a,i0,a,es10.3,a,es10.3)') 'Newton is cycling between ', period, &
               ' states (iteration ', rep%iterations, '): ||R|| = ', rep%resid, ', ||R_0|| = ', &
               rep%resid0
          call give_up(trim(msg))
          return
       end if
       fresh_tangent = .not. (tol%reuse .and. rep%factorizations > 0 .and. &
            rep%resid <= reuse_ratio * resid_prev)
       if (fresh_tangent) then
          call sys%factorize(solver, context)
          rep%factorizations = rep%factorizations + 1
          if (len(solver_numerical_failure(solver)) > 0) then
             call give_up(solver_numerical_failure(solver))
             return
          end if
       end if
       resid_prev = rep%resid
       r = -r
       call solver_solve(solver, r, context)
       du = r
       call sys%apply_increment(du, dvmax, dpmax)
       rep%iterations = rep%iterations + 1
    end do
    call solver_defer_numerical(solver, .false.)
  contains
    !> Go back half of the last increment (du halved; the state at U + du / 2).
    subroutine halve_increment()
      backtracks = backtracks + 1
      du = 0.5_dp * du
      call sys%apply_increment(-du, dvmax, dpmax)
      dvmax = huge(1.0_dp)
    end subroutine halve_increment

    !> The line search's test at the iterate U + l dU (l = 1 / 2**backtracks): the residual fell
    !> by the Armijo fraction, or it already meets the residual test, or the step started at the
    !> round-off floor (||R|| <= floor_rtol x its scale; see the module header). A non-finite
    !> residual is no decrease.
    logical function sufficient_decrease()
      real(dp) :: lambda, scale
      lambda = 0.5_dp**backtracks
      scale = max(rep%resid0, sys%residual_scale())
      sufficient_decrease = rep%resid <= (1.0_dp - armijo * lambda) * resid_prev .or. &
           rep%resid <= tol%atol + tol%rtol * scale .or. resid_prev <= floor_rtol * scale
      if (.not. ieee_is_finite(rep%resid)) sufficient_decrease = .false.
    end function sufficient_decrease

    !> Report a failure: to the caller when it asked, else fatally.
    subroutine give_up(why)
      character(len=*), intent(in) :: why  !< the cause
      call solver_defer_numerical(solver, .false.)
      if (present(failure)) then
         failure = why
      else
         call fatal_error('newton_solve', trim(context)//': '//why, exit_numerical)
      end if
    end subroutine give_up
  end subroutine newton_solve

  !> Period p (2 .. max_period) with which the residual norms of the last 2p + 1 iterates
  !> repeat, h(k) ~ h(k - p) for the last p + 1 of them; 0 if none. history: oldest first,
  !> -1 where not yet filled.
  pure integer function cycle_period(history) result(period)
    real(dp), intent(in) :: history(:)  !< residual norms of the last iterates, newest last
    integer :: p, n, k
    logical :: repeats
    n = size(history)
    period = 0
    do p = 2, (n - 1) / 2
       if (history(n - 2 * p) < 0.0_dp) cycle
       repeats = .true.
       do k = n - p, n
          repeats = repeats .and. abs(history(k) - history(k - p)) <= cycle_rtol * history(k)
       end do
       if (repeats) then
          period = p
          return
       end if
    end do
  end function cycle_period

  !> The convergence test stated in the module header.
  logical function converged(sys, tol, rep, dvmax, resid_before)
    class(nonlinear_system), intent(in) :: sys           !< the system
    type(newton_spec), intent(in)       :: tol           !< tolerances
    type(newton_report), intent(in)     :: rep           !< residual norms so far
    real(dp), intent(in)                :: dvmax         !< last increment's max velocity-like norm
    real(dp), intent(in)                :: resid_before  !< residual before the last increment
    real(dp) :: vmax, pmax
    logical :: small_residual, small_increment, stagnated
    small_residual = rep%resid <= tol%atol + tol%rtol * max(rep%resid0, sys%residual_scale())
    if (rep%iterations == 0) then
       converged = rep%resid <= tol%atol
    else if (sys%is_linear()) then
       converged = small_residual
    else
       call sys%state_norms(vmax, pmax)
       ! Pressure-like increments are not tested: where the pressure is ~0 (a uniform flow)
       ! no relative test on it is meaningful, and the residual test already covers the
       ! momentum and continuity balance the pressure enters.
       small_increment = dvmax <= tol%utol * vmax
       stagnated = rep%resid > stagnation_ratio * resid_before
       converged = (small_residual .and. (small_increment .or. &
            rep%resid <= roundoff_factor * epsilon(1.0_dp) * sys%residual_scale())) .or. &
            (stagnated .and. small_increment)
    end if
  end function converged
end module newton_solver
