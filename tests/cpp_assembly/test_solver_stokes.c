/* test_solver_stokes.c -- MUMPS and UMFPACK on a stabilised-Stokes-like saddle-point matrix:
 * residuals, agreement of the two solvers, analysis reuse for an unchanged pattern, new
 * analysis for a changed one, the METIS ordering reported from INFOG(7), the MUMPS workspace
 * retry path, and (under mpirun) the number of ranks and agreement with a 1-rank solution.
 *
 * Usage: test_solver_stokes [--m M] [--q1] [--nprocs P] [--write-x FILE] [--compare-x FILE]
 *                           [--bench [--no-umfpack]]
 *   --m M          grid of M x M nodes, 3 M^2 unknowns (default 32: 3072 unknowns)
 *   --q1           Q1/Q1-like pattern (9-point stencils, full nodal blocks) instead of 5-point
 *   --nprocs P     expected MPI ranks (default 1)
 *   --write-x F    write MUMPS's first solution to F (binary doubles)
 *   --compare-x F  compare MUMPS's first solution with the one in F (1e-10 relative)
 *   --bench        only time MUMPS (and UMFPACK unless --no-umfpack) factorisations; e.g.
 *                  --m 183 --q1 --bench is a 100 467-unknown Q1/Q1-like system
 * Exit 0 when every check passes. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "pakfsi_c.h"
#include "test_support.h"

/* Tolerances of the brief: residual ||Ax-b||/||b||, solver agreement ||x1-x2||/||x||. */
static const double residual_tolerance = 1.0e-12;
static const double agreement_tolerance = 1.0e-10;
/* ICNTL(14) of the workspace-retry check: far below MUMPS's estimate for this matrix. */
enum { TINY_WORKSPACE_PERCENT = 1, WORKSPACE_GRID = 16 };

/* Command-line options. */
typedef struct {
  int m, nprocs, bench, umfpack_in_bench, q1;
  const char *write_x, *compare_x;
} options;

/* Everything one test run works on. */
typedef struct {
  check_log log;
  coo_matrix a;
  double *x_exact, *b, *x_umf, *x_mumps, *work;
} test_data;

/* Stop with an internal error after a failed pk_* call.
 *   rc   (in) return code
 *   call (in) what was called */
static void require_ok(int rc, const char *call)
{
  if (rc == PK_OK) return;
  char text[512];
  pk_last_error(text, (int32_t)sizeof text);
  fprintf(stderr, "*ERROR in test_solver_stokes: %s returned %d: %s\n", call, rc, text);
  pk_abort(1);
}

/* Parse the command line into o (bad arguments: exit 2).
 *   argc, argv (in) command line; o (out) options */
static void parse_options(int argc, char **argv, options *o)
{
  const int default_m = 32;
  *o = (options){default_m, 1, 0, 1, 0, NULL, NULL};
  for (int k = 1; k < argc; ++k) {
    if (!strcmp(argv[k], "--m") && k + 1 < argc) o->m = atoi(argv[++k]);
    else if (!strcmp(argv[k], "--nprocs") && k + 1 < argc) o->nprocs = atoi(argv[++k]);
    else if (!strcmp(argv[k], "--write-x") && k + 1 < argc) o->write_x = argv[++k];
    else if (!strcmp(argv[k], "--compare-x") && k + 1 < argc) o->compare_x = argv[++k];
    else if (!strcmp(argv[k], "--bench")) o->bench = 1;
    else if (!strcmp(argv[k], "--q1")) o->q1 = 1;
    else if (!strcmp(argv[k], "--no-umfpack")) o->umfpack_in_bench = 0;
    else {
      fprintf(stderr, "*ERROR in test_solver_stokes: unknown argument '%s'\n", argv[k]);
      pk_abort(2);
    }
  }
  if (o->m < WORKSPACE_GRID) {
    fprintf(stderr, "*ERROR in test_solver_stokes: --m must be >= %d\n", WORKSPACE_GRID);
    pk_abort(2);
  }
}

