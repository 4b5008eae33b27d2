!> Purpose: the solver handle as the Fortran side uses it: create, set the pattern once per mesh
!> (a block_pattern, direct CSR or the COO reference route; or COO triplets), factorise and
!> solve, with every return code checked (a failure is fatal and names the call; a singular
!> factorisation may instead be kept in the handle for a caller that retries, e.g. Newton).
module linear_solver
  use, intrinsic :: iso_c_binding, only: c_ptr, c_int32_t, c_associated, c_null_ptr
  use pakfsi_kinds, only: dp, ik
  use model_types, only: solver_mumps, solver_umfpack
  use block_pattern, only: sparse_pattern
  use c_bridge, only: PK_SOLVER_MUMPS, PK_SOLVER_UMFPACK, PK_OK, PK_ERR_NUMERICAL, &
       pk_solver_stats_t, pk_solver_new, pk_solver_set_pattern, pk_solver_set_csr, pk_solver_set_values, &
       pk_solver_factorize, pk_solver_solve, pk_solver_get_stats, pk_solver_free, pk_error_text
  use error_handling, only: fatal_error, exit_internal, exit_numerical
  implicit none
  private
  public :: sparse_solver, solver_open, solver_set_pattern, solver_factorize, solver_solve, &
       solver_stats, solver_close, solver_defer_numerical, solver_numerical_failure

  !> The pattern of the system: a block_pattern (CSR or COO route), or bare COO triplets.
  interface solver_set_pattern
     module procedure solver_set_block_pattern, solver_set_coo_pattern
  end interface solver_set_pattern

  type, public :: sparse_solver
     type(c_ptr) :: h = c_null_ptr
     integer :: kind = solver_mumps
     integer(ik) :: n = 0
     logical :: defer_numerical = .false.  !< keep a numerical failure of the factorisation
                                           !< in `numerical` instead of stopping (exit 3)
     character(len=400) :: numerical = ''  !< that failure ('' = none since the last factorise)
  end type sparse_solver

contains

  !> Create a solver of the model's kind (solver_mumps or solver_umfpack).
  subroutine solver_open(s, kind)
    type(sparse_solver), intent(out) :: s     !< the handle
    integer, intent(in)              :: kind  !< solver_mumps or solver_umfpack
    integer(c_int32_t) :: ckind
    s%kind = kind
    ckind = PK_SOLVER_MUMPS
    if (kind == solver_umfpack) ckind = PK_SOLVER_UMFPACK
    call check(pk_solver_new(ckind, 0_c_int32_t, s%h), 'pk_solver_new')
  end subroutine solver_open

  !> Hand a built block pattern to the solver: CSR as it is, the COO route as triplets. The
  !> analysis is kept when the resulting CSR structure equals the previous one (the C layer
  !> compares n, row pointers and columns in full).
  subroutine solver_set_block_pattern(s, p)
    type(sparse_solver), intent(inout) :: s  !< the handle
    type(sparse_pattern), intent(in)   :: p  !< the built pattern
    if (p%coo) then
       call solver_set_coo_pattern(s, p%n, p%row, p%col)
    else
       s%n = p%n
       call check(pk_solver_set_csr(s%h, p%n, p%nnz, p%row_ptr, p%col), 'pk_solver_set_csr')
    end if
  end subroutine solver_set_block_pattern

  !> Hand the COO pattern (1-based, duplicates summed) of an n x n system to the solver.
  subroutine solver_set_coo_pattern(s, n, irow, jcol)
    type(sparse_solver), intent(inout) :: s        !< the handle
    integer(ik), intent(in)            :: n        !< number of equations
    integer(ik), intent(in)            :: irow(:)  !< rows of the COO entries
    integer(ik), intent(in)            :: jcol(:)  !< columns of the COO entries
    s%n = n
    call check(pk_solver_set_pattern(s%h, n, int(size(irow), ik), irow, jcol), 'pk_solver_set_pattern')
  end subroutine solver_set_coo_pattern

  !> Set the values (in the order of the pattern) and factorise; analysis is redone only if the
  !> pattern changed. A numerical failure (singular matrix) is fatal (exit 3), or, after
  !> solver_defer_numerical(s, .true.), kept in the handle (solver_numerical_failure).
  subroutine solver_factorize(s, vals, context)
    type(sparse_solver), intent(inout) :: s        !< the handle
    real(dp), intent(in)               :: vals(:)  !< values, one per slot of the pattern
    character(len=*), intent(in)       :: context  !< where in the run, for messages
    integer :: rc
    s%numerical = ''
    call check(pk_solver_set_values(s%h, vals), 'pk_solver_set_values', context)
    rc = pk_solver_factorize(s%h)
    if (rc == PK_ERR_NUMERICAL .and. s%defer_numerical) then
       s%numerical = 'the linear solver failed: '//pk_error_text()
       return
    end if
    call check(rc, 'pk_solver_factorize', context)
  end subroutine solver_factorize

  !> Whether a numerical failure of the factorisation stops the run (defer = .false., the
  !> default) or is kept in the handle for the caller (defer = .true.).
  subroutine solver_defer_numerical(s, defer)
    type(sparse_solver), intent(inout) :: s      !< the handle
    logical, intent(in)                :: defer  !< keep the failure instead of stopping
    s%defer_numerical = defer
    s%numerical = ''
  end subroutine solver_defer_numerical

  !> The numerical failure of the last factorisation ('' = none; only kept when deferred).
  function solver_numerical_failure(s) result(why)
    type(sparse_solver), intent(in) :: s  !< the handle
    character(len=:), allocatable :: why
    why = trim(s%numerical)
  end function solver_numerical_failure

  !> Solve with the last factorisation: x holds b on entry and the solution on return.
  subroutine solver_solve(s, x, context)
    type(sparse_solver), intent(inout) :: s        !< the handle
    real(dp), intent(inout)            :: x(:)     !< right-hand side in, solution out
    character(len=*), intent(in)       :: context  !< where in the run, for messages
    call check(pk_solver_solve(s%h, x), 'pk_solver_solve', context)
  end subroutine solver_solve

  !> Timings and sizes accumulated by the handle.
  function solver_stats(s) result(st)
    type(sparse_solver), intent(in) :: s   !< the handle
    type(pk_solver_stats_t) :: st
    call check(pk_solver_get_stats(s%h, st), 'pk_solver_get_stats')
  end function solver_stats

  !> Release the handle.
  subroutine solver_close(s)
    type(sparse_solver), intent(inout) :: s  !< the handle
    if (c_associated(s%h)) call pk_solver_free(s%h)
    s%h = c_null_ptr
  end subroutine solver_close

  !> Turn a non-zero return code into a fatal error naming the call and the C layer's text.
  subroutine check(rc, call_name, context)
    integer, intent(in)                    :: rc         !< return code of the C call
    character(len=*), intent(in)           :: call_name  !< the C function called
    character(len=*), intent(in), optional :: context    !< where in the run
    character(len=:), allocatable :: where
    if (rc == PK_OK) return
    where = ''
    if (present(context)) where = trim(context)//': '
    call fatal_error('linear_solver', where//call_name//': '//pk_error_text(), &
         merge(exit_numerical, exit_internal, rc == PK_ERR_NUMERICAL))
  end subroutine check
end module linear_solver
