/* test_coo_csr.c -- COO -> CSR assembly through the public API: random triplets with many
 * duplicates in random order against a dense reference sum (summed in the same COO order, so
 * equal to 1e-15 relative), a second set of values through the same map, and the input checks
 * (out-of-range index, n < 1) with their error codes and texts. Then the CSR route: the CSR read
 * back (pk_solver_get_csr) and given to a new handle (pk_solver_set_csr) with CSR-order values
 * equals the dense reference (1e-15 relative, as the COO route); the same CSR set again keeps the analysis (n_analysis 1,
 * n_pattern_kept 1) and the solve after the kept analysis equals a fresh handle's solve to 1e-12
 * relative; unsorted columns and a bad row_ptr are rejected with PK_ERR_INPUT and a text naming
 * the row. No MPI needed (UMFPACK handles). Exit 0 when every check passes. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "pakfsi_c.h"
#include "test_support.h"

enum { ORDER = 40, TRIPLETS = 4000, ERROR_TEXT = 512 };
/* Relative tolerance of the brief for the assembled sums. */
static const double sum_tolerance = 1.0e-15;

/* Random triplets on an ORDER x ORDER matrix, few distinct positions (many duplicates).
 *   r (inout) random stream; irow, jcol (out) (TRIPLETS) 1-based; vals (out) (TRIPLETS) */
static void random_triplets(rng_stream *r, pk_idx *irow, pk_idx *jcol, double *vals)
{
  const int band = 3;  /* |i - j| <= band, plus a few far entries */
  for (int k = 0; k < TRIPLETS; ++k) {
    int i = (int)rng_below(r, ORDER);
    int j = k % 7 == 0 ? (int)rng_below(r, ORDER) : i + (int)rng_below(r, 2 * band + 1) - band;
    if (j < 0) j = 0;
    if (j >= ORDER) j = ORDER - 1;
    irow[k] = i + 1;
    jcol[k] = j + 1;
    vals[k] = 2.0 * rng_uniform(r) - 1.0;
  }
}

/* Dense sum of the triplets, in COO order; returns the number of distinct positions.
 *   irow, jcol, vals (in) (TRIPLETS); dense (out) (ORDER*ORDER) row-major; seen (tmp) */
static int dense_reference(const pk_idx *irow, const pk_idx *jcol, const double *vals,
                           double *dense, int *seen)
{
  int distinct = 0;
  memset(dense, 0, ORDER * ORDER * sizeof *dense);
  memset(seen, 0, ORDER * ORDER * sizeof *seen);
  for (int k = 0; k < TRIPLETS; ++k) {
    int at = (int)(irow[k] - 1) * ORDER + (int)(jcol[k] - 1);
    dense[at] += vals[k];
    if (!seen[at]) { seen[at] = 1; ++distinct; }
  }
  return distinct;
}

/* Largest |A - dense| / max|dense| with A read column by column through pk_solver_matvec.
 *   h (in) handle with pattern and values; dense (in) reference */
static double assembled_error(const pk_solver *h, const double *dense)
{
  double e[ORDER], col[ORDER], worst = 0.0, scale = 0.0;
  for (int q = 0; q < ORDER * ORDER; ++q) scale = fmax(scale, fabs(dense[q]));
  for (int j = 0; j < ORDER; ++j) {
    for (int i = 0; i < ORDER; ++i) e[i] = i == j ? 1.0 : 0.0;
    if (pk_solver_matvec(h, e, col) != PK_OK) return INFINITY;
    for (int i = 0; i < ORDER; ++i) worst = fmax(worst, fabs(col[i] - dense[i * ORDER + j]));
  }
  return worst / scale;
}

/* Check that the last error text contains `needle`: printed and counted.
 *   log (inout) counts; what (in) what is checked; needle (in) expected substring */
static void check_text(check_log *log, const char *what, const char *needle)
{
  char text[ERROR_TEXT];
  pk_last_error(text, ERROR_TEXT);
  int ok = strstr(text, needle) != NULL;
  printf("%s %s: text \"%s\", must contain \"%s\"\n", ok ? "PASS" : "FAIL", what, text, needle);
  if (ok) log->passed += 1; else log->failed += 1;
}

/* Solve A x = b with a new UMFPACK handle given the CSR arrays; x (out) (ORDER).
 *   row_ptr, col_idx, vals (in) 1-based CSR with values; b (in); x (out)
 * Returns the return code of the first failing call, PK_OK otherwise. */
