/* pk_csr.c -- the matrix of a solver handle: built from COO triplets (duplicates summed, with a
 * COO->CSR slot map) or taken as CSR directly; value update, pattern comparison, read-back and
 * the CSR matrix-vector product. */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include "pk_internal.h"

/* Check the sizes of a pattern: 1 <= n <= INT32_MAX, nnz >= 1, both index arrays given.
 *   me     (in) routine for the error text
 *   n, nnz (in) order and number of entries
 *   a, b   (in) the two index arrays; names (in) their names for the error text */
static int check_sizes(const char *me, pk_idx n, pk_idx nnz, const pk_idx *a, const pk_idx *b,
                       const char *names)
{
  if (n < 1) return pk_fail(PK_ERR_INPUT, me, "matrix order n = %lld, must be >= 1", (long long)n);
  if (n > INT32_MAX)
    return pk_fail(PK_ERR_INPUT, me, "matrix order n = %lld exceeds the 32-bit solver index",
                   (long long)n);
  if (nnz < 1) return pk_fail(PK_ERR_INPUT, me, "nnz = %lld, must be >= 1", (long long)nnz);
  if (a == NULL || b == NULL) return pk_fail(PK_ERR_INPUT, me, "%s is NULL", names);
  return PK_OK;
}

/* Check n >= 1, nnz >= 1 and every index in 1..n; the error text names the first bad entry.
 *   n, nnz     (in) order and number of triplets
 *   irow, jcol (in) (nnz) 1-based row and column of each triplet */
static int check_triplets(pk_idx n, pk_idx nnz, const pk_idx *irow, const pk_idx *jcol)
{
  const char *me = "pk_solver_set_pattern";
  int rc = check_sizes(me, n, nnz, irow, jcol, "irow or jcol");
  if (rc != PK_OK) return rc;
  for (pk_idx k = 0; k < nnz; ++k) {
    if (irow[k] < 1 || irow[k] > n || jcol[k] < 1 || jcol[k] > n)
      return pk_fail(PK_ERR_INPUT, me,
                     "COO entry %lld (1-based) has (row, column) = (%lld, %lld) outside 1..%lld",
                     (long long)k + 1, (long long)irow[k], (long long)jcol[k], (long long)n);
  }
  return PK_OK;
}

/* Stable counting sort of triplet numbers by a 0-based key.
 *   n          (in)  number of key values (keys are 0..n-1)
 *   nnz        (in)  number of triplets
 *   key1       (in)  (nnz) 1-based key of each triplet
 *   order_in   (in)  (nnz) triplet numbers in their current order, or NULL for 0..nnz-1
 *   start      (tmp) (n+1) bucket starts, on return start[r] is the first slot of key r
 *   order_out  (out) (nnz) triplet numbers sorted by key, ties kept in order_in order */
static void counting_sort(int64_t n, int64_t nnz, const pk_idx *key1, const int64_t *order_in,
                          int64_t *start, int64_t *order_out)
{
  memset(start, 0, (size_t)(n + 1) * sizeof *start);
  for (int64_t k = 0; k < nnz; ++k) start[key1[k]] += 1;   /* count of key r in start[r+1] */
  for (int64_t r = 0; r < n; ++r) start[r + 1] += start[r]; /* start[r] = first slot of r   */
  for (int64_t q = 0; q < nnz; ++q) {                       /* forward pass: stable         */
    int64_t k = order_in ? order_in[q] : q;
    order_out[start[key1[k] - 1]++] = k;
  }
  for (int64_t r = n; r > 0; --r) start[r] = start[r - 1];  /* start[r] was the end of r    */
  start[0] = 0;
  /* now start[r] .. start[r+1]-1 is the bucket of key r */
}

/* Build the CSR structure of the COO pattern and the COO->CSR map; values are zeroed.
 *   a          (out) CSR matrix (freed first if it held something)
 *   n, nnz     (in)  order and number of triplets
 *   irow, jcol (in)  (nnz) 1-based row and column of each triplet, duplicates allowed
 * Returns PK_OK, PK_ERR_INPUT (bad n, nnz or index) or PK_ERR_INTERNAL (out of memory). */
