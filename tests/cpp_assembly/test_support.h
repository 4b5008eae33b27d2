/* test_support.h -- helpers of the cpp_assembly tests: a check log, a deterministic random
 * generator, and a stabilised-Stokes-like saddle-point test matrix in COO form. */
#ifndef PK_TEST_SUPPORT_H
#define PK_TEST_SUPPORT_H

#include <stdint.h>
#include "pakfsi_c.h"

/* Counts of passed and failed checks of one test program. */
typedef struct {
  int passed;
  int failed;
} check_log;

/* Print one check line (what, measured, reference, tolerance) and count it.
 * Passes when |measured - reference| <= tolerance. Returns 1 on pass. */
int check_close(check_log *log, const char *what, double measured, double reference,
                double tolerance);
/* Print one check line for an integer condition and count it. Returns 1 on pass. */
int check_true(check_log *log, const char *what, long long measured, long long reference,
               int passed);
/* Print the summary line "N passed, N failed"; returns the exit code (0 when none failed). */
int check_summary(const check_log *log, const char *program);

/* Deterministic pseudo-random stream (splitmix64). */
typedef struct {
  uint64_t state;
} rng_stream;
/* Next double, uniform in [0, 1). */
double rng_uniform(rng_stream *r);
/* Next integer, uniform in 0..bound-1. */
int64_t rng_below(rng_stream *r, int64_t bound);

/* A matrix as COO triplets, 1-based (the form pk_solver_set_pattern takes). */
typedef struct {
  pk_idx  n, nnz;
  pk_idx *irow, *jcol;
  double *val;
} coo_matrix;

/* Parameters of the Stokes-like matrix on an m x m grid of interior nodes, spacing h = 1/(m+1),
 * unknowns (u, v, p) per node (n = 3 m^2), zero Dirichlet values outside the grid:
 *   [ K   G ] with K = -Laplace_h (5-point) + conv * d/dx (central), on u and v,
 *   [ G^T -C]      G = central-difference gradient, C = alpha (5-point stencil, unscaled)
 *                  + delta I (negative-definite pressure block: PSPG-like stabilisation).
 * Every entry is split into two duplicate triplets and the triplet order is shuffled with `seed`
 * (same seed, m and q1: same COO pattern in the same order). */
typedef struct {
  int      m;
  double   conv, alpha, delta;
  uint64_t seed;
  int      q1;  /* 1: Q1/Q1-like pattern instead: 9-point stencils and full 3 x 3 nodal blocks
                 * (K: 8/3, -1/3 stencil / h^2 plus a small u-v coupling, G: x-difference with
                 * (1, 4, 1)/6 weights in y, C: alpha (8/3, -1/3 stencil) + delta I) */
} stokes_params;

/* Build the matrix (allocates out's arrays; returns 0, or 1 when out of memory). */
int  stokes_build(const stokes_params *p, coo_matrix *out);
/* Append the two triplets (1, n) and (n, 1) with value `value` (a pattern change); returns 0, or
 * 1 when out of memory. */
int  coo_add_corner_coupling(coo_matrix *a, double value);
void coo_free(coo_matrix *a);

/* 2-norm of a vector of length n. */
double norm2(int64_t n, const double *x);
/* 2-norm of x - y. */
double norm2_diff(int64_t n, const double *x, const double *y);

#endif
