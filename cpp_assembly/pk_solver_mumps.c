/* pk_solver_mumps.c -- rank 0's side of the MUMPS driver: every collective call is preceded by a
 * command to the workers (pk_parallel.c), then made on all ranks; the matrix and right-hand side
 * live on rank 0 only (centralised assembled input, ICNTL(5) = ICNTL(18) = 0). */
#include <stdint.h>
#include <stdio.h>
#include <mpi.h>
#include <stdlib.h>
#include "pk_internal.h"

enum { JOB_ANALYSE = 1, JOB_FACTORIZE = 2, JOB_SOLVE = 3, JOB_END = -2 };
/* Workspace retries: ICNTL(14) is doubled at most this many times. */
enum { MUMPS_WORKSPACE_RETRIES = 8 };
/* INFOG(7) values (ordering actually used, MUMPS 5.5 manual) */
enum { INFOG7_AMD = 0, INFOG7_USER = 1, INFOG7_AMF = 2, INFOG7_SCOTCH = 3, INFOG7_PORD = 4,
       INFOG7_METIS = 5, INFOG7_QAMD = 6 };
/* MUMPS reports some sizes in millions when they are negative (INFOG(29)) or in MB (INFOG(22)). */
static const double mumps_million = 1.0e6;

/* The handle id sent to the workers: rank 0's handle address (unique among live handles).
 *   h (in) handle */
static int64_t handle_id(const pk_solver *h)
{
  return (int64_t)(intptr_t)h;
}

/* Start the MUMPS instance of a new handle on every rank (NEW command, then JOB=-1).
 *   h (inout) handle being created; gets mumps, icntl14 and stats.nprocs
 * Returns PK_OK, PK_ERR_INPUT when MPI is not running or this is a worker, PK_ERR_INTERNAL. */
int pk_mumps_host_new(pk_solver *h)
{
  const char *me = "pk_solver_new";
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised)
    return pk_fail(PK_ERR_INPUT, me, "MUMPS needs MPI: call pk_parallel_init first");
  if (pk_mpi_rank() != 0)
    return pk_fail(PK_ERR_INPUT, me, "called on rank %d: ranks > 0 run pk_worker_loop",
                   pk_mpi_rank());
  h->mumps = malloc(sizeof *h->mumps);
  if (h->mumps == NULL) return pk_fail(PK_ERR_INTERNAL, me, "out of memory");
  pk_command_send(PK_CMD_NEW, handle_id(h), h->verbosity);
  int rc = pk_mumps_start(h->mumps, h->verbosity);
  if (rc != PK_OK) {
    /* the workers hold an instance of this id: end it with them */
    pk_command_send(PK_CMD_FREE, handle_id(h), 0);
    (void)pk_mumps_run(h->mumps, JOB_END, me);
    free(h->mumps);
    h->mumps = NULL;
    return rc;
  }
  h->icntl14 = h->mumps->ICNTL(14);
  h->stats.nprocs = pk_mpi_size();
  return PK_OK;
}

/* New pattern: rebuild MUMPS's 1-based coordinate arrays of the CSR entries.
 *   h (inout) handle whose CSR pattern was just replaced
 * Returns PK_OK or PK_ERR_INTERNAL (out of memory). */
int pk_mumps_host_pattern_changed(pk_solver *h)
{
  free(h->irn);
  free(h->jcn);
  free(h->perm_in);
  h->irn = malloc((size_t)h->a.nnz * sizeof *h->irn);
  h->jcn = malloc((size_t)h->a.nnz * sizeof *h->jcn);
  h->perm_in = malloc((size_t)h->a.n * sizeof *h->perm_in);
  if (!h->irn || !h->jcn || !h->perm_in)
    return pk_fail(PK_ERR_INTERNAL, "pk_solver_set_pattern", "out of memory (nnz = %lld)",
                   (long long)h->a.nnz);
  for (int64_t r = 0; r < h->a.n; ++r)
    for (int64_t q = h->a.row_ptr[r]; q < h->a.row_ptr[r + 1]; ++q) {
      h->irn[q] = (MUMPS_INT)(r + 1);
      h->jcn[q] = (MUMPS_INT)h->a.col_idx[q] + 1;
    }
  return PK_OK;
}

/* PK_ORDER_* of MUMPS's INFOG(7); our METIS permutation arrives as the user ordering.
 *   infog7 (in) INFOG(7) after the analysis */
static int32_t ordering_from_infog7(int infog7)
{
  switch (infog7) {
  case INFOG7_USER:
  case INFOG7_METIS: return PK_ORDER_METIS;
  case INFOG7_AMD:
  case INFOG7_AMF:
  case INFOG7_QAMD: return PK_ORDER_AMD;
  case INFOG7_PORD: return PK_ORDER_PORD;
  default: return PK_ORDER_OTHER;
  }
}

/* Hand the current CSR arrays and the ordering to the instance (rank 0's fields).
 *   h (inout) handle whose mumps fields n, nnz, irn, jcn, a, perm_in are set */
static void point_at_matrix(pk_solver *h)
{
  DMUMPS_STRUC_C *m = h->mumps;
  m->n = (MUMPS_INT)h->a.n;
  m->nnz = (MUMPS_INT8)h->a.nnz;
  m->irn = h->irn;
  m->jcn = h->jcn;
  m->a = h->a.val;
  m->perm_in = h->perm_in;
}