int pk_csr_build_pattern(pk_csr *a, pk_idx n, pk_idx nnz, const pk_idx *irow, const pk_idx *jcol)
{
  int rc = check_triplets(n, nnz, irow, jcol);
  if (rc != PK_OK) return rc;
  pk_csr_free(a);

  int64_t *start = malloc((size_t)(n + 1) * sizeof *start);
  int64_t *by_col = malloc((size_t)nnz * sizeof *by_col);
  int64_t *by_row = malloc((size_t)nnz * sizeof *by_row);
  a->row_ptr = malloc((size_t)(n + 1) * sizeof *a->row_ptr);
  a->coo_to_csr = malloc((size_t)nnz * sizeof *a->coo_to_csr);
  if (!start || !by_col || !by_row || !a->row_ptr || !a->coo_to_csr) {
    free(start); free(by_col); free(by_row);
    pk_csr_free(a);
    return pk_fail(PK_ERR_INTERNAL, "pk_solver_set_pattern", "out of memory (nnz = %lld)",
                   (long long)nnz);
  }
  /* sort by column, then stably by row: triplets ordered by (row, column, COO position) */
  counting_sort(n, nnz, jcol, NULL, start, by_col);
  counting_sort(n, nnz, irow, by_col, start, by_row);
  free(by_col);

  /* distinct (row, column) pairs become slots; every triplet maps to its pair's slot */
  int64_t slot = -1;
  for (int64_t r = 0; r < n; ++r) {
    a->row_ptr[r] = slot + 1;
    int64_t last_col = -1;
    for (int64_t q = start[r]; q < start[r + 1]; ++q) {
      int64_t k = by_row[q];
      if (jcol[k] - 1 != last_col) {
        last_col = jcol[k] - 1;
        ++slot;
      }
      a->coo_to_csr[k] = slot;
    }
  }
  a->row_ptr[n] = slot + 1;
  a->n = n;
  a->nnz_coo = nnz;
  a->nnz = slot + 1;

  a->col_idx = malloc((size_t)a->nnz * sizeof *a->col_idx);
  a->val = calloc((size_t)a->nnz, sizeof *a->val);
  if (!a->col_idx || !a->val) {
    free(start); free(by_row);
    pk_csr_free(a);
    return pk_fail(PK_ERR_INTERNAL, "pk_solver_set_pattern", "out of memory (nnz = %lld)",
                   (long long)nnz);
  }
  for (int64_t k = 0; k < nnz; ++k) a->col_idx[a->coo_to_csr[k]] = (int32_t)(jcol[k] - 1);
  free(start);
  free(by_row);
  return PK_OK;
}

/* Check a 1-based CSR structure: n >= 1, nnz >= 1, row_ptr[0] = 1, row_ptr[n] = nnz + 1, rows
 * not shrinking, columns in 1..n strictly ascending within each row.
 *   n, nnz           (in) order and number of entries
 *   row_ptr, col_idx (in) (n+1), (nnz) 1-based structure */
static int check_csr(pk_idx n, pk_idx nnz, const pk_idx *row_ptr, const pk_idx *col_idx)
{
  const char *me = "pk_solver_set_csr";
  int rc = check_sizes(me, n, nnz, row_ptr, col_idx, "row_ptr or col_idx");
  if (rc != PK_OK) return rc;
  if (row_ptr[0] != 1 || row_ptr[n] != nnz + 1)
    return pk_fail(PK_ERR_INPUT, me, "row_ptr(1) = %lld and row_ptr(n+1) = %lld, must be 1 and "
                   "nnz+1 = %lld", (long long)row_ptr[0], (long long)row_ptr[n], (long long)nnz + 1);
  for (pk_idx r = 0; r < n; ++r) {
    if (row_ptr[r + 1] < row_ptr[r])
      return pk_fail(PK_ERR_INPUT, me, "row_ptr decreases at row %lld (1-based)", (long long)r + 1);
    for (pk_idx q = row_ptr[r] - 1; q < row_ptr[r + 1] - 1; ++q) {
      if (col_idx[q] < 1 || col_idx[q] > n)
        return pk_fail(PK_ERR_INPUT, me, "entry %lld (1-based) of row %lld has column %lld outside "
                       "1..%lld", (long long)q + 1, (long long)r + 1, (long long)col_idx[q],
                       (long long)n);
      if (q > row_ptr[r] - 1 && col_idx[q] <= col_idx[q - 1])
        return pk_fail(PK_ERR_INPUT, me, "row %lld (1-based): columns not strictly ascending at "
                       "entry %lld", (long long)r + 1, (long long)q + 1);
    }
  }
  return PK_OK;
}

