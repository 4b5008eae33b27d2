/* pk_solver.c -- the public pk_solver_* functions of pakfsi_c.h: argument checks, the pattern
 * (from COO triplets or CSR) and values, analysis reuse while the pattern is unchanged, and dispatch to the MUMPS
 * (pk_solver_mumps.c) or UMFPACK (pk_solver_umfpack.c) driver. */
#include <stdlib.h>
#include <string.h>
#include "pk_internal.h"

/* Create a solver handle.
 *   kind      (in)  PK_SOLVER_MUMPS (rank 0 of a running MPI job) or PK_SOLVER_UMFPACK
 *   verbosity (in)  0 silent, > 0 lets the solver print
 *   h         (out) new handle, NULL on error
 * Returns PK_OK, PK_ERR_INPUT (unknown kind, MUMPS before pk_parallel_init or on a worker) or
 * PK_ERR_INTERNAL. */
int pk_solver_new(int32_t kind, int32_t verbosity, pk_solver **h)
{
  const char *me = "pk_solver_new";
  if (h == NULL) return pk_fail(PK_ERR_INPUT, me, "handle pointer is NULL");
  *h = NULL;
  if (kind != PK_SOLVER_MUMPS && kind != PK_SOLVER_UMFPACK)
    return pk_fail(PK_ERR_INPUT, me, "unknown solver kind %d (MUMPS = %d, UMFPACK = %d)",
                   (int)kind, PK_SOLVER_MUMPS, PK_SOLVER_UMFPACK);
  pk_solver *s = calloc(1, sizeof *s);
  if (s == NULL) return pk_fail(PK_ERR_INTERNAL, me, "out of memory");
  s->kind = kind;
  s->verbosity = verbosity;
  s->stats.ordering = PK_ORDER_OTHER;
  s->stats.nprocs = 1;
  int rc = kind == PK_SOLVER_MUMPS ? pk_mumps_host_new(s) : pk_umfpack_new(s);
  if (rc != PK_OK) {
    free(s);
    return rc;
  }
  *h = s;
  return PK_OK;
}

/* Check that h is a handle and, if need_values, that its values are set.
 *   h           (in) handle
 *   routine     (in) caller's name for the error text
 *   need_values (in) 1 when values must have been given */
static int check_handle(const pk_solver *h, const char *routine, int need_values)
{
  if (h == NULL) return pk_fail(PK_ERR_INPUT, routine, "solver handle is NULL");
  if (h->a.row_ptr == NULL)
    return pk_fail(PK_ERR_INPUT, routine, "no pattern: call pk_solver_set_pattern first");
  if (need_values && !h->values_set)
    return pk_fail(PK_ERR_INPUT, routine, "no values: call pk_solver_set_values first");
  return PK_OK;
}

/* Make `fresh` the handle's matrix; the analysis is kept when its CSR structure equals the
 * previous one (same n, row pointers and column indices, compared in full), else marked stale.
 *   h     (inout) handle
 *   fresh (inout) newly built matrix, moved into h (left empty)
 *   t0    (in)    wall time at the start of the caller, for stats.t_pattern */
static int adopt_pattern(pk_solver *h, pk_csr *fresh, double t0)
{
  int rc = PK_OK;
  int same = pk_csr_same_pattern(fresh, &h->a);
  pk_csr_free(&h->a);
  h->a = *fresh;
  memset(fresh, 0, sizeof *fresh);
  h->values_set = 0;
  h->factor_valid = 0;
  if (!same) {
    h->analysis_valid = 0;
    if (h->kind == PK_SOLVER_MUMPS) rc = pk_mumps_host_pattern_changed(h);
    else pk_umfpack_pattern_changed(h);
  } else {
    h->stats.n_pattern_kept += 1;
  }
  h->stats.n = h->a.n;
  h->stats.nnz = h->a.nnz;
  h->stats.t_pattern += pk_wall_time() - t0;
  return rc;
}

/* Builds a matrix's pattern from two 1-based index arrays (pk_csr_build_pattern for COO
 * triplets, pk_csr_from_csr for CSR). */
typedef int (*pattern_builder)(pk_csr *a, pk_idx n, pk_idx nnz, const pk_idx *first,
                               const pk_idx *second);

/* Build a pattern with `build` and adopt it (analysis kept when unchanged).
 *   h (inout) handle; me (in) routine for the error text; build (in) the builder;
 *   n, nnz, first, second (in) its arguments */
static int set_structure(pk_solver *h, const char *me, pattern_builder build, pk_idx n,
                         pk_idx nnz, const pk_idx *first, const pk_idx *second)
{
  if (h == NULL) return pk_fail(PK_ERR_INPUT, me, "solver handle is NULL");
  double t0 = pk_wall_time();
  pk_csr fresh;
  memset(&fresh, 0, sizeof fresh);
  int rc = build(&fresh, n, nnz, first, second);
  if (rc != PK_OK) return rc;
  return adopt_pattern(h, &fresh, t0);
}

/* Set the pattern from 1-based COO triplets; the analysis is kept when the CSR structure equals
 * the previous one. Arguments as in pakfsi_c.h. */
int pk_solver_set_pattern(pk_solver *h, pk_idx n, pk_idx nnz, const pk_idx *irow,
                          const pk_idx *jcol)
{
  return set_structure(h, "pk_solver_set_pattern", pk_csr_build_pattern, n, nnz, irow, jcol);
}