/* The base matrix of the tests (convection 20, PSPG-like alpha 1/12, delta 1e-3).
 *   m (in) grid size; q1 (in) 1 for the Q1/Q1-like pattern */
static stokes_params base_params(int m, int q1)
{
  stokes_params p = {m, 20.0, 1.0 / 12.0, 1.0e-3, 12345, q1};
  return p;
}

/* Set pattern and values of h from a, factorise and solve A x = b.
 *   h (inout) solver handle; a (in) matrix; b (in) (n) rhs; x (out) (n) solution */
static void factor_and_solve(pk_solver *h, const coo_matrix *a, const double *b, double *x)
{
  require_ok(pk_solver_set_pattern(h, a->n, a->nnz, a->irow, a->jcol), "pk_solver_set_pattern");
  require_ok(pk_solver_set_values(h, a->val), "pk_solver_set_values");
  require_ok(pk_solver_factorize(h), "pk_solver_factorize");
  memcpy(x, b, (size_t)a->n * sizeof *x);
  require_ok(pk_solver_solve(h, x), "pk_solver_solve");
}

/* ||A x - b|| / ||b|| with h's current matrix.
 *   h (in) handle; x, b (in) (n); work (tmp) (n) */
static double relative_residual(const pk_solver *h, int64_t n, const double *x, const double *b,
                                double *work)
{
  require_ok(pk_solver_matvec(h, x, work), "pk_solver_matvec");
  return norm2_diff(n, work, b) / norm2(n, b);
}

/* b = A x_exact for a random x_exact, with a UMFPACK handle's matvec.
 *   t (inout) test data (a set); h (inout) handle holding a's pattern and values */
static void make_rhs(test_data *t, pk_solver *h)
{
  rng_stream r = {777};
  for (pk_idx i = 0; i < t->a.n; ++i) t->x_exact[i] = 2.0 * rng_uniform(&r) - 1.0;
  require_ok(pk_solver_set_pattern(h, t->a.n, t->a.nnz, t->a.irow, t->a.jcol),
             "pk_solver_set_pattern");
  require_ok(pk_solver_set_values(h, t->a.val), "pk_solver_set_values");
  require_ok(pk_solver_matvec(h, t->x_exact, t->b), "pk_solver_matvec");
}

/* Write or compare MUMPS's solution with a file of another run (options --write-x/--compare-x).
 *   t (inout) test data with x_mumps; o (in) options */
static void exchange_solution(test_data *t, const options *o)
{
  int64_t n = t->a.n;
  if (o->write_x) {
    FILE *f = fopen(o->write_x, "wb");
    if (!f || fwrite(t->x_mumps, sizeof(double), (size_t)n, f) != (size_t)n) {
      fprintf(stderr, "*ERROR in test_solver_stokes: cannot write %s\n", o->write_x);
      pk_abort(1);
    }
    fclose(f);
  }
  if (o->compare_x) {
    FILE *f = fopen(o->compare_x, "rb");
    if (!f || fread(t->work, sizeof(double), (size_t)n, f) != (size_t)n) {
      fprintf(stderr, "*ERROR in test_solver_stokes: cannot read %s\n", o->compare_x);
      pk_abort(1);
    }
    fclose(f);
    check_close(&t->log, "MUMPS x on this run vs x of the 1-rank run, ||dx||/||x||",
                norm2_diff(n, t->x_mumps, t->work) / norm2(n, t->work), 0.0, agreement_tolerance);
  }
}

/* The full set of checks (see the file header).
 *   t (inout) test data, base matrix built; o (in) options */
