/* pakfsi_c.h -- the one C header of the Fortran <-> C boundary.
 *
 * Every function here is declared once more, with bind(C) and iso_c_binding kinds, in
 * api_f95/solver/c_bridge.f90, and nowhere else. Fortran passes 1-based indices; the conversion to
 * 0-based happens inside pk_solver_set_pattern / pk_solver_set_csr (and back in pk_solver_get_csr)
 * and nowhere else.
 *
 * Return codes: 0 = success; any other value is an error whose text pk_last_error() gives.
 *
 * Order of calls: pk_parallel_init on every rank; ranks > 0 call pk_worker_loop (it returns when
 * rank 0 calls pk_parallel_finalize) and then pk_parallel_finalize; rank 0 creates, uses and
 * frees its solvers (MUMPS handles only between pk_parallel_init and pk_parallel_finalize; every
 * MUMPS call on rank 0 needs the workers inside pk_worker_loop, or it waits for them), then calls
 * pk_parallel_finalize. UMFPACK handles need no MPI at all. Handles are not thread-safe.
 */
#ifndef PAKFSI_C_H
#define PAKFSI_C_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Integer width of equation numbers and nonzero counts: the same switch (PK_INDEX_BITS) sizes
 * the Fortran kind `ik` in api_f95/base/pakfsi_kinds.f90. */
#if defined(PK_INDEX_BITS) && PK_INDEX_BITS == 64
typedef int64_t pk_idx;
#else
typedef int32_t pk_idx;
#endif

/* Solver kinds (mirrored as named constants in c_bridge.f90). */
enum { PK_SOLVER_MUMPS = 1, PK_SOLVER_UMFPACK = 2 };

/* Return codes of the functions below (added; the same numbers as the program's exit codes
 * in api_f95/base/error_handling.f90): 0 success, 1 internal or environment failure (out of memory,
 * MPI not initialised, a library failed for a reason that is not the input), 2 bad input
 * (n < 1, an index out of range, a call out of order), 3 numerical failure (singular matrix,
 * workspace still too small after the retries). */
enum { PK_OK = 0, PK_ERR_INTERNAL = 1, PK_ERR_INPUT = 2, PK_ERR_NUMERICAL = 3 };

/* Orderings reported in pk_solver_stats.ordering. */
enum { PK_ORDER_METIS = 1, PK_ORDER_AMD = 2, PK_ORDER_PORD = 3, PK_ORDER_OTHER = 9 };

/* Timings and sizes of one solver handle, accumulated since pk_solver_new. Times in seconds
 * (wall clock), memory in bytes. */
typedef struct {
  double t_pattern;     /* pattern (COO or CSR) -> CSR structure, compared with the last */
  double t_values;      /* values summed (COO) or copied (CSR) into the CSR        */
  double t_ordering;    /* METIS nested dissection (or the solver's own ordering)  */
  double t_analysis;    /* symbolic analysis (MUMPS JOB=1 / umfpack_di_symbolic)  */
  double t_factor;      /* numeric factorisation                                   */
  double t_solve;       /* forward/backward substitution                           */
  int32_t n_analysis;   /* how many analyses ran                                   */
  int32_t n_factor;     /* how many factorisations ran                             */
  int32_t n_solve;      /* how many solves ran                                     */
  int32_t n_pattern_kept; /* patterns set that equalled the previous one (analysis kept) */
  int32_t ordering;     /* PK_ORDER_* actually used (from INFOG(7) for MUMPS)      */
  int64_t n;            /* order of the matrix                                     */
  int64_t nnz;          /* nonzeros of the assembled CSR matrix (duplicates summed) */
  int64_t nnz_factors;  /* entries in the factors (INFOG(29) / UMFPACK Lnz+Unz)    */
  int64_t mem_factor;   /* memory used by the factorisation, bytes (MUMPS INFOG(22)*1e6 or UMFPACK peak) */
  int32_t nprocs;       /* MPI ranks taking part                                   */
} pk_solver_stats;

/* ---- process / MPI ------------------------------------------------------------------- */
/* MPI_Init (safe to call when not launched by mpirun). Returns 0; sets *rank and *size. */
int  pk_parallel_init(int32_t *rank, int32_t *size);
/* Rank 0 only: tells the worker ranks to leave pk_worker_loop, then MPI_Finalize. Other
 * ranks: MPI_Finalize. */
