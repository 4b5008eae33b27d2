/* pk_solver_umfpack.c -- the UMFPACK driver (rank 0 alone, no broadcast). The CSR arrays of A,
 * read as compressed columns, are A^T; so umfpack_di_symbolic/numeric factorise A^T and
 * umfpack_di_solve with UMFPACK_At solves (A^T)^T x = A x = b, with no conversion to CSC. */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include "pk_internal.h"

/* UMFPACK print level when verbosity > 0 (2: errors and statistics). */
enum { UMFPACK_PRINT_QUIET = 0, UMFPACK_PRINT_STATS = 2 };

/* Default controls of a new UMFPACK handle.
 *   h (inout) handle being created */
int pk_umfpack_new(pk_solver *h)
{
  umfpack_di_defaults(h->umf_control);
  h->umf_control[UMFPACK_PRL] = h->verbosity > 0 ? UMFPACK_PRINT_STATS : UMFPACK_PRINT_QUIET;
  h->stats.nprocs = 1;
  return PK_OK;
}

/* Text of an UMFPACK status for error messages.
 *   status (in) UMFPACK return value */
static const char *status_text(int status)
{
  switch (status) {
  case UMFPACK_WARNING_singular_matrix: return "singular matrix";
  case UMFPACK_ERROR_out_of_memory: return "out of memory";
  case UMFPACK_ERROR_invalid_matrix: return "invalid matrix";
  case UMFPACK_ERROR_invalid_Symbolic_object: return "invalid Symbolic object";
  case UMFPACK_ERROR_invalid_Numeric_object: return "invalid Numeric object";
  case UMFPACK_ERROR_different_pattern: return "different pattern";
  default: return "see umfpack.h";
  }
}

/* Turn a non-OK UMFPACK status into a pakfsi error.
 *   status   (in) UMFPACK return value
 *   call     (in) UMFPACK routine that returned it
 *   routine  (in) pakfsi routine for the error text */
static int umfpack_failure(int status, const char *call, const char *routine)
{
  int code = status == UMFPACK_WARNING_singular_matrix ? PK_ERR_NUMERICAL
             : status == UMFPACK_ERROR_out_of_memory   ? PK_ERR_INTERNAL
                                                       : PK_ERR_INTERNAL;
  return pk_fail(code, routine, "UMFPACK %s failed: status %d (%s)", call, status,
                 status_text(status));
}

/* Drop the symbolic and numeric objects (the pattern changed).
 *   h (inout) handle */
void pk_umfpack_pattern_changed(pk_solver *h)
{
  if (h->numeric) umfpack_di_free_numeric(&h->numeric);
  if (h->symbolic) umfpack_di_free_symbolic(&h->symbolic);
  free(h->umf_ptr);
  h->umf_ptr = NULL;
}

/* PK_ORDER_* of Info[UMFPACK_ORDERING_USED].
 *   used (in) UMFPACK_ORDERING_* actually used */
static int32_t ordering_from_umfpack(double used)
{
  switch ((int)used) {
  case UMFPACK_ORDERING_AMD: return PK_ORDER_AMD;
  case UMFPACK_ORDERING_METIS: return PK_ORDER_METIS;
  default: return PK_ORDER_OTHER;
  }
}

/* Symbolic analysis (umfpack_di_symbolic) of the current pattern.
 *   h (inout) handle with pattern and values
 * Returns PK_OK, PK_ERR_INPUT (too many entries for the int interface) or the UMFPACK error. */
int pk_umfpack_analyse(pk_solver *h)
{
  const char *me = "pk_solver_factorize";
  double t0 = pk_wall_time();
  pk_umfpack_pattern_changed(h);
  if (h->a.nnz > INT_MAX)
    return pk_fail(PK_ERR_INPUT, me, "nnz = %lld too large for umfpack_di: use MUMPS",
                   (long long)h->a.nnz);
  h->umf_ptr = malloc((size_t)(h->a.n + 1) * sizeof *h->umf_ptr);
  if (h->umf_ptr == NULL) return pk_fail(PK_ERR_INTERNAL, me, "out of memory");
  for (int64_t r = 0; r <= h->a.n; ++r) h->umf_ptr[r] = (int)h->a.row_ptr[r];
  int n = (int)h->a.n;
  int status = umfpack_di_symbolic(n, n, h->umf_ptr, h->a.col_idx, h->a.val, &h->symbolic,
                                   h->umf_control, h->umf_info);
  h->stats.t_analysis += pk_wall_time() - t0;
  if (status != UMFPACK_OK) return umfpack_failure(status, "umfpack_di_symbolic", me);
  h->stats.n_analysis += 1;
  h->stats.ordering = ordering_from_umfpack(h->umf_info[UMFPACK_ORDERING_USED]);
  return PK_OK;
}

/* Numeric factorisation (umfpack_di_numeric) of the current values.
 *   h (inout) analysed handle
 * Returns PK_OK, PK_ERR_NUMERICAL (singular) or PK_ERR_INTERNAL. */
int pk_umfpack_factorize(pk_solver *h)
{
  double t0 = pk_wall_time();
  if (h->numeric) umfpack_di_free_numeric(&h->numeric);
  int status = umfpack_di_numeric(h->umf_ptr, h->a.col_idx, h->a.val, h->symbolic, &h->numeric,
                                  h->umf_control, h->umf_info);
  h->stats.t_factor += pk_wall_time() - t0;
  if (status != UMFPACK_OK) {
    if (h->numeric) umfpack_di_free_numeric(&h->numeric);
    return umfpack_failure(status, "umfpack_di_numeric", "pk_solver_factorize");
  }
  h->stats.n_factor += 1;
  h->stats.nnz_factors = (int64_t)(h->umf_info[UMFPACK_LNZ] + h->umf_info[UMFPACK_UNZ]);
  h->stats.mem_factor =
    (int64_t)(h->umf_info[UMFPACK_PEAK_MEMORY] * h->umf_info[UMFPACK_SIZE_OF_UNIT]);
  return PK_OK;
}

/* Solve A x = b (UMFPACK_At on the factorised A^T), with UMFPACK's iterative refinement.
 *   h     (inout) factorised handle
 *   rhs_x (inout) (n) b on entry, x on return
 * Returns PK_OK or the UMFPACK error. */
int pk_umfpack_solve(pk_solver *h, double *rhs_x)
{
  const char *me = "pk_solver_solve";
  double t0 = pk_wall_time();
  double *b = malloc((size_t)h->a.n * sizeof *b);
  if (b == NULL) return pk_fail(PK_ERR_INTERNAL, me, "out of memory");
  memcpy(b, rhs_x, (size_t)h->a.n * sizeof *b);
  int status = umfpack_di_solve(UMFPACK_At, h->umf_ptr, h->a.col_idx, h->a.val, rhs_x, b,
                                h->numeric, h->umf_control, h->umf_info);
  free(b);
  h->stats.t_solve += pk_wall_time() - t0;
  if (status != UMFPACK_OK) return umfpack_failure(status, "umfpack_di_solve", me);
  h->stats.n_solve += 1;
  return PK_OK;
}

/* Free the UMFPACK objects of a handle.
 *   h (inout) handle being freed */
void pk_umfpack_free(pk_solver *h)
{
  pk_umfpack_pattern_changed(h);
}
