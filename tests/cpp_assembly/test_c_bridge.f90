!> Purpose: prove the Fortran -> C crossing through module c_bridge: a small unsymmetric system
!> assembled from Fortran arrays (integer(ik), 1-based, duplicate contributions of 2-node
!> elements) is solved with UMFPACK and MUMPS against the exact solution x_i = i; a 0-based
!> index is rejected with PK_ERR_INPUT and a pk_error_text naming the entry; the bind(C) stats
!> type has the C size. Exit 0 when every check passes; under mpirun ranks > 0 serve MUMPS.
program test_c_bridge
  use, intrinsic :: iso_c_binding, only: c_int, c_int32_t, c_int64_t, c_double, c_ptr, c_sizeof
  use, intrinsic :: iso_fortran_env, only: output_unit
  use pakfsi_kinds, only: dp, ik
  use c_bridge
  implicit none

  integer(ik), parameter :: n = 12_ik                !< unknowns (nodes of a 1D chain)
  integer(ik), parameter :: n_elem = n - 1_ik        !< 2-node elements
  integer(ik), parameter :: nnz = 4_ik * n_elem + n  !< element triplets + one mass term per node
  real(dp), parameter :: peclet = 0.7_dp             !< convection weight (makes A unsymmetric)
  real(dp), parameter :: mass = 0.5_dp               !< diagonal term (makes A nonsingular)
  real(dp), parameter :: solution_tolerance = 1.0e-12_dp !< max |x - x_exact| / max |x_exact|

  integer(ik) :: irow(nnz), jcol(nnz)
  real(dp) :: vals(nnz), a_dense(n, n), x_exact(n), b(n), x(n)
  integer(c_int32_t) :: rank, nprocs
  integer :: n_pass, n_fail
  integer(c_int) :: rc
  type(pk_solver_stats_t) :: stats

  n_pass = 0
  n_fail = 0
  rc = pk_parallel_init(rank, nprocs)
  if (rank > 0) then
    rc = pk_worker_loop()
    call pk_parallel_finalize()
  else
    call run_checks()
    write (output_unit, '(a,i0,a,i0,a)') 'test_c_bridge: ', n_pass, ' passed, ', n_fail, ' failed'
    flush (output_unit)
    call pk_parallel_finalize()
    if (n_fail > 0 .or. n_pass == 0) call pk_abort(1_c_int32_t)
  end if

