/* pk_metis_order.c -- nested-dissection ordering of a CSR matrix with METIS_NodeND on the graph
 * of A + A^T (no self loops), returned in MUMPS's PERM_IN convention. */
#include <limits.h>
#include <stdlib.h>
#include <metis.h>
#include "pk_internal.h"

/* Adjacency of A + A^T without the diagonal, duplicate edges removed (METIS's CSR graph).
 *   a      (in)  CSR matrix (n, row_ptr, col_idx)
 *   xadj   (out) (n+1) malloc'd start of each vertex's neighbours
 *   adjncy (out) (xadj[n]) malloc'd neighbours, 0-based
 * Returns PK_OK or PK_ERR_INTERNAL (out of memory, graph too large for idx_t). */
static int symmetric_graph(const pk_csr *a, idx_t **xadj, idx_t **adjncy)
{
  const char *me = "pk_metis_nested_dissection";
  const int64_t n = a->n;
  if (2 * a->nnz > (int64_t)INT32_MAX)
    return pk_fail(PK_ERR_INTERNAL, me, "graph with %lld entries exceeds METIS's idx_t",
                   (long long)(2 * a->nnz));
  int64_t *degree = calloc((size_t)(n + 1), sizeof *degree);
  idx_t *marker = malloc((size_t)n * sizeof *marker);
  idx_t *raw = malloc((size_t)(2 * a->nnz + 1) * sizeof *raw);
  *xadj = malloc((size_t)(n + 1) * sizeof **xadj);
  if (!degree || !marker || !raw || !*xadj) {
    free(degree); free(marker); free(raw); free(*xadj); *xadj = NULL;
    return pk_fail(PK_ERR_INTERNAL, me, "out of memory (n = %lld)", (long long)n);
  }
  /* every off-diagonal (i, j) gives the edges i-j and j-i (duplicates removed below) */
  for (int64_t i = 0; i < n; ++i)
    for (int64_t q = a->row_ptr[i]; q < a->row_ptr[i + 1]; ++q) {
      int64_t j = a->col_idx[q];
      if (j != i) { degree[i + 1] += 1; degree[j + 1] += 1; }
    }
  for (int64_t i = 0; i < n; ++i) degree[i + 1] += degree[i];
  for (int64_t i = 0; i < n; ++i)
    for (int64_t q = a->row_ptr[i]; q < a->row_ptr[i + 1]; ++q) {
      int64_t j = a->col_idx[q];
      if (j != i) { raw[degree[i]++] = (idx_t)j; raw[degree[j]++] = (idx_t)i; }
    }
  for (int64_t i = n; i > 0; --i) degree[i] = degree[i - 1];  /* back to row starts */
  degree[0] = 0;
  /* compact in place: keep the first copy of each neighbour */
  for (int64_t i = 0; i < n; ++i) marker[i] = -1;
  int64_t out = 0;
  for (int64_t i = 0; i < n; ++i) {
    (*xadj)[i] = (idx_t)out;
    for (int64_t q = degree[i]; q < degree[i + 1]; ++q) {
      idx_t j = raw[q];
      if (marker[j] != (idx_t)i) { marker[j] = (idx_t)i; raw[out++] = j; }
    }
  }
  (*xadj)[n] = (idx_t)out;
  free(degree);
  free(marker);
  *adjncy = raw;
  return PK_OK;
}

/* What a METIS return code means. METIS_ERROR is also what a SIGTERM sent to the process while
 * METIS runs turns into: METIS's GKlib traps SIGTERM during the call and returns this code. */
static const char *metis_status_text(int status)
{
  switch (status) {
    case METIS_ERROR_INPUT: return "METIS_ERROR_INPUT: bad graph";
    case METIS_ERROR_MEMORY: return "METIS_ERROR_MEMORY: out of memory";
    case METIS_ERROR: return "METIS_ERROR: an internal error, or the process was sent SIGTERM "
                             "(kill) while METIS ran, which METIS reports so";
    default: return "an unknown METIS code";
  }
}

/* METIS nested-dissection ordering of A + A^T for MUMPS (ICNTL(7) = 1).
 *   a       (in)  CSR matrix, order n
 *   perm_in (out) (n) perm_in[i] = 1-based pivot position of variable i+1 (MUMPS PERM_IN)
 * Returns PK_OK, or PK_ERR_INTERNAL when METIS fails or memory runs out. */
int pk_metis_nested_dissection(const pk_csr *a, int32_t *perm_in)
{
  const char *me = "pk_metis_nested_dissection";
  idx_t *xadj = NULL, *adjncy = NULL;
  int rc = symmetric_graph(a, &xadj, &adjncy);
  if (rc != PK_OK) return rc;
  idx_t nvtxs = (idx_t)a->n;
  if (xadj[nvtxs] == 0) {  /* no off-diagonal entries: every order is as good */
    for (idx_t i = 0; i < nvtxs; ++i) perm_in[i] = (int32_t)i + 1;
    free(xadj); free(adjncy);
    return PK_OK;
  }
  idx_t *perm = malloc((size_t)nvtxs * sizeof *perm);
  idx_t *iperm = malloc((size_t)nvtxs * sizeof *iperm);
  if (!perm || !iperm) {
    free(xadj); free(adjncy); free(perm); free(iperm);
    return pk_fail(PK_ERR_INTERNAL, me, "out of memory (n = %lld)", (long long)a->n);
  }
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_NUMBERING] = 0;
  int status = METIS_NodeND(&nvtxs, xadj, adjncy, NULL, options, perm, iperm);
  if (status == METIS_OK) {
    /* METIS: new matrix row k is old row perm[k]; iperm[old] = new position */
    for (idx_t i = 0; i < nvtxs; ++i) perm_in[i] = (int32_t)iperm[i] + 1;
    rc = PK_OK;
  } else {
    rc = pk_fail(PK_ERR_INTERNAL, me, "METIS_NodeND returned %d, %s (n = %lld)", status,
                 metis_status_text(status), (long long)a->n);
  }
  free(xadj); free(adjncy); free(perm); free(iperm);
  return rc;
}