static void run_checks(test_data *t, const options *o)
{
  const int64_t n = t->a.n;
  pk_solver *umf = NULL, *mumps = NULL;
  pk_solver_stats s;
  require_ok(pk_solver_new(PK_SOLVER_UMFPACK, 0, &umf), "pk_solver_new(UMFPACK)");
  make_rhs(t, umf);
  printf("matrix: n = %lld unknowns, %lld COO triplets\n", (long long)n, (long long)t->a.nnz);

  factor_and_solve(umf, &t->a, t->b, t->x_umf);
  check_close(&t->log, "UMFPACK residual ||Ax-b||/||b||",
              relative_residual(umf, n, t->x_umf, t->b, t->work), 0.0, residual_tolerance);

  require_ok(pk_solver_new(PK_SOLVER_MUMPS, 0, &mumps), "pk_solver_new(MUMPS)");
  factor_and_solve(mumps, &t->a, t->b, t->x_mumps);
  check_close(&t->log, "MUMPS residual ||Ax-b||/||b||",
              relative_residual(mumps, n, t->x_mumps, t->b, t->work), 0.0, residual_tolerance);
  check_close(&t->log, "MUMPS vs UMFPACK ||x_m - x_u||/||x_u||",
              norm2_diff(n, t->x_mumps, t->x_umf) / norm2(n, t->x_umf), 0.0,
              agreement_tolerance);
  require_ok(pk_solver_get_stats(mumps, &s), "pk_solver_get_stats");
  check_true(&t->log, "MUMPS ordering from INFOG(7) is PK_ORDER_METIS", s.ordering,
             PK_ORDER_METIS, s.ordering == PK_ORDER_METIS);
  check_true(&t->log, "MUMPS stats nprocs", s.nprocs, o->nprocs, s.nprocs == o->nprocs);
  check_true(&t->log, "MUMPS nnz_factors > nnz(A)", s.nnz_factors, s.nnz, s.nnz_factors > s.nnz);
  exchange_solution(t, o);

  /* same pattern (same COO order), new values: the analysis is reused */
  stokes_params p2 = base_params(o->m, o->q1);
  p2.conv = 45.0;
  p2.alpha = 0.2;
  coo_matrix a2;
  if (stokes_build(&p2, &a2)) { fprintf(stderr, "*ERROR in test_solver_stokes: no memory\n"); pk_abort(1); }
  factor_and_solve(mumps, &a2, t->b, t->x_mumps);
  require_ok(pk_solver_get_stats(mumps, &s), "pk_solver_get_stats");
  check_true(&t->log, "same pattern, new values: MUMPS n_analysis stays 1", s.n_analysis, 1,
             s.n_analysis == 1);
  check_true(&t->log, "same pattern, new values: MUMPS n_factor", s.n_factor, 2, s.n_factor == 2);
  check_close(&t->log, "MUMPS residual with the new values",
              relative_residual(mumps, n, t->x_mumps, t->b, t->work), 0.0, residual_tolerance);
  factor_and_solve(umf, &a2, t->b, t->x_umf);
  require_ok(pk_solver_get_stats(umf, &s), "pk_solver_get_stats");
  check_true(&t->log, "same pattern, new values: UMFPACK n_analysis stays 1", s.n_analysis, 1,
             s.n_analysis == 1);
  check_close(&t->log, "new values: MUMPS vs UMFPACK ||x_m - x_u||/||x_u||",
              norm2_diff(n, t->x_mumps, t->x_umf) / norm2(n, t->x_umf), 0.0,
              agreement_tolerance);
  coo_free(&a2);

  /* changed pattern (two more entries, A(1,n) and A(n,1)): a new analysis */
  stokes_params p3 = base_params(o->m, o->q1);
  coo_matrix a3;
  const double corner_value = 0.5;
  if (stokes_build(&p3, &a3) || coo_add_corner_coupling(&a3, corner_value)) { fprintf(stderr, "*ERROR in test_solver_stokes: no memory\n"); pk_abort(1); }
  factor_and_solve(mumps, &a3, t->b, t->x_mumps);
  require_ok(pk_solver_get_stats(mumps, &s), "pk_solver_get_stats");
  check_true(&t->log, "changed pattern: MUMPS n_analysis", s.n_analysis, 2, s.n_analysis == 2);
  check_close(&t->log, "changed pattern: MUMPS residual",
              relative_residual(mumps, n, t->x_mumps, t->b, t->work), 0.0, residual_tolerance);
  factor_and_solve(umf, &a3, t->b, t->x_umf);
  check_close(&t->log, "changed pattern: MUMPS vs UMFPACK ||x_m - x_u||/||x_u||",
              norm2_diff(n, t->x_mumps, t->x_umf) / norm2(n, t->x_umf), 0.0,
              agreement_tolerance);
  coo_free(&a3);
  require_ok(pk_solver_get_stats(mumps, &s), "pk_solver_get_stats");
  printf("MUMPS stats: analyses %d, factorisations %d, solves %d, t_ordering %.4f s, "
         "t_analysis %.4f s, t_factor %.4f s, t_solve %.4f s, nnz %lld, nnz_factors %lld, "
         "mem_factor %lld B\n", s.n_analysis, s.n_factor, s.n_solve, s.t_ordering, s.t_analysis,
         s.t_factor, s.t_solve, (long long)s.nnz, (long long)s.nnz_factors,
         (long long)s.mem_factor);
  pk_solver_free(mumps);

  /* workspace retry: a nearly unstabilised system (alpha 1e-4) on a 16 x 16 grid has delayed
   * pivots, so MUMPS's workspace estimate plus ICNTL(14) = 1 % is too small (measured: INFOG(1)
   * = -9 on 1 and on 2 ranks); the retries with ICNTL(14) doubled must recover */
  stokes_params p4 = base_params(WORKSPACE_GRID, 0);
  p4.alpha = 1.0e-4;
  p4.delta = 0.0;
  coo_matrix a4;
  if (stokes_build(&p4, &a4)) { fprintf(stderr, "*ERROR in test_solver_stokes: no memory\n"); pk_abort(1); }
  const int64_t n4 = a4.n;
  require_ok(pk_solver_set_pattern(umf, a4.n, a4.nnz, a4.irow, a4.jcol), "pk_solver_set_pattern");
  require_ok(pk_solver_set_values(umf, a4.val), "pk_solver_set_values");
  require_ok(pk_solver_matvec(umf, t->x_exact, t->b), "pk_solver_matvec");  /* b(1:n4) */
  require_ok(pk_solver_new(PK_SOLVER_MUMPS, 0, &mumps), "pk_solver_new(MUMPS)");
  require_ok(pk_solver_set_workspace_percent(mumps, TINY_WORKSPACE_PERCENT),
             "pk_solver_set_workspace_percent");
  factor_and_solve(mumps, &a4, t->b, t->x_mumps);
  int32_t percent = pk_solver_workspace_percent(mumps);
  check_true(&t->log, "workspace retry: ICNTL(14) grew from the tiny start (percent)", percent,
             TINY_WORKSPACE_PERCENT, percent > TINY_WORKSPACE_PERCENT);
  check_close(&t->log, "workspace retry: MUMPS residual",
              relative_residual(mumps, n4, t->x_mumps, t->b, t->work), 0.0, residual_tolerance);
  factor_and_solve(umf, &a4, t->b, t->x_umf);
  check_close(&t->log, "workspace retry: MUMPS vs UMFPACK ||x_m - x_u||/||x_u||",
              norm2_diff(n4, t->x_mumps, t->x_umf) / norm2(n4, t->x_umf), 0.0,
              agreement_tolerance);
  coo_free(&a4);
  pk_solver_free(mumps);
  pk_solver_free(umf);
}