contains

  !> All checks of this program (rank 0).
  subroutine run_checks()
    integer(ik) :: i
    call check(pk_solver_stats_size() == int(c_sizeof(stats), c_int32_t), &
               'bind(C) pk_solver_stats_t has the C size', real(c_sizeof(stats), dp), &
               real(pk_solver_stats_size(), dp))
    call assemble_chain()
    do i = 1_ik, n
      x_exact(i) = real(i, dp)
    end do
    b = matmul(a_dense, x_exact)
    call solve_with(PK_SOLVER_UMFPACK, 'UMFPACK')
    call solve_with(PK_SOLVER_MUMPS, 'MUMPS')
    call check_bad_index()
    call check(pk_peak_memory() > 0_c_int64_t, 'pk_peak_memory (VmHWM) is positive, bytes', &
               real(pk_peak_memory(), dp), 0.0_dp)
  end subroutine run_checks

  !> COO triplets of the chain, element by element (duplicates at shared nodes), and the
  !> dense matrix they sum to.
  subroutine assemble_chain()
    integer(ik) :: e, k, p, q, nodes(2)
    real(dp) :: ke(2, 2)
    ke = reshape([1.0_dp - 0.5_dp * peclet, -1.0_dp - 0.5_dp * peclet, &
                  -1.0_dp + 0.5_dp * peclet, 1.0_dp + 0.5_dp * peclet], [2, 2])
    a_dense = 0.0_dp
    k = 0_ik
    do e = 1_ik, n_elem
      nodes = [e, e + 1_ik]
      do q = 1_ik, 2_ik
        do p = 1_ik, 2_ik
          k = k + 1_ik
          irow(k) = nodes(p)
          jcol(k) = nodes(q)
          vals(k) = ke(p, q)
          a_dense(nodes(p), nodes(q)) = a_dense(nodes(p), nodes(q)) + ke(p, q)
        end do
      end do
    end do
    do e = 1_ik, n
      k = k + 1_ik
      irow(k) = e
      jcol(k) = e
      vals(k) = mass
      a_dense(e, e) = a_dense(e, e) + mass
    end do
  end subroutine assemble_chain

  !> Solve A x = b with one solver through c_bridge and check x and the statistics.
  subroutine solve_with(kind, label)
    integer(c_int32_t), intent(in) :: kind  !< PK_SOLVER_*
    character(len=*), intent(in)   :: label !< solver name for the output
    type(c_ptr) :: h
    integer(c_int32_t) :: expected_nprocs
    call require(pk_solver_new(kind, 0_c_int32_t, h), 'pk_solver_new')
    call require(pk_solver_set_pattern(h, n, nnz, irow, jcol), 'pk_solver_set_pattern')
    call require(pk_solver_set_values(h, vals), 'pk_solver_set_values')
    call require(pk_solver_factorize(h), 'pk_solver_factorize')
    x = b
    call require(pk_solver_solve(h, x), 'pk_solver_solve')
    call check(maxval(abs(x - x_exact)) <= solution_tolerance * maxval(abs(x_exact)), &
               label // ': max|x - x_exact|/max|x_exact|, x_exact(i) = i', &
               maxval(abs(x - x_exact)) / maxval(abs(x_exact)), solution_tolerance)
    call require(pk_solver_get_stats(h, stats), 'pk_solver_get_stats')
    call check(stats%n == int(n, c_int64_t) .and. stats%nnz == int(3_ik * n - 2_ik, c_int64_t), &
               label // ': stats n and nnz (3n-2 distinct entries); measured nnz', &
               real(stats%nnz, dp), real(3_ik * n - 2_ik, dp))
    expected_nprocs = 1_c_int32_t
    if (kind == PK_SOLVER_MUMPS) expected_nprocs = nprocs
    call check(stats%n_factor == 1 .and. stats%n_solve == 1 .and. &
               stats%nprocs == expected_nprocs, &
               label // ': stats n_factor = n_solve = 1, nprocs (MUMPS: MPI size, UMFPACK: 1)', &
               real(stats%nprocs, dp), real(expected_nprocs, dp))
    call pk_solver_free(h)
  end subroutine solve_with

  !> A 0-based index (a typical crossing bug) is refused with PK_ERR_INPUT and a named entry.
  subroutine check_bad_index()
    type(c_ptr) :: h
    integer(ik) :: bad_row(nnz)
    character(len=:), allocatable :: text
    call require(pk_solver_new(PK_SOLVER_UMFPACK, 0_c_int32_t, h), 'pk_solver_new')
    bad_row = irow - 1_ik
    rc = pk_solver_set_pattern(h, n, nnz, bad_row, jcol)
    text = pk_error_text()
    write (output_unit, '(2a)') 'pk_error_text(): ', text
    call check(rc == PK_ERR_INPUT, '0-based rows give PK_ERR_INPUT; measured code', &
               real(rc, dp), real(PK_ERR_INPUT, dp))
    call check(index(text, 'COO entry 1 (1-based)') > 0 .and. len(text) == len_trim(text), &
               'pk_error_text names the entry, no trailing blanks or NUL; measured length', &
               real(len(text), dp), real(len_trim(text), dp))
    call pk_solver_free(h)
  end subroutine check_bad_index

  !> Stop with an internal error when a c_bridge call failed.
  subroutine require(code, call_name)
    integer(c_int), intent(in)   :: code      !< return code of the call
    character(len=*), intent(in) :: call_name !< what was called
    if (code == PK_OK) return
    write (output_unit, '(4a)') '*ERROR in test_c_bridge: ', call_name, ' failed: ', pk_error_text()
    flush (output_unit)
    call pk_abort(1_c_int32_t)
  end subroutine require

  !> Print one check line (PASS/FAIL, what, measured, reference) and count it.
  subroutine check(passed, what, measured, reference)
    logical, intent(in)          :: passed    !< result of the comparison
    character(len=*), intent(in) :: what      !< what is checked
    real(dp), intent(in)         :: measured  !< measured value
    real(dp), intent(in)         :: reference !< reference value or tolerance
    if (passed) then
      n_pass = n_pass + 1
      write (output_unit, '(3a,es12.4,a,es12.4)') 'PASS ', what, ': measured ', measured, &
                                                  ', reference ', reference
    else
      n_fail = n_fail + 1
      write (output_unit, '(3a,es12.4,a,es12.4)') 'FAIL ', what, ': measured ', measured, &
                                                  ', reference ', reference
    end if
  end subroutine check
end program test_c_bridge