static int fresh_solve(const pk_idx *row_ptr, const pk_idx *col_idx, const double *vals,
                       const double *b, double *x)
{
  pk_solver *h = NULL;
  int rc = pk_solver_new(PK_SOLVER_UMFPACK, 0, &h);
  if (rc == PK_OK) rc = pk_solver_set_csr(h, ORDER, row_ptr[ORDER] - 1, row_ptr, col_idx);
  if (rc == PK_OK) rc = pk_solver_set_values(h, vals);
  if (rc == PK_OK) rc = pk_solver_factorize(h);
  memcpy(x, b, ORDER * sizeof *x);
  if (rc == PK_OK) rc = pk_solver_solve(h, x);
  pk_solver_free(h);
  return rc;
}

/* The CSR route of the file header, from the COO handle h (pattern and values set).
 *   log (inout) counts; h (in) COO handle; dense (in) its dense reference */
static void check_csr_route(check_log *log, const pk_solver *h, const double *dense)
{
  static pk_idx row_ptr[ORDER + 1], col_idx[ORDER * ORDER];
  static double vals[ORDER * ORDER], shifted[ORDER * ORDER];
  double b[ORDER], x_kept[ORDER], x_fresh[ORDER], worst = 0.0, scale = 0.0;
  pk_solver_stats s;
  pk_solver *c = NULL;
  pk_solver_get_stats(h, &s);
  int rc = pk_solver_get_csr(h, row_ptr, col_idx, vals);
  check_true(log, "get_csr returns PK_OK", rc, PK_OK, rc == PK_OK);
  pk_idx nnz = (pk_idx)s.nnz;
  pk_solver_new(PK_SOLVER_UMFPACK, 0, &c);
  rc = pk_solver_set_csr(c, ORDER, nnz, row_ptr, col_idx);
  check_true(log, "set_csr on the CSR read back returns PK_OK", rc, PK_OK, rc == PK_OK);
  pk_solver_set_values(c, vals);
  check_close(log, "CSR route vs dense sums, max error / max |A|", assembled_error(c, dense), 0.0,
              sum_tolerance);
  /* diagonally dominant values on the same pattern for the factorisations: first A + 2n I,
   * then, after the same CSR is set again, A + 4n I */
  for (int r = 0; r < ORDER; ++r)
    for (pk_idx q = row_ptr[r] - 1; q < row_ptr[r + 1] - 1; ++q) {
      shifted[q] = vals[q] + (col_idx[q] == r + 1 ? 2.0 * ORDER : 0.0);
      vals[q] += col_idx[q] == r + 1 ? 4.0 * ORDER : 0.0;
    }
  for (int i = 0; i < ORDER; ++i) b[i] = 1.0 + 0.1 * i;
  pk_solver_set_values(c, shifted);
  rc = pk_solver_factorize(c);
  rc = rc == PK_OK ? pk_solver_set_csr(c, ORDER, nnz, row_ptr, col_idx) : rc;
  rc = rc == PK_OK ? pk_solver_set_values(c, vals) : rc;
  rc = rc == PK_OK ? pk_solver_factorize(c) : rc;
  memcpy(x_kept, b, sizeof b);
  rc = rc == PK_OK ? pk_solver_solve(c, x_kept) : rc;
  check_true(log, "factorise, same CSR again, factorise, solve: PK_OK", rc, PK_OK, rc == PK_OK);
  pk_solver_get_stats(c, &s);
  check_true(log, "same CSR set again keeps the analysis: n_analysis", s.n_analysis, 1,
             s.n_analysis == 1);
  check_true(log, "same CSR set again keeps the analysis: n_pattern_kept", s.n_pattern_kept, 1,
             s.n_pattern_kept == 1);
  rc = fresh_solve(row_ptr, col_idx, vals, b, x_fresh);
  check_true(log, "fresh handle solve: PK_OK", rc, PK_OK, rc == PK_OK);
  for (int i = 0; i < ORDER; ++i) {
    worst = fmax(worst, fabs(x_kept[i] - x_fresh[i]));
    scale = fmax(scale, fabs(x_fresh[i]));
  }
  check_close(log, "solution after the kept analysis vs fresh analysis, max error / max |x|",
              worst / scale, 0.0, 1.0e-12);
  /* input checks of set_csr */
  pk_idx saved = col_idx[1];
  col_idx[1] = col_idx[0];
  rc = pk_solver_set_csr(c, ORDER, nnz, row_ptr, col_idx);
  check_true(log, "repeated column gives PK_ERR_INPUT", rc, PK_ERR_INPUT, rc == PK_ERR_INPUT);
  check_text(log, "repeated column: the text names the row", "row 1 (1-based): columns not strictly");
  col_idx[1] = saved;
  row_ptr[0] = 0;
  rc = pk_solver_set_csr(c, ORDER, nnz, row_ptr, col_idx);
  check_true(log, "row_ptr(1) = 0 gives PK_ERR_INPUT", rc, PK_ERR_INPUT, rc == PK_ERR_INPUT);
  check_text(log, "row_ptr(1) = 0: the text says so", "must be 1 and nnz+1");
  row_ptr[0] = 1;
  pk_solver_free(c);
}