/* Take a 1-based CSR structure as the matrix's pattern (0-based copy, no COO map); values are
 * zeroed.
 *   a                (out) CSR matrix (freed first if it held something)
 *   n, nnz           (in)  order and number of entries
 *   row_ptr, col_idx (in)  (n+1), (nnz) 1-based structure, sorted unique columns per row
 * Returns PK_OK, PK_ERR_INPUT (see check_csr) or PK_ERR_INTERNAL (out of memory). */
int pk_csr_from_csr(pk_csr *a, pk_idx n, pk_idx nnz, const pk_idx *row_ptr, const pk_idx *col_idx)
{
  int rc = check_csr(n, nnz, row_ptr, col_idx);
  if (rc != PK_OK) return rc;
  pk_csr_free(a);
  a->row_ptr = malloc((size_t)(n + 1) * sizeof *a->row_ptr);
  a->col_idx = malloc((size_t)nnz * sizeof *a->col_idx);
  a->val = calloc((size_t)nnz, sizeof *a->val);
  if (!a->row_ptr || !a->col_idx || !a->val) {
    pk_csr_free(a);
    return pk_fail(PK_ERR_INTERNAL, "pk_solver_set_csr", "out of memory (nnz = %lld)",
                   (long long)nnz);
  }
  for (pk_idx r = 0; r <= n; ++r) a->row_ptr[r] = row_ptr[r] - 1;
  for (pk_idx q = 0; q < nnz; ++q) a->col_idx[q] = (int32_t)(col_idx[q] - 1);
  a->n = n;
  a->nnz = nnz;
  a->nnz_coo = 0;
  return PK_OK;
}

/* 1 when a and b have the same order and the same CSR structure, else 0.
 *   a, b (in) CSR matrices (either may be empty) */
int pk_csr_same_pattern(const pk_csr *a, const pk_csr *b)
{
  if (a->row_ptr == NULL || b->row_ptr == NULL) return 0;
  if (a->n != b->n || a->nnz != b->nnz) return 0;
  if (memcmp(a->row_ptr, b->row_ptr, (size_t)(a->n + 1) * sizeof *a->row_ptr) != 0) return 0;
  return memcmp(a->col_idx, b->col_idx, (size_t)a->nnz * sizeof *a->col_idx) == 0;
}

/* Set the values: COO values summed into the CSR slots through the map (one pass, no sorting),
 * or, for a pattern taken as CSR (no map), copied.
 *   a        (inout) CSR matrix whose pattern is built; val is overwritten
 *   coo_vals (in)    (nnz_coo) value of each triplet in the COO order of the pattern, or (nnz)
 *                    value of each CSR entry */
void pk_csr_sum_values(pk_csr *a, const double *coo_vals)
{
  if (a->coo_to_csr == NULL) {
    memcpy(a->val, coo_vals, (size_t)a->nnz * sizeof *a->val);
    return;
  }
  memset(a->val, 0, (size_t)a->nnz * sizeof *a->val);
  for (int64_t k = 0; k < a->nnz_coo; ++k) a->val[a->coo_to_csr[k]] += coo_vals[k];
}

/* y = A x.
 *   a (in)  CSR matrix with values
 *   x (in)  (n) vector
 *   y (out) (n) product */
void pk_csr_matvec(const pk_csr *a, const double *x, double *y)
{
  for (int64_t r = 0; r < a->n; ++r) {
    double sum = 0.0;
    for (int64_t q = a->row_ptr[r]; q < a->row_ptr[r + 1]; ++q) sum += a->val[q] * x[a->col_idx[q]];
    y[r] = sum;
  }
}

/* Copy the matrix out as 1-based CSR.
 *   a       (in)  CSR matrix with values
 *   row_ptr (out) (n+1) first entry of each row, 1-based
 *   col_idx (out) (nnz) column of each entry, 1-based
 *   val     (out) (nnz) values */
void pk_csr_copy_out(const pk_csr *a, pk_idx *row_ptr, pk_idx *col_idx, double *val)
{
  for (int64_t r = 0; r <= a->n; ++r) row_ptr[r] = (pk_idx)(a->row_ptr[r] + 1);
  for (int64_t q = 0; q < a->nnz; ++q) col_idx[q] = (pk_idx)a->col_idx[q] + 1;
  memcpy(val, a->val, (size_t)a->nnz * sizeof *val);
}

/* Release the arrays of a and leave it empty (safe on an empty matrix).
 *   a (inout) CSR matrix */
void pk_csr_free(pk_csr *a)
{
  free(a->row_ptr);
  free(a->col_idx);
  free(a->coo_to_csr);
  free(a->val);
  memset(a, 0, sizeof *a);
}