/* Set the pattern from a 1-based CSR structure; the analysis is kept when it equals the
 * previous one. Arguments as in pakfsi_c.h. */
int pk_solver_set_csr(pk_solver *h, pk_idx n, pk_idx nnz, const pk_idx *row_ptr,
                      const pk_idx *col_idx)
{
  return set_structure(h, "pk_solver_set_csr", pk_csr_from_csr, n, nnz, row_ptr, col_idx);
}

/* Copy the current matrix out as 1-based CSR. Arguments as in pakfsi_c.h. */
int pk_solver_get_csr(const pk_solver *h, pk_idx *row_ptr, pk_idx *col_idx, double *val)
{
  const char *me = "pk_solver_get_csr";
  int rc = check_handle(h, me, 1);
  if (rc != PK_OK) return rc;
  if (row_ptr == NULL || col_idx == NULL || val == NULL)
    return pk_fail(PK_ERR_INPUT, me, "row_ptr, col_idx or val is NULL");
  pk_csr_copy_out(&h->a, row_ptr, col_idx, val);
  return PK_OK;
}

/* Set the values: COO values summed through the map, or CSR values copied. Arguments as in
 * pakfsi_c.h. */
int pk_solver_set_values(pk_solver *h, const double *vals)
{
  const char *me = "pk_solver_set_values";
  int rc = check_handle(h, me, 0);
  if (rc != PK_OK) return rc;
  if (vals == NULL) return pk_fail(PK_ERR_INPUT, me, "vals is NULL");
  double t0 = pk_wall_time();
  pk_csr_sum_values(&h->a, vals);
  h->values_set = 1;
  h->factor_valid = 0;
  h->stats.t_values += pk_wall_time() - t0;
  return PK_OK;
}

/* Analysis when stale, then numeric factorisation. Arguments as in pakfsi_c.h. */
int pk_solver_factorize(pk_solver *h)
{
  int rc = check_handle(h, "pk_solver_factorize", 1);
  if (rc != PK_OK) return rc;
  int mumps = h->kind == PK_SOLVER_MUMPS;
  if (!h->analysis_valid) {
    rc = mumps ? pk_mumps_host_analyse(h) : pk_umfpack_analyse(h);
    if (rc != PK_OK) return rc;
    h->analysis_valid = 1;
  }
  rc = mumps ? pk_mumps_host_factorize(h) : pk_umfpack_factorize(h);
  h->factor_valid = rc == PK_OK;
  return rc;
}

/* Solve with the last factorisation, in place. Arguments as in pakfsi_c.h. */
int pk_solver_solve(pk_solver *h, double *rhs_x)
{
  const char *me = "pk_solver_solve";
  int rc = check_handle(h, me, 1);
  if (rc != PK_OK) return rc;
  if (!h->factor_valid)
    return pk_fail(PK_ERR_INPUT, me, "no factorisation of the current values: call "
                   "pk_solver_factorize first");
  if (rhs_x == NULL) return pk_fail(PK_ERR_INPUT, me, "rhs_x is NULL");
  return h->kind == PK_SOLVER_MUMPS ? pk_mumps_host_solve(h, rhs_x) : pk_umfpack_solve(h, rhs_x);
}

/* y = A x with the current values. Arguments as in pakfsi_c.h. */
int pk_solver_matvec(const pk_solver *h, const double *x, double *y)
{
  const char *me = "pk_solver_matvec";
  int rc = check_handle(h, me, 1);
  if (rc != PK_OK) return rc;
  if (x == NULL || y == NULL) return pk_fail(PK_ERR_INPUT, me, "x or y is NULL");
  pk_csr_matvec(&h->a, x, y);
  return PK_OK;
}

/* Copy the statistics. Arguments as in pakfsi_c.h. */
int pk_solver_get_stats(const pk_solver *h, pk_solver_stats *s)
{
  const char *me = "pk_solver_get_stats";
  if (h == NULL || s == NULL) return pk_fail(PK_ERR_INPUT, me, "handle or stats is NULL");
  *s = h->stats;
  return PK_OK;
}

/* Release the handle (collective for MUMPS: the workers free their instance too). */
void pk_solver_free(pk_solver *h)
{
  if (h == NULL) return;
  if (h->kind == PK_SOLVER_MUMPS) pk_mumps_host_free(h);
  else pk_umfpack_free(h);
  pk_csr_free(&h->a);
  free(h);
}

/* Test hook: ICNTL(14) (percent) of the next MUMPS factorisation. See pakfsi_c.h. */
int pk_solver_set_workspace_percent(pk_solver *h, int32_t percent)
{
  const char *me = "pk_solver_set_workspace_percent";
  if (h == NULL || h->kind != PK_SOLVER_MUMPS)
    return pk_fail(PK_ERR_INPUT, me, "needs a MUMPS solver handle");
  if (percent < 1) return pk_fail(PK_ERR_INPUT, me, "percent = %d, must be >= 1", (int)percent);
  h->icntl14 = percent;
  return PK_OK;
}

/* ICNTL(14) in force now (0 for UMFPACK). See pakfsi_c.h. */
int32_t pk_solver_workspace_percent(const pk_solver *h)
{
  return (h != NULL && h->kind == PK_SOLVER_MUMPS) ? h->icntl14 : 0;
}

/* sizeof(pk_solver_stats), bytes. */
int32_t pk_solver_stats_size(void)
{
  return (int32_t)sizeof(pk_solver_stats);
}
