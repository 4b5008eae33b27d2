!> Purpose: the one place where Fortran meets C. Every function of cpp_assembly/pakfsi_c.h is
!> declared here once with bind(C) and iso_c_binding kinds; the integer width of equation
!> numbers and nonzero counts is `ik` from pakfsi_kinds (the same PK_INDEX_BITS switch sizes
!> pk_idx in C). Indices passed to pk_solver_set_pattern / pk_solver_set_csr are 1-based; C
!> converts them once.
!>
!> Typical use (rank 0 runs the program, ranks > 0 serve MUMPS):
!>   rc = pk_parallel_init(rank, nprocs)
!>   if (rank > 0) then; rc = pk_worker_loop(); call pk_parallel_finalize(); return; end if
!>   rc = pk_solver_new(PK_SOLVER_MUMPS, 0_c_int32_t, h)
!>   rc = pk_solver_set_csr(h, n, nnz, row_ptr, col)       ! once per mesh (or COO triplets:
!>                                                         !  pk_solver_set_pattern)
!>   rc = pk_solver_set_values(h, vals)                    ! every Newton iteration
!>   rc = pk_solver_factorize(h); rc = pk_solver_solve(h, rhs_x)
!>   if (rc /= PK_OK) call fatal_error('newton', pk_error_text(), rc)
!>   call pk_solver_free(h); call pk_parallel_finalize()
module c_bridge
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_double, c_char, &
                                         c_ptr, c_null_ptr, c_null_char
  use pakfsi_kinds, only: ik
  implicit none
  private

  public :: c_ptr, c_null_ptr
  public :: PK_SOLVER_MUMPS, PK_SOLVER_UMFPACK
  public :: PK_ORDER_METIS, PK_ORDER_AMD, PK_ORDER_PORD, PK_ORDER_OTHER
  public :: PK_OK, PK_ERR_INTERNAL, PK_ERR_INPUT, PK_ERR_NUMERICAL
  public :: pk_solver_stats_t
  public :: pk_parallel_init, pk_parallel_finalize, pk_abort, pk_worker_loop
  public :: pk_solver_new, pk_solver_set_pattern, pk_solver_set_csr, pk_solver_set_values
  public :: pk_solver_factorize, pk_solver_solve, pk_solver_matvec, pk_solver_get_stats
  public :: pk_solver_get_csr, pk_solver_free
  public :: pk_solver_set_workspace_percent, pk_solver_workspace_percent, pk_solver_stats_size
  public :: pk_last_error, pk_peak_memory
  public :: pk_error_text

  !> Solver kinds (pakfsi_c.h: PK_SOLVER_*).
  integer(c_int32_t), parameter :: PK_SOLVER_MUMPS   = 1_c_int32_t !< MUMPS, MPI, METIS ordering
  integer(c_int32_t), parameter :: PK_SOLVER_UMFPACK = 2_c_int32_t !< UMFPACK, rank 0 alone

  !> Orderings reported in pk_solver_stats_t%ordering (pakfsi_c.h: PK_ORDER_*).
  integer(c_int32_t), parameter :: PK_ORDER_METIS = 1_c_int32_t !< METIS nested dissection
  integer(c_int32_t), parameter :: PK_ORDER_AMD   = 2_c_int32_t !< AMD / COLAMD family
  integer(c_int32_t), parameter :: PK_ORDER_PORD  = 3_c_int32_t !< PORD (MUMPS fallback)
  integer(c_int32_t), parameter :: PK_ORDER_OTHER = 9_c_int32_t !< anything else

  !> Return codes (pakfsi_c.h: PK_OK, PK_ERR_*); the same numbers as the exit codes of
  !> error_handling (1 internal, 2 bad input, 3 numerical).
  integer(c_int), parameter :: PK_OK            = 0 !< success
  integer(c_int), parameter :: PK_ERR_INTERNAL  = 1 !< internal or environment failure
  integer(c_int), parameter :: PK_ERR_INPUT     = 2 !< bad input or call out of order
  integer(c_int), parameter :: PK_ERR_NUMERICAL = 3 !< singular matrix, workspace exhausted

  !> Length of the buffer that receives pk_last_error's text (C keeps at most 511 characters).
  integer(c_int32_t), parameter :: error_text_capacity = 1024_c_int32_t

  !> Mirror of the C struct pk_solver_stats: timings (s, wall clock) and sizes (bytes) of one
  !> solver handle, accumulated since pk_solver_new. Field order and kinds must match C.
  type, bind(C) :: pk_solver_stats_t
    real(c_double)     :: t_pattern   !< pattern (COO or CSR) -> CSR structure, compare, s
    real(c_double)     :: t_values    !< values summed (COO) or copied (CSR) into CSR, s
    real(c_double)     :: t_ordering  !< METIS nested dissection, s
    real(c_double)     :: t_analysis  !< symbolic analysis, s
    real(c_double)     :: t_factor    !< numeric factorisation, s
    real(c_double)     :: t_solve     !< forward/backward substitution, s
    integer(c_int32_t) :: n_analysis  !< number of analyses
    integer(c_int32_t) :: n_factor    !< number of factorisations
    integer(c_int32_t) :: n_solve     !< number of solves
    integer(c_int32_t) :: n_pattern_kept !< patterns set equal to the previous one (analysis kept)
    integer(c_int32_t) :: ordering    !< PK_ORDER_* actually used
    integer(c_int64_t) :: n           !< order of the matrix
    integer(c_int64_t) :: nnz         !< nonzeros of the CSR matrix (duplicates summed)
    integer(c_int64_t) :: nnz_factors !< entries in the factors
    integer(c_int64_t) :: mem_factor  !< memory of the factorisation, bytes
    integer(c_int32_t) :: nprocs      !< MPI ranks taking part
  end type pk_solver_stats_t

  interface
    !> MPI_Init (also for a singleton run without mpirun); returns 0.
    function pk_parallel_init(rank, size) bind(C, name='pk_parallel_init') result(rc)
      import :: c_int, c_int32_t
      integer(c_int32_t), intent(out) :: rank !< this process's rank in MPI_COMM_WORLD
      integer(c_int32_t), intent(out) :: size !< number of ranks
      integer(c_int) :: rc
    end function pk_parallel_init

    !> Rank 0: tell the workers to leave pk_worker_loop, then MPI_Finalize; others: MPI_Finalize.
    subroutine pk_parallel_finalize() bind(C, name='pk_parallel_finalize')
    end subroutine pk_parallel_finalize

    !> Flush stdio and end every rank with exit code `code` (MPI_Abort when size > 1).
    subroutine pk_abort(code) bind(C, name='pk_abort')
      import :: c_int32_t
      integer(c_int32_t), value, intent(in) :: code !< exit code (1 internal, 2 input, 3 numerical)
    end subroutine pk_abort

    !> Ranks > 0: serve rank 0's solver commands until pk_parallel_finalize; returns 0.
    function pk_worker_loop() bind(C, name='pk_worker_loop') result(rc)
      import :: c_int
      integer(c_int) :: rc
    end function pk_worker_loop

    !> Create a solver handle of `kind` (PK_SOLVER_MUMPS / PK_SOLVER_UMFPACK).
    function pk_solver_new(kind, verbosity, h) bind(C, name='pk_solver_new') result(rc)
      import :: c_int, c_int32_t, c_ptr
      integer(c_int32_t), value, intent(in) :: kind      !< PK_SOLVER_*
      integer(c_int32_t), value, intent(in) :: verbosity !< 0 silent, > 0 solver prints
      type(c_ptr), intent(out)              :: h         !< new handle
      integer(c_int) :: rc
    end function pk_solver_new

    !> Set the sparsity pattern from COO triplets (1-based, duplicates summed).
    function pk_solver_set_pattern(h, n, nnz, irow, jcol) bind(C, name='pk_solver_set_pattern') &
        result(rc)
      import :: c_int, c_ptr, ik
      type(c_ptr), value, intent(in)   :: h          !< solver handle
      integer(ik), value, intent(in)   :: n          !< order of the matrix (equations)
      integer(ik), value, intent(in)   :: nnz        !< number of COO triplets
      integer(ik), intent(in)          :: irow(*)    !< (nnz) row of each triplet, 1..n
      integer(ik), intent(in)          :: jcol(*)    !< (nnz) column of each triplet, 1..n
      integer(c_int) :: rc
    end function pk_solver_set_pattern

    !> Set the sparsity pattern as CSR (1-based, sorted unique columns per row).
    function pk_solver_set_csr(h, n, nnz, row_ptr, col) bind(C, name='pk_solver_set_csr') &
        result(rc)
      import :: c_int, c_ptr, ik
      type(c_ptr), value, intent(in)   :: h          !< solver handle
      integer(ik), value, intent(in)   :: n          !< order of the matrix (equations)
      integer(ik), value, intent(in)   :: nnz        !< number of entries
      integer(ik), intent(in)          :: row_ptr(*) !< (n+1) first entry of each row, 1-based
      integer(ik), intent(in)          :: col(*)     !< (nnz) column of each entry, 1..n
      integer(c_int) :: rc
    end function pk_solver_set_csr

    !> Set the matrix values, in the order of the pattern (COO triplets or CSR entries).
    function pk_solver_set_values(h, vals) bind(C, name='pk_solver_set_values') result(rc)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value, intent(in) :: h       !< solver handle
      real(c_double), intent(in)     :: vals(*) !< (nnz) value of each triplet or entry (units of A)
      integer(c_int) :: rc
    end function pk_solver_set_values

    !> Analysis (when the pattern changed) and numeric factorisation.
    function pk_solver_factorize(h) bind(C, name='pk_solver_factorize') result(rc)
      import :: c_int, c_ptr
      type(c_ptr), value, intent(in) :: h !< solver handle
      integer(c_int) :: rc
    end function pk_solver_factorize

    !> Solve A x = b with the last factorisation (b on entry, x on return).
    function pk_solver_solve(h, rhs_x) bind(C, name='pk_solver_solve') result(rc)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value, intent(in) :: h        !< solver handle
      real(c_double), intent(inout)  :: rhs_x(*) !< (n) right-hand side in, solution out
      integer(c_int) :: rc
    end function pk_solver_solve

    !> y = A x with the current values.
    function pk_solver_matvec(h, x, y) bind(C, name='pk_solver_matvec') result(rc)
      import :: c_int, c_ptr, c_double
      type(c_ptr), value, intent(in) :: h    !< solver handle
      real(c_double), intent(in)     :: x(*) !< (n) vector to multiply
      real(c_double), intent(out)    :: y(*) !< (n) product A x
      integer(c_int) :: rc
    end function pk_solver_matvec

    !> Copy the handle's statistics into s.
    function pk_solver_get_stats(h, s) bind(C, name='pk_solver_get_stats') result(rc)
      import :: c_int, c_ptr, pk_solver_stats_t
      type(c_ptr), value, intent(in)       :: h !< solver handle
      type(pk_solver_stats_t), intent(out) :: s !< timings and sizes
      integer(c_int) :: rc
    end function pk_solver_get_stats

    !> Copy the current matrix out as 1-based CSR (duplicates summed).
    function pk_solver_get_csr(h, row_ptr, col, val) bind(C, name='pk_solver_get_csr') result(rc)
      import :: c_int, c_ptr, c_double, ik
      type(c_ptr), value, intent(in) :: h          !< solver handle
      integer(ik), intent(out)       :: row_ptr(*) !< (n+1) first entry of each row, 1-based
      integer(ik), intent(out)       :: col(*)     !< (nnz) column of each entry, 1-based
      real(c_double), intent(out)    :: val(*)     !< (nnz) values (units of A)
      integer(c_int) :: rc
    end function pk_solver_get_csr

    !> Release the handle (and its MUMPS instances on every rank).
    subroutine pk_solver_free(h) bind(C, name='pk_solver_free')
      import :: c_ptr
      type(c_ptr), value, intent(in) :: h !< solver handle (invalid afterwards)
    end subroutine pk_solver_free

    !> Test hook: MUMPS ICNTL(14) (percent) for the next factorisation.
    function pk_solver_set_workspace_percent(h, percent) &
        bind(C, name='pk_solver_set_workspace_percent') result(rc)
      import :: c_int, c_int32_t, c_ptr
      type(c_ptr), value, intent(in)        :: h       !< MUMPS solver handle
      integer(c_int32_t), value, intent(in) :: percent !< workspace relaxation, percent (>= 1)
      integer(c_int) :: rc
    end function pk_solver_set_workspace_percent

    !> MUMPS ICNTL(14) in force now, percent (0 for UMFPACK).
    function pk_solver_workspace_percent(h) bind(C, name='pk_solver_workspace_percent') &
        result(percent)
      import :: c_int32_t, c_ptr
      type(c_ptr), value, intent(in) :: h !< solver handle
      integer(c_int32_t) :: percent
    end function pk_solver_workspace_percent

    !> sizeof(pk_solver_stats) in C, bytes (to check pk_solver_stats_t).
    function pk_solver_stats_size() bind(C, name='pk_solver_stats_size') result(bytes)
      import :: c_int32_t
      integer(c_int32_t) :: bytes
    end function pk_solver_stats_size

    !> Copy the last error text into buf (NUL-terminated, at most len-1 characters).
    subroutine pk_last_error(buf, len) bind(C, name='pk_last_error')
      import :: c_char, c_int32_t
      character(kind=c_char), intent(out)   :: buf(*) !< (len) receives the text
      integer(c_int32_t), value, intent(in) :: len    !< capacity of buf, characters
    end subroutine pk_last_error

    !> Peak resident memory of this process (VmHWM), bytes.
    function pk_peak_memory() bind(C, name='pk_peak_memory') result(bytes)
      import :: c_int64_t
      integer(c_int64_t) :: bytes
    end function pk_peak_memory
  end interface

contains

  !> Text of the last error of the C layer as a Fortran string (no trailing NUL or blanks).
  function pk_error_text() result(text)
    character(len=:), allocatable :: text !< the message, e.g. "pk_solver_set_pattern: ..."
    character(kind=c_char) :: buf(error_text_capacity)
    integer :: length, i

    buf = c_null_char
    call pk_last_error(buf, error_text_capacity)
    length = 0
    do i = 1, size(buf)
      if (buf(i) == c_null_char) exit
      length = i
    end do
    allocate (character(len=length) :: text)
    do i = 1, length
      text(i:i) = buf(i)
    end do
  end function pk_error_text
end module c_bridge
