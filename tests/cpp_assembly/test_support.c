/* test_support.c -- see test_support.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "test_support.h"

/* Print and count one tolerance check.
 *   log       (inout) counts
 *   what      (in)    what is checked (and the reference's origin)
 *   measured  (in)    measured value
 *   reference (in)    expected value
 *   tolerance (in)    largest accepted |measured - reference| */
int check_close(check_log *log, const char *what, double measured, double reference,
                double tolerance)
{
  double err = fabs(measured - reference);
  int ok = err <= tolerance;  /* false for NaN */
  printf("%s %s: measured %.6e, reference %.6e, tolerance %.1e\n", ok ? "PASS" : "FAIL", what,
         measured, reference, tolerance);
  if (ok) log->passed += 1; else log->failed += 1;
  return ok;
}

/* Print and count one integer condition.
 *   log       (inout) counts
 *   what      (in)    what is checked
 *   measured  (in)    measured value
 *   reference (in)    expected value (or bound)
 *   passed    (in)    result of the comparison made by the caller */
int check_true(check_log *log, const char *what, long long measured, long long reference,
               int passed)
{
  printf("%s %s: measured %lld, reference %lld\n", passed ? "PASS" : "FAIL", what, measured,
         reference);
  if (passed) log->passed += 1; else log->failed += 1;
  return passed;
}

/* Print "program: N passed, N failed" and return the exit code.
 *   log     (in) counts
 *   program (in) name printed before the counts */
int check_summary(const check_log *log, const char *program)
{
  printf("%s: %d passed, %d failed\n", program, log->passed, log->failed);
  return log->failed == 0 && log->passed > 0 ? 0 : 1;
}

/* splitmix64 step: next 64 random bits of r.
 *   r (inout) stream */