/* Factorisation times of MUMPS (and UMFPACK) on the base matrix (option --bench).
 *   t (inout) test data, base matrix built; o (in) options */
static void run_bench(test_data *t, const options *o)
{
  pk_solver *umf = NULL, *mumps = NULL;
  pk_solver_stats s;
  const int64_t n = t->a.n;
  require_ok(pk_solver_new(PK_SOLVER_UMFPACK, 0, &umf), "pk_solver_new(UMFPACK)");
  make_rhs(t, umf);
  require_ok(pk_solver_new(PK_SOLVER_MUMPS, 0, &mumps), "pk_solver_new(MUMPS)");
  factor_and_solve(mumps, &t->a, t->b, t->x_mumps);
  require_ok(pk_solver_factorize(mumps), "pk_solver_factorize");  /* a second, warm one */
  require_ok(pk_solver_get_stats(mumps, &s), "pk_solver_get_stats");
  printf("BENCH MUMPS n=%lld nnz=%lld nprocs=%d: ordering %.3f s, analysis %.3f s, "
         "factorisation %.3f s (mean of 2), solve %.3f s, nnz_factors %lld, mem_factor %lld MB\n",
         (long long)n, (long long)s.nnz, s.nprocs, s.t_ordering, s.t_analysis, s.t_factor / 2,
         s.t_solve, (long long)s.nnz_factors, (long long)(s.mem_factor / 1000000));
  check_close(&t->log, "bench: MUMPS residual",
              relative_residual(mumps, n, t->x_mumps, t->b, t->work), 0.0, residual_tolerance);
  if (o->umfpack_in_bench) {
    factor_and_solve(umf, &t->a, t->b, t->x_umf);
    require_ok(pk_solver_get_stats(umf, &s), "pk_solver_get_stats");
    printf("BENCH UMFPACK n=%lld: analysis %.3f s, factorisation %.3f s, solve %.3f s, "
           "nnz_factors %lld, mem_factor %lld MB\n", (long long)n, s.t_analysis, s.t_factor,
           s.t_solve, (long long)s.nnz_factors, (long long)(s.mem_factor / 1000000));
    check_close(&t->log, "bench: MUMPS vs UMFPACK ||x_m - x_u||/||x_u||",
                norm2_diff(n, t->x_mumps, t->x_umf) / norm2(n, t->x_umf), 0.0,
                agreement_tolerance);
  }
  printf("peak memory (VmHWM) rank 0: %lld MB\n", (long long)(pk_peak_memory() / 1000000));
  pk_solver_free(mumps);
  pk_solver_free(umf);
}

