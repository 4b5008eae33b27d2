/* pk_mumps.c -- collective MUMPS calls shared by rank 0 (pk_solver.c) and the workers
 * (pk_parallel.c): instance start with the fixed settings of pakfsi, one JOB with its INFOG
 * check, and the list of errors that mean "increase ICNTL(14)". */
#include <string.h>
#include <mpi.h>
#include "pk_internal.h"

/* MUMPS settings of pakfsi (names from the MUMPS 5.5 manual). */
enum {
  MUMPS_JOB_INIT = -1,
  MUMPS_SYM_UNSYMMETRIC = 0,
  MUMPS_PAR_HOST_WORKS = 1,
  MUMPS_STREAM_STDOUT = 6,      /* Fortran unit of MUMPS's messages when verbosity > 0 */
  MUMPS_STREAM_OFF = 0,         /* ICNTL(1..3) <= 0: no output                       */
  MUMPS_PRINT_LEVEL_MAX = 4,
  MUMPS_CENTRALISED_ASSEMBLED = 0,
  MUMPS_ORDERING_USER = 1,      /* ICNTL(7) = 1: PERM_IN given by the host           */
  MUMPS_RHS_DENSE = 0,
  MUMPS_SOLUTION_CENTRALISED = 0
};

/* Start a MUMPS instance (JOB = -1, collective) and set pakfsi's controls on this rank.
 *   m         (out) instance: zeroed, then initialised by MUMPS
 *   verbosity (in)  0 silences ICNTL(1..4); > 0 prints to unit 6 at level min(verbosity, 4)
 * Returns PK_OK or PK_ERR_INTERNAL with the INFOG values in the error text. */
int pk_mumps_start(DMUMPS_STRUC_C *m, int32_t verbosity)
{
  memset(m, 0, sizeof *m);
  m->sym = MUMPS_SYM_UNSYMMETRIC;
  m->par = MUMPS_PAR_HOST_WORKS;
  m->comm_fortran = (MUMPS_INT)MPI_Comm_c2f(MPI_COMM_WORLD);
  int rc = pk_mumps_run(m, MUMPS_JOB_INIT, "pk_solver_new");
  if (rc != PK_OK) return rc;
  int stream = verbosity > 0 ? MUMPS_STREAM_STDOUT : MUMPS_STREAM_OFF;
  m->ICNTL(1) = stream;  /* errors                */
  m->ICNTL(2) = stream;  /* diagnostics, warnings */
  m->ICNTL(3) = stream;  /* global information    */
  m->ICNTL(4) = verbosity > MUMPS_PRINT_LEVEL_MAX ? MUMPS_PRINT_LEVEL_MAX : verbosity;
  m->ICNTL(5) = MUMPS_CENTRALISED_ASSEMBLED;
  m->ICNTL(18) = MUMPS_CENTRALISED_ASSEMBLED;
  m->ICNTL(7) = MUMPS_ORDERING_USER;
  m->ICNTL(20) = MUMPS_RHS_DENSE;
  m->ICNTL(21) = MUMPS_SOLUTION_CENTRALISED;
  /* Scaling ICNTL(8) and column permutation ICNTL(6) stay at MUMPS's defaults (77: automatic
   * choice; 7: automatic), which pick a row/column scaling for the unsymmetric saddle-point
   * systems of pakfsi; they do not change the pattern, so analysis reuse is unaffected. */
  return PK_OK;
}

/* Run one MUMPS job on this rank (collective) and check INFOG(1).
 *   m       (inout) started instance, host fields set by the caller
 *   job     (in)    MUMPS JOB (-1, 1, 2, 3, -2)
 *   routine (in)    name of the pakfsi routine for the error text
 * Returns PK_OK (INFOG(1) >= 0), PK_ERR_NUMERICAL for a singular matrix or workspace error,
 * PK_ERR_INTERNAL otherwise; the error text names JOB, INFOG(1) and INFOG(2). */
int pk_mumps_run(DMUMPS_STRUC_C *m, int job, const char *routine)
{
  const int infog_singular = -10;
  m->job = job;
  dmumps_c(m);
  int info1 = m->INFOG(1);
  if (info1 >= 0) return PK_OK;
  int code = (info1 == infog_singular || pk_mumps_is_workspace_error(info1)) ? PK_ERR_NUMERICAL
                                                                              : PK_ERR_INTERNAL;
  return pk_fail(code, routine, "MUMPS JOB=%d failed: INFOG(1)=%d, INFOG(2)=%d%s", job, info1,
                 m->INFOG(2), info1 == infog_singular ? " (numerically singular matrix)" : "");
}

/* 1 when INFOG(1) is an error the MUMPS 5.5 manual answers with "increase ICNTL(14)":
 * -8 (integer workarray IS too small for factorisation), -9 (real workarray S too small),
 * -14 and -15 (IS too small for solution / iterative refinement), -17 and -20 (send and
 * receive buffers too small); else 0.
 *   infog1 (in) INFOG(1) of the failed call */
int pk_mumps_is_workspace_error(int infog1)
{
  static const int workspace_errors[] = {-8, -9, -14, -15, -17, -20};
  for (size_t i = 0; i < sizeof workspace_errors / sizeof workspace_errors[0]; ++i)
    if (infog1 == workspace_errors[i]) return 1;
  return 0;
}
