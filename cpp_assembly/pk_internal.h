/* pk_internal.h -- declarations shared by the C sources of cpp_assembly/ (not part of the
 * Fortran boundary; pakfsi_c.h is). All state lives in the structs below, passed explicitly. */
#ifndef PK_INTERNAL_H
#define PK_INTERNAL_H

#include <stdint.h>
#include <dmumps_c.h>
#include <umfpack.h>
#include "pakfsi_c.h"

/* Capacity of the last-error text, characters including the NUL. */
#define PK_ERROR_CAPACITY 512

/* MUMPS control and information arrays indexed as in the MUMPS manual (1-based). */
#define ICNTL(I) icntl[(I) - 1]
#define INFOG(I) infog[(I) - 1]
#define INFO(I)  info[(I) - 1]

/* Assembled sparse matrix in CSR form (0-based) plus, when it was built from COO triplets, the
 * map from the triplets to its slots, so that new COO values are summed in one pass without
 * sorting (coo_to_csr is NULL and nnz_coo 0 for a pattern given as CSR). */
typedef struct {
  int64_t  n;          /* order                                                         */
  int64_t  nnz_coo;    /* number of COO triplets given                                  */
  int64_t  nnz;        /* number of distinct entries (duplicates summed)                */
  int64_t *row_ptr;    /* (n+1) start of each row in col_idx / val                      */
  int32_t *col_idx;    /* (nnz) column of each entry, ascending within a row            */
  int64_t *coo_to_csr; /* (nnz_coo) CSR slot of each COO triplet, NULL for a CSR input  */
  double  *val;        /* (nnz) values                                                  */
} pk_csr;

/* One solver handle: the matrix, the state of its analysis and factorisation, the statistics,
 * and the data of whichever solver it drives. */
struct pk_solver {
  int32_t kind;            /* PK_SOLVER_MUMPS or PK_SOLVER_UMFPACK                          */
  int32_t verbosity;       /* 0 silent                                                      */
  pk_csr  a;               /* current matrix                                                */
  int     values_set;      /* values given since the pattern was set                        */
  int     analysis_valid;  /* the analysis fits the current pattern                         */
  int     factor_valid;    /* a factorisation of the current values exists                  */
  pk_solver_stats stats;
  /* MUMPS (rank 0's part; the workers hold their own instances) */
  DMUMPS_STRUC_C *mumps;   /* instance, started by JOB=-1                                   */
  MUMPS_INT *irn, *jcn;    /* (nnz) 1-based row and column of each CSR entry                */
  MUMPS_INT *perm_in;      /* (n) METIS ordering, MUMPS PERM_IN                             */
  int32_t icntl14;         /* workspace relaxation for the next factorisation, percent      */
  /* UMFPACK (the CSR arrays read as CSC are A^T; A x = b is solved with UMFPACK_At) */
  void   *symbolic, *numeric;
  int    *umf_ptr;         /* (n+1) row_ptr as int                                          */
  double  umf_control[UMFPACK_CONTROL];
  double  umf_info[UMFPACK_INFO];
};

/* ---- errors and clocks (pk_util.c) ---- */
/* Record the last error text "routine: message" and return `code`. */
int    pk_fail(int code, const char *routine, const char *fmt, ...)
  __attribute__((format(printf, 3, 4)));
/* Wall-clock time, seconds, from an arbitrary origin. */
double pk_wall_time(void);

/* ---- CSR (pk_csr.c) ---- */
int  pk_csr_build_pattern(pk_csr *a, pk_idx n, pk_idx nnz, const pk_idx *irow,
                          const pk_idx *jcol);
int  pk_csr_from_csr(pk_csr *a, pk_idx n, pk_idx nnz, const pk_idx *row_ptr,
                     const pk_idx *col_idx);
void pk_csr_copy_out(const pk_csr *a, pk_idx *row_ptr, pk_idx *col_idx, double *val);
int  pk_csr_same_pattern(const pk_csr *a, const pk_csr *b);
void pk_csr_sum_values(pk_csr *a, const double *coo_vals);
void pk_csr_matvec(const pk_csr *a, const double *x, double *y);
void pk_csr_free(pk_csr *a);

/* ---- ordering (pk_metis_order.c) ---- */
int  pk_metis_nested_dissection(const pk_csr *a, int32_t *perm_in);

/* ---- MUMPS (pk_mumps.c): collective calls, made by every rank in the same order ---- */
int  pk_mumps_start(DMUMPS_STRUC_C *m, int32_t verbosity);
int  pk_mumps_run(DMUMPS_STRUC_C *m, int job, const char *routine);
int  pk_mumps_is_workspace_error(int infog1);

/* ---- host side of each solver (pk_solver_mumps.c, pk_solver_umfpack.c) ---- */
int  pk_mumps_host_new(pk_solver *h);
int  pk_mumps_host_pattern_changed(pk_solver *h);
int  pk_mumps_host_analyse(pk_solver *h);
int  pk_mumps_host_factorize(pk_solver *h);
int  pk_mumps_host_solve(pk_solver *h, double *rhs_x);
void pk_mumps_host_free(pk_solver *h);
int  pk_umfpack_new(pk_solver *h);
void pk_umfpack_pattern_changed(pk_solver *h);
int  pk_umfpack_analyse(pk_solver *h);
int  pk_umfpack_factorize(pk_solver *h);
int  pk_umfpack_solve(pk_solver *h, double *rhs_x);
void pk_umfpack_free(pk_solver *h);

/* ---- MPI commands from rank 0 to the workers (pk_parallel.c) ---- */
enum pk_command_kind {
  PK_CMD_QUIT = 0, PK_CMD_NEW = 1, PK_CMD_ANALYSE = 2, PK_CMD_FACTOR = 3, PK_CMD_SOLVE = 4,
  PK_CMD_FREE = 5
};
/* What rank 0 tells the workers before a collective MUMPS call. */
typedef struct {
  int64_t what; /* enum pk_command_kind                                  */
  int64_t id;   /* handle id (rank 0's handle address)                   */
  int64_t arg;  /* NEW: verbosity; FACTOR: ICNTL(14); otherwise 0        */
} pk_command;
/* Number of ranks (1 when MPI is not initialised). */
int  pk_mpi_size(void);
/* This rank (0 when MPI is not initialised). */
int  pk_mpi_rank(void);
/* Rank 0: send `c` to every worker (no-op on one rank). */
void pk_command_send(int64_t what, int64_t id, int64_t arg);

#endif /* PK_INTERNAL_H */