void pk_parallel_finalize(void);
/* Flush stdout/stderr and end the program with `code` on every rank (MPI_Abort when more than
 * one rank, exit() otherwise). Never returns. */
void pk_abort(int32_t code);
/* Ranks > 0: serve the solver commands that rank 0's pk_solver_* calls broadcast, until rank 0
 * calls pk_parallel_finalize. Returns 0 then. On one rank it returns at once. */
int  pk_worker_loop(void);

/* ---- sparse matrix and linear solver ----------------------------------------------- */
typedef struct pk_solver pk_solver;   /* opaque */

/* New solver of `kind` (PK_SOLVER_MUMPS or PK_SOLVER_UMFPACK). verbosity 0 = silent. */
int  pk_solver_new(int32_t kind, int32_t verbosity, pk_solver **h);
/* Set the sparsity pattern from COO triplets (irow, jcol 1-based, 1..n; duplicates allowed,
 * they are summed). Builds the CSR structure and the COO->CSR map. Marks the analysis stale
 * when the pattern differs from the previous one; an identical pattern keeps the analysis. */
int  pk_solver_set_pattern(pk_solver *h, pk_idx n, pk_idx nnz, const pk_idx *irow,
                           const pk_idx *jcol);
/* Set the sparsity pattern as CSR (row_ptr (n+1) and col_idx (nnz), 1-based, columns strictly
 * ascending within each row: no duplicates). Like pk_solver_set_pattern, an identical pattern
 * keeps the analysis; the values are then given in CSR order. */
int  pk_solver_set_csr(pk_solver *h, pk_idx n, pk_idx nnz, const pk_idx *row_ptr,
                       const pk_idx *col_idx);
/* Set the values: in the COO order given to pk_solver_set_pattern (length nnz of the triplets,
 * duplicates summed), or in the CSR order given to pk_solver_set_csr (length nnz). */
int  pk_solver_set_values(pk_solver *h, const double *vals);
/* Analysis (with METIS nested-dissection ordering, handed to MUMPS as ICNTL(7)=1 / PERM_IN)
 * when stale, then numeric factorisation. Workspace errors are retried with a larger ICNTL(14). */
int  pk_solver_factorize(pk_solver *h);
/* Solve A x = b with the last factorisation; rhs_x holds b on entry and x on return (length n). */
int  pk_solver_solve(pk_solver *h, double *rhs_x);
/* y = A x with the current CSR values (for residual checks in tests). */
int  pk_solver_matvec(const pk_solver *h, const double *x, double *y);
int  pk_solver_get_stats(const pk_solver *h, pk_solver_stats *s);
/* Copy the current matrix out as 1-based CSR: row_ptr (n+1), col_idx and val (nnz of the stats),
 * duplicates summed (for tests that compare assembly routes). */
int  pk_solver_get_csr(const pk_solver *h, pk_idx *row_ptr, pk_idx *col_idx, double *val);
void pk_solver_free(pk_solver *h);

/* (added) Test hook: the MUMPS workspace relaxation ICNTL(14), percent, used by the next
 * factorisation (default: MUMPS's own, read after JOB=-1). A tiny value forces the workspace
 * retry path. Returns PK_ERR_INPUT for percent < 1 or a UMFPACK handle. */
int  pk_solver_set_workspace_percent(pk_solver *h, int32_t percent);
/* (added) The ICNTL(14) in force now (percent): larger than the value set when retries ran.
 * Returns 0 for a UMFPACK handle. */
int32_t pk_solver_workspace_percent(const pk_solver *h);
/* (added) sizeof(pk_solver_stats), bytes: lets the Fortran side check its bind(C) mirror. */
int32_t pk_solver_stats_size(void);

/* Text of the last error (NUL-terminated, at most len-1 characters copied into buf). */
void pk_last_error(char *buf, int32_t len);

/* Peak resident memory of this process so far (VmHWM), bytes. */
int64_t pk_peak_memory(void);

#ifdef __cplusplus
}
#endif
#endif /* PAKFSI_C_H */