/* Run the checks of the file header on UMFPACK handles (no MPI). */
int main(void)
{
  check_log log = {0, 0};
  static pk_idx irow[TRIPLETS], jcol[TRIPLETS];
  static double vals[TRIPLETS], dense[ORDER * ORDER];
  static int seen[ORDER * ORDER];
  rng_stream r = {2024};
  pk_solver *h = NULL;
  pk_solver_stats s;
  if (pk_solver_new(PK_SOLVER_UMFPACK, 0, &h) != PK_OK) {
    fprintf(stderr, "*ERROR in test_coo_csr: pk_solver_new failed\n");
    return 1;
  }
  random_triplets(&r, irow, jcol, vals);
  int distinct = dense_reference(irow, jcol, vals, dense, seen);
  int rc = pk_solver_set_pattern(h, ORDER, TRIPLETS, irow, jcol);
  check_true(&log, "set_pattern on valid triplets returns PK_OK", rc, PK_OK, rc == PK_OK);
  pk_solver_get_stats(h, &s);
  check_true(&log, "CSR nnz = distinct (row, col) pairs of the dense reference", s.nnz, distinct,
             s.nnz == distinct);
  pk_solver_set_values(h, vals);
  check_close(&log, "CSR sums vs dense sums (COO order), max error / max |A|",
              assembled_error(h, dense), 0.0, sum_tolerance);

  /* new values through the same map, no new pattern */
  for (int k = 0; k < TRIPLETS; ++k) vals[k] = 3.0 * rng_uniform(&r) - 1.0;
  dense_reference(irow, jcol, vals, dense, seen);
  pk_solver_set_values(h, vals);
  check_close(&log, "second values through the map vs dense sums, max error / max |A|",
              assembled_error(h, dense), 0.0, sum_tolerance);

  /* input checks: 0-based slip, index beyond n, n < 1 */
  pk_idx saved = irow[4];
  irow[4] = 0;
  rc = pk_solver_set_pattern(h, ORDER, TRIPLETS, irow, jcol);
  check_true(&log, "row index 0 gives PK_ERR_INPUT", rc, PK_ERR_INPUT, rc == PK_ERR_INPUT);
  check_text(&log, "row index 0: the text names the entry", "COO entry 5 (1-based)");
  irow[4] = saved;
  jcol[TRIPLETS - 1] = ORDER + 1;
  rc = pk_solver_set_pattern(h, ORDER, TRIPLETS, irow, jcol);
  check_true(&log, "column index n+1 gives PK_ERR_INPUT", rc, PK_ERR_INPUT, rc == PK_ERR_INPUT);
  check_text(&log, "column index n+1: the text names the entry", "COO entry 4000 (1-based)");
  rc = pk_solver_set_pattern(h, 0, TRIPLETS, irow, jcol);
  check_true(&log, "n = 0 gives PK_ERR_INPUT", rc, PK_ERR_INPUT, rc == PK_ERR_INPUT);
  check_text(&log, "n = 0: the text says so", "n = 0, must be >= 1");
  /* the last good pattern is kept after a rejected one */
  check_close(&log, "after rejected patterns the matrix is unchanged, max error / max |A|",
              assembled_error(h, dense), 0.0, sum_tolerance);
  check_csr_route(&log, h, dense);
  pk_solver_free(h);
  pk_solver *bad = NULL;
  rc = pk_solver_new(7, 0, &bad);
  check_true(&log, "unknown solver kind gives PK_ERR_INPUT", rc, PK_ERR_INPUT, rc == PK_ERR_INPUT);
  return check_summary(&log, "test_coo_csr");
}