/* Rank 0 runs the checks (or the benchmark); ranks > 0 serve MUMPS in pk_worker_loop.
 *   argc, argv (in) command line, see the file header */
int main(int argc, char **argv)
{
  int32_t rank = 0, size = 1;
  require_ok(pk_parallel_init(&rank, &size), "pk_parallel_init");
  if (rank > 0) {
    int rc = pk_worker_loop();
    pk_parallel_finalize();
    return rc;
  }
  options o;
  parse_options(argc, argv, &o);
  test_data t;
  memset(&t, 0, sizeof t);
  stokes_params p = base_params(o.m, o.q1);
  if (stokes_build(&p, &t.a)) { fprintf(stderr, "*ERROR in test_solver_stokes: no memory\n"); pk_abort(1); }
  size_t bytes = (size_t)t.a.n * sizeof(double);
  t.x_exact = malloc(bytes); t.b = malloc(bytes); t.x_umf = malloc(bytes);
  t.x_mumps = malloc(bytes); t.work = malloc(bytes);
  if (!t.x_exact || !t.b || !t.x_umf || !t.x_mumps || !t.work) {
    fprintf(stderr, "*ERROR in test_solver_stokes: no memory\n");
    pk_abort(1);
  }
  if (o.bench) run_bench(&t, &o);
  else run_checks(&t, &o);
  int status = check_summary(&t.log, "test_solver_stokes");
  coo_free(&t.a);
  free(t.x_exact); free(t.b); free(t.x_umf); free(t.x_mumps); free(t.work);
  pk_parallel_finalize();
  return status;
}