/* METIS ordering, then MUMPS analysis (JOB=1) on every rank.
 *   h (inout) handle with pattern and values (values feed the automatic column permutation)
 * Returns PK_OK or the error of METIS or MUMPS. */
int pk_mumps_host_analyse(pk_solver *h)
{
  if (h->irn == NULL || h->jcn == NULL || h->perm_in == NULL)
    return pk_fail(PK_ERR_INTERNAL, "pk_solver_factorize",
                   "MUMPS arrays missing (an earlier pk_solver_set_pattern failed)");
  double t0 = pk_wall_time();
  int rc = pk_metis_nested_dissection(&h->a, h->perm_in);
  double t1 = pk_wall_time();
  h->stats.t_ordering += t1 - t0;
  if (rc != PK_OK) return rc;
  point_at_matrix(h);
  pk_command_send(PK_CMD_ANALYSE, handle_id(h), 0);
  rc = pk_mumps_run(h->mumps, JOB_ANALYSE, "pk_solver_factorize");
  h->stats.t_analysis += pk_wall_time() - t1;
  if (rc != PK_OK) return rc;
  h->stats.n_analysis += 1;
  h->stats.ordering = ordering_from_infog7(h->mumps->INFOG(7));
  return PK_OK;
}

/* Numeric factorisation (JOB=2) on every rank; workspace errors are retried with ICNTL(14)
 * doubled, at most MUMPS_WORKSPACE_RETRIES times.
 *   h (inout) analysed handle with values
 * Returns PK_OK, PK_ERR_NUMERICAL (singular, or workspace still too small) or PK_ERR_INTERNAL. */
int pk_mumps_host_factorize(pk_solver *h)
{
  const char *me = "pk_solver_factorize";
  DMUMPS_STRUC_C *m = h->mumps;
  double t0 = pk_wall_time();
  point_at_matrix(h);
  int rc = PK_OK;
  for (int attempt = 0; attempt <= MUMPS_WORKSPACE_RETRIES; ++attempt) {
    m->ICNTL(14) = (MUMPS_INT)h->icntl14;
    pk_command_send(PK_CMD_FACTOR, handle_id(h), h->icntl14);
    rc = pk_mumps_run(m, JOB_FACTORIZE, me);
    if (rc == PK_OK || !pk_mumps_is_workspace_error(m->INFOG(1))) break;
    if (attempt == MUMPS_WORKSPACE_RETRIES) {
      rc = pk_fail(PK_ERR_NUMERICAL, me,
                   "MUMPS JOB=2 failed: INFOG(1)=%d, INFOG(2)=%d: workspace still too small "
                   "after %d retries with ICNTL(14) doubled (now %d %%)",
                   m->INFOG(1), m->INFOG(2), MUMPS_WORKSPACE_RETRIES, (int)h->icntl14);
      break;
    }
    h->icntl14 *= 2;
    if (h->verbosity > 0)
      fprintf(stderr, "*WARNING in %s: MUMPS JOB=2: INFOG(1)=%d, INFOG(2)=%d (workspace too "
              "small): retrying with ICNTL(14)=%d\n", me, m->INFOG(1), m->INFOG(2),
              (int)h->icntl14);
  }
  h->stats.t_factor += pk_wall_time() - t0;
  if (rc != PK_OK) return rc;
  h->stats.n_factor += 1;
  int64_t nnz_factors = m->INFOG(29);
  h->stats.nnz_factors = nnz_factors >= 0 ? nnz_factors
                                          : (int64_t)(-(double)nnz_factors * mumps_million);
  h->stats.mem_factor = (int64_t)((double)m->INFOG(22) * mumps_million);
  return PK_OK;
}

/* Forward/backward substitution (JOB=3) on every rank; b and x on rank 0.
 *   h     (inout) factorised handle
 *   rhs_x (inout) (n) b on entry, x on return
 * Returns PK_OK or the MUMPS error. */
int pk_mumps_host_solve(pk_solver *h, double *rhs_x)
{
  DMUMPS_STRUC_C *m = h->mumps;
  double t0 = pk_wall_time();
  m->rhs = rhs_x;
  m->nrhs = 1;
  m->lrhs = (MUMPS_INT)h->a.n;
  pk_command_send(PK_CMD_SOLVE, handle_id(h), 0);
  int rc = pk_mumps_run(m, JOB_SOLVE, "pk_solver_solve");
  m->rhs = NULL;
  h->stats.t_solve += pk_wall_time() - t0;
  if (rc == PK_OK) h->stats.n_solve += 1;
  return rc;
}

/* End the MUMPS instance on every rank (JOB=-2) and free rank 0's arrays.
 *   h (inout) handle being freed */
void pk_mumps_host_free(pk_solver *h)
{
  if (h->mumps != NULL) {
    pk_command_send(PK_CMD_FREE, handle_id(h), 0);
    if (pk_mumps_run(h->mumps, JOB_END, "pk_solver_free") != PK_OK) {
      char text[PK_ERROR_CAPACITY];
      pk_last_error(text, PK_ERROR_CAPACITY);
      fprintf(stderr, "*WARNING in pk_solver_free: %s\n", text);
    }
    free(h->mumps);
    h->mumps = NULL;
  }
  free(h->irn);
  free(h->jcn);
  free(h->perm_in);
  h->irn = h->jcn = h->perm_in = NULL;
}
