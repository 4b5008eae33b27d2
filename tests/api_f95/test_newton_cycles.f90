!> Test: newton_solve's safeguards. It gives up on a Newton iteration that cycles, and only on
!> one that does; it returns a singular tangent as a failure to a caller that retries instead of
!> stopping; its line search brings a far start home and fails where no step reduces |f|.
!> One unknown x, solved through the linear solver like every system (UMFPACK, 1 x 1):
!>   kinked, LINE_SEARCH=NO: f(x) = sqrt(x) for x >= 0, -2 sqrt(-x) for x < 0. Newton maps x
!>     to -x exactly (f/f' = 2x on both branches), so from x = 1 it bounces between 1 and -1
!>     with |f| = 1, 2: a 2-cycle; expected: failure 'Newton is cycling between 2 states' at
!>     iteration 4 (the first at which 2 periods + 1 iterate are known), far below MAX_ITER = 25.
!>   smooth: f(x) = atan(x - 2) from x = 2.5 (inside Newton's basin, |x0 - 2| < 1.39):
!>     expected: converged to x = 2 within 1e-10 (RTOL 1e-10 x the residual scale 1, and
!>     |f| ~ |x - 2| there) in at most 8 iterations, no failure.
!>   flat: f(x) = 1 (tangent 0: the 1 x 1 matrix is singular): expected: failure naming
!>     pk_solver_factorize after 0 iterations and 1 factorisation, no exit; run before `smooth`,
!>     which then shows the same solver handle factorises again.
!>   smooth from x = 4 (outside the basin: the full Newton steps overshoot ever farther,
!>     x - 2 = 2, -3.54, 13.95, ...): LINE_SEARCH=NO expected to fail (whichever safeguard
!>     stops it: the iterates end bouncing between huge +-x, |f| -> pi/2); LINE_SEARCH=YES: the first step halved once
!>     (x = 1.23, |f| = 0.66 < |f(4)| = 1.11), then converged to x = 2 within 1e-10 in at most
!>     8 iterations, no failure.
!>   no_root: f(x) = x^2 + 1 from x = 0.01 (no root; |f| has its minimum 1 at x = 0): the
!>     Newton step -f/f' = -50.005 and its halvings down to 1/16 (x = -3.115, |f| = 10.7) all
!>     raise |f| = 1.0001; expected: failure 'line search failed' after 1 iteration.
!> Reference: the closed-form Newton maps above; tolerances as stated.
!> The test's system: one scalar equation f(x) = 0 of two kinds (see the program's header).
module scalar_equations
  use pakfsi_kinds, only: dp, ik
  use linear_solver, only: sparse_solver, solver_factorize
  use newton_solver, only: nonlinear_system
  implicit none
  private

  integer, parameter, public :: kinked = 1, smooth = 2, no_root = 3, flat = 4

  !> One equation f(x) = 0 of the kind above.
  type, extends(nonlinear_system), public :: scalar_equation
     integer :: kind = kinked
     real(dp) :: x = 0.0_dp      !< the unknown
     real(dp) :: slope = 0.0_dp  !< f'(x) of the last assembly
     real(dp) :: scale = 1.0_dp  !< residual scale S
     logical :: linear = .false. !< neither kind is linear
   contains
     procedure :: equation_count => one_equation
     procedure :: assemble => assemble_scalar
     procedure :: factorize => factorize_scalar
     procedure :: apply_increment => increment_scalar
     procedure :: state_norms => norms_scalar
     procedure :: is_linear => never_linear
     procedure :: residual_scale => unit_scale
  end type scalar_equation

contains

  !> One unknown.
  function one_equation(self) result(n)
    class(scalar_equation), intent(in) :: self  !< the equation
    integer(ik) :: n
    n = size([self%x], kind=ik)
  end function one_equation

  !> r = f(x), slope = f'(x).
  subroutine assemble_scalar(self, r, bad)
    class(scalar_equation), intent(inout) :: self  !< the equation
    real(dp), intent(out)                 :: r(:)  !< (1) residual
    character(len=*), intent(out)         :: bad   !< always ''
    bad = ''
    select case (self%kind)
    case (kinked)
       if (self%x >= 0.0_dp) then
          r(1) = sqrt(self%x)
          self%slope = 0.5_dp / sqrt(self%x)
       else
          r(1) = -2.0_dp * sqrt(-self%x)
          self%slope = 1.0_dp / sqrt(-self%x)
       end if
    case (flat)
       r(1) = 1.0_dp
       self%slope = 0.0_dp
    case (smooth)
       r(1) = atan(self%x - 2.0_dp)
       self%slope = 1.0_dp / (1.0_dp + (self%x - 2.0_dp)**2)
    case default
       r(1) = self%x**2 + 1.0_dp
       self%slope = 2.0_dp * self%x
    end select
  end subroutine assemble_scalar

  !> Factorise the 1 x 1 tangent.
  subroutine factorize_scalar(self, solver, context)
    class(scalar_equation), intent(inout) :: self     !< the equation
    type(sparse_solver), intent(inout)    :: solver   !< the solver (pattern 1 x 1)
    character(len=*), intent(in)          :: context  !< for messages
    call solver_factorize(solver, [self%slope], context)
  end subroutine factorize_scalar

  !> x += du.
  subroutine increment_scalar(self, du, dvmax, dpmax)
    class(scalar_equation), intent(inout) :: self          !< the equation
    real(dp), intent(in)                  :: du(:)         !< (1) increment
    real(dp), intent(out)                 :: dvmax, dpmax  !< |du|, 0
    self%x = self%x + du(1)
    dvmax = abs(du(1))
    dpmax = 0.0_dp
  end subroutine increment_scalar

  !> |x| as the velocity-like norm.
  subroutine norms_scalar(self, vmax, pmax)
    class(scalar_equation), intent(in) :: self        !< the equation
    real(dp), intent(out)              :: vmax, pmax  !< |x|, 0
    vmax = abs(self%x)
    pmax = 0.0_dp
  end subroutine norms_scalar

  !> Nonlinear (linear = .false.).
  logical function never_linear(self)
    class(scalar_equation), intent(in) :: self  !< the equation
    never_linear = self%linear
  end function never_linear

  !> Residual scale S (1).
  real(dp) function unit_scale(self)
    class(scalar_equation), intent(in) :: self  !< the equation
    unit_scale = self%scale
  end function unit_scale
end module scalar_equations

program test_newton_cycles
  use pakfsi_kinds, only: dp, ik
  use model_types, only: newton_spec, solver_umfpack
  use linear_solver, only: sparse_solver, solver_open, solver_set_pattern, solver_close
  use newton_solver, only: newton_solve, newton_report
  use run_timers, only: phase_times
  use api_test_kit, only: check_report, finish_checks
  use scalar_equations, only: scalar_equation, kinked, smooth, no_root, flat
  implicit none
  type(sparse_solver) :: solver
  type(scalar_equation) :: eq
  type(newton_spec) :: tol
  type(newton_report) :: rep
  type(phase_times) :: times
  character(len=200) :: failure
  integer :: nfail

  nfail = 0
  call solver_open(solver, solver_umfpack)
  call solver_set_pattern(solver, 1_ik, [1_ik], [1_ik])
  tol%max_iter = 25

  tol%line_search = .false.
  call expect_failure(kinked, 1.0_dp, 'Newton is cycling between 2 states', 4)
  call expect_failure(flat, 0.0_dp, 'pk_solver_factorize', 0)
  call check_report('flat: |factorisations - 1|', abs(rep%factorizations - 1.0_dp), 0.0_dp, nfail)

  eq%kind = smooth
  eq%x = 2.5_dp
  call newton_solve(eq, solver, tol, 'smooth', times, rep, failure)
  write (*, '(a,i0,a,es10.3)') '  smooth: ', rep%iterations, ' iterations, x - 2 = ', eq%x - 2.0_dp
  call check_report('smooth: failure text length (0 = converged)', real(len_trim(failure), dp), &
       0.0_dp, nfail)
  call check_report('smooth: |x - 2|', abs(eq%x - 2.0_dp), 1.0e-10_dp, nfail)
  call check_report('smooth: iterations (at most 8)', real(rep%iterations, dp), 8.0_dp, nfail)

  eq%x = 4.0_dp
  call newton_solve(eq, solver, tol, 'smooth from 4, no line search', times, rep, failure)
  write (*, '(3a)') '  smooth from 4, LINE_SEARCH=NO: failure: ', trim(failure)
  call check_report('smooth from 4, LINE_SEARCH=NO: fails (0 = yes)', &
       merge(0.0_dp, 1.0_dp, len_trim(failure) > 0), 0.0_dp, nfail)

  tol%line_search = .true.
  eq%x = 4.0_dp
  call newton_solve(eq, solver, tol, 'smooth from 4', times, rep, failure)
  write (*, '(a,i0,a,es10.3)') '  smooth from 4, LINE_SEARCH=YES: ', rep%iterations, &
       ' iterations, x - 2 = ', eq%x - 2.0_dp
  call check_report('smooth from 4: failure text length (0 = converged)', &
       real(len_trim(failure), dp), 0.0_dp, nfail)
  call check_report('smooth from 4: |x - 2|', abs(eq%x - 2.0_dp), 1.0e-10_dp, nfail)
  call check_report('smooth from 4: iterations (at most 8)', real(rep%iterations, dp), 8.0_dp, &
       nfail)

  eq%kind = no_root
  eq%x = 0.01_dp
  call newton_solve(eq, solver, tol, 'no root', times, rep, failure)
  write (*, '(2a)') '  no root: failure: ', trim(failure)
  call check_report('no root: failure text names the line search (0 = yes)', &
       merge(0.0_dp, 1.0_dp, index(failure, 'line search failed') > 0), 0.0_dp, nfail)
  call check_report('no root: |iterations - 1|', abs(rep%iterations - 1.0_dp), 0.0_dp, nfail)

  call solver_close(solver)
  call finish_checks('test_newton_cycles', nfail)
contains
  !> Solve the equation of `kind` from x0 and check that Newton fails with `text` in its
  !> failure after `iterations` iterations (rep then holds its report).
  subroutine expect_failure(kind, x0, text, iterations)
    integer, intent(in)          :: kind        !< kinked or flat
    real(dp), intent(in)         :: x0          !< the start [-]
    character(len=*), intent(in) :: text        !< expected in the failure text
    integer, intent(in)          :: iterations  !< expected Newton iterations [-]
    character(len=16) :: name
    name = merge('kinked', 'flat  ', kind == kinked)
    eq%kind = kind
    eq%x = x0
    call newton_solve(eq, solver, tol, trim(name), times, rep, failure)
    write (*, '(2a)') '  failure: ', trim(failure)
    call check_report(trim(name)//': failure text names '//text//' (0 = yes)', &
         merge(0.0_dp, 1.0_dp, index(failure, text) > 0), 0.0_dp, nfail)
    call check_report(trim(name)//': |iterations - expected|', &
         abs(real(rep%iterations - iterations, dp)), 0.0_dp, nfail)
  end subroutine expect_failure
end program test_newton_cycles