static uint64_t rng_next(rng_stream *r)
{
  uint64_t z = (r->state += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/* Next double of r, uniform in [0, 1).
 *   r (inout) stream */
double rng_uniform(rng_stream *r)
{
  const double two_to_minus_53 = 1.0 / 9007199254740992.0;
  return (double)(rng_next(r) >> 11) * two_to_minus_53;
}

/* Next integer of r, uniform in 0..bound-1 (bound >= 1).
 *   r (inout) stream; bound (in) number of values */
int64_t rng_below(rng_stream *r, int64_t bound)
{
  return (int64_t)(rng_next(r) % (uint64_t)bound);
}

/* Triplets being collected, with room for `capacity`. */
typedef struct {
  coo_matrix *a;
  pk_idx capacity;
} coo_builder;

/* Append the entry (row, col) = value as two duplicate triplets (0.25 and 0.75 of it).
 *   b (inout) builder with room; row, col (in) 1-based; value (in) entry of A */
static void add_split(coo_builder *b, pk_idx row, pk_idx col, double value)
{
  const double first_share = 0.25;
  coo_matrix *a = b->a;
  a->irow[a->nnz] = row; a->jcol[a->nnz] = col; a->val[a->nnz] = first_share * value; a->nnz++;
  a->irow[a->nnz] = row; a->jcol[a->nnz] = col; a->val[a->nnz] = value - first_share * value;
  a->nnz++;
}

/* 1-based equation of component c (0 u, 1 v, 2 p) at node (i, j) of the m x m grid.
 *   m (in) grid size; i, j (in) 0-based node position; c (in) component */
static pk_idx dof(int m, int i, int j, int c)
{
  return (pk_idx)3 * ((pk_idx)j * m + i) + c + 1;
}

/* Add the rows of node (i, j) in the 5-point variant: momentum u, v and continuity p.
 *   b (inout) builder; p (in) parameters; i, j (in) 0-based node position */
static void add_node(coo_builder *b, const stokes_params *p, int i, int j)
{
  const int m = p->m;
  const double h = 1.0 / (m + 1);
  const double lap_diag = 4.0 / (h * h), lap_off = -1.0 / (h * h);
  const double half_over_h = 0.5 / h;
  const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
  for (int c = 0; c < 2; ++c) {
    pk_idx row = dof(m, i, j, c);
    add_split(b, row, row, lap_diag);
    for (int q = 0; q < 4; ++q) {
      int ni = i + di[q], nj = j + dj[q];
      if (ni < 0 || nj < 0 || ni >= m || nj >= m) continue;
      double conv = p->conv * half_over_h * di[q];        /* conv * du/dx, central */
      add_split(b, row, dof(m, ni, nj, c), lap_off + conv);
      double grad = c == 0 ? half_over_h * di[q] : half_over_h * dj[q];
      if (grad != 0.0) {
        add_split(b, row, dof(m, ni, nj, 2), grad);          /* G: dp/dx or dp/dy   */
        add_split(b, dof(m, ni, nj, 2), row, grad);          /* G^T in the p rows   */
      }
    }
  }
  pk_idx prow = dof(m, i, j, 2);
  add_split(b, prow, prow, -(4.0 * p->alpha + p->delta));
  for (int q = 0; q < 4; ++q) {
    int ni = i + di[q], nj = j + dj[q];
    if (ni < 0 || nj < 0 || ni >= m || nj >= m) continue;
    add_split(b, prow, dof(m, ni, nj, 2), p->alpha);
  }
}

/* Add the rows of node (i, j) in the Q1/Q1-like variant: every node of the 3 x 3 neighbourhood
 * couples with a full 3 x 3 block (u, v, p).
 *   b (inout) builder; p (in) parameters; i, j (in) 0-based node position */
static void add_node_q1(coo_builder *b, const stokes_params *p, int i, int j)
{
  const int m = p->m;
  const double h = 1.0 / (m + 1);
  const double stencil_diag = 8.0 / 3.0, stencil_off = -1.0 / 3.0;
  const double weight[3] = {1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0};  /* (1, 4, 1)/6 across */
  const double uv_coupling = 0.05;
  const double half_over_h = 0.5 / h;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      int ni = i + di, nj = j + dj;
      if (ni < 0 || nj < 0 || ni >= m || nj >= m) continue;
      int centre = di == 0 && dj == 0;
      double lap = (centre ? stencil_diag : stencil_off) / (h * h);
      double conv = p->conv * half_over_h * di * weight[dj + 1];
      double gx = half_over_h * di * weight[dj + 1];   /* dp/dx */
      double gy = half_over_h * dj * weight[di + 1];   /* dp/dy */
      double uv = uv_coupling * di * dj / (h * h);     /* small, symmetric coupling  */
      pk_idx u = dof(m, i, j, 0), v = dof(m, i, j, 1), pr = dof(m, i, j, 2);
      pk_idx nu = dof(m, ni, nj, 0), nv = dof(m, ni, nj, 1), np = dof(m, ni, nj, 2);
      add_split(b, u, nu, lap + conv);
      add_split(b, u, nv, uv);
      add_split(b, u, np, gx);
      add_split(b, v, nu, uv);
      add_split(b, v, nv, lap + conv);
      add_split(b, v, np, gy);
      add_split(b, pr, nu, -gx);   /* G^T: entry (p_ij, u_n) = G(u_n, p_ij) = -gx by symmetry */
      add_split(b, pr, nv, -gy);
      add_split(b, pr, np, centre ? -(p->alpha * stencil_diag + p->delta)
                                  : -p->alpha * stencil_off);
    }
}

/* Build the Stokes-like matrix of p (see test_support.h) as shuffled COO triplets.
 *   p (in) parameters; out (out) matrix, arrays malloc'd (free with coo_free)
 * Returns 0, or 1 when out of memory. */
int stokes_build(const stokes_params *p, coo_matrix *out)
{
  const pk_idx per_node_max = p->q1 ? 2 * 9 * 9 : 2 * (2 * (1 + 4 + 4 + 4 + 1) + (1 + 4));
  pk_idx nodes = (pk_idx)p->m * p->m;
  coo_builder b = {out, per_node_max * nodes};
  out->n = 3 * nodes;
  out->nnz = 0;
  out->irow = malloc((size_t)b.capacity * sizeof *out->irow);
  out->jcol = malloc((size_t)b.capacity * sizeof *out->jcol);
  out->val = malloc((size_t)b.capacity * sizeof *out->val);
  if (!out->irow || !out->jcol || !out->val) return 1;
  for (int j = 0; j < p->m; ++j)
    for (int i = 0; i < p->m; ++i) {
      if (p->q1) add_node_q1(&b, p, i, j);
      else add_node(&b, p, i, j);
    }
  /* Fisher-Yates shuffle of the triplet order */
  rng_stream r = {p->seed};
  for (pk_idx k = out->nnz - 1; k > 0; --k) {
    pk_idx q = (pk_idx)rng_below(&r, (int64_t)k + 1);
    pk_idx ti = out->irow[k], tj = out->jcol[k];
    double tv = out->val[k];
    out->irow[k] = out->irow[q]; out->jcol[k] = out->jcol[q]; out->val[k] = out->val[q];
    out->irow[q] = ti; out->jcol[q] = tj; out->val[q] = tv;
  }
  return 0;
}

/* Append A(1,n) = A(n,1) = value as two triplets (changes the pattern).
 *   a (inout) matrix, arrays grown; value (in) entry value
 * Returns 0, or 1 when out of memory. */
int coo_add_corner_coupling(coo_matrix *a, double value)
{
  const pk_idx added = 2;
  pk_idx *irow = realloc(a->irow, (size_t)(a->nnz + added) * sizeof *irow);
  if (irow) a->irow = irow;
  pk_idx *jcol = realloc(a->jcol, (size_t)(a->nnz + added) * sizeof *jcol);
  if (jcol) a->jcol = jcol;
  double *val = realloc(a->val, (size_t)(a->nnz + added) * sizeof *val);
  if (val) a->val = val;
  if (!irow || !jcol || !val) return 1;
  a->irow[a->nnz] = 1;    a->jcol[a->nnz] = a->n; a->val[a->nnz] = value;
  a->irow[a->nnz + 1] = a->n; a->jcol[a->nnz + 1] = 1; a->val[a->nnz + 1] = value;
  a->nnz += added;
  return 0;
}

/* Free the arrays of a and leave it empty.
 *   a (inout) matrix */
void coo_free(coo_matrix *a)
{
  free(a->irow); free(a->jcol); free(a->val);
  a->irow = a->jcol = NULL; a->val = NULL;
  a->n = a->nnz = 0;
}

/* Euclidean norm of x.
 *   n (in) length; x (in) (n) vector */
double norm2(int64_t n, const double *x)
{
  double s = 0.0;
  for (int64_t i = 0; i < n; ++i) s += x[i] * x[i];
  return sqrt(s);
}

/* Euclidean norm of x - y.
 *   n (in) length; x, y (in) (n) vectors */
double norm2_diff(int64_t n, const double *x, const double *y)
{
  double s = 0.0;
  for (int64_t i = 0; i < n; ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
  return sqrt(s);
}
