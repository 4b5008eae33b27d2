/* pk_parallel.c -- MPI start and end, abort, and the worker loop: ranks > 0 serve the MUMPS
 * commands that rank 0's pk_solver_* calls broadcast, keeping their own MUMPS instances in a
 * table owned by pk_worker_loop's stack frame. */
#include <stdio.h>
#include <stdlib.h>
#include <mpi.h>
#include "pk_internal.h"

/* MUMPS jobs run by the workers (same numbers as on rank 0). */
enum { JOB_ANALYSE = 1, JOB_FACTORIZE = 2, JOB_SOLVE = 3, JOB_END = -2 };

/* 1 when MPI is initialised and not yet finalised, else 0. */
static int mpi_is_running(void)
{
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) return 0;
  MPI_Finalized(&finalised);
  return !finalised;
}

/* Number of ranks in MPI_COMM_WORLD; 1 when MPI is not running. */
int pk_mpi_size(void)
{
  int size = 1;
  if (mpi_is_running()) MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

/* This process's rank in MPI_COMM_WORLD; 0 when MPI is not running. */
int pk_mpi_rank(void)
{
  int rank = 0;
  if (mpi_is_running()) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

/* Broadcast one command from rank 0 to the workers (no-op on one rank).
 *   what (in) enum pk_command_kind
 *   id   (in) handle id
 *   arg  (in) command argument (see pk_command) */
void pk_command_send(int64_t what, int64_t id, int64_t arg)
{
  if (pk_mpi_size() < 2) return;
  pk_command c = {what, id, arg};
  MPI_Bcast(&c, 3, MPI_INT64_T, 0, MPI_COMM_WORLD);
}

/* MPI_Init unless already done (a singleton without mpirun works too).
 *   rank (out) rank in MPI_COMM_WORLD
 *   size (out) number of ranks
 * Returns PK_OK, or PK_ERR_INTERNAL when MPI cannot start. */
int pk_parallel_init(int32_t *rank, int32_t *size)
{
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised && MPI_Init(NULL, NULL) != MPI_SUCCESS)
    return pk_fail(PK_ERR_INTERNAL, "pk_parallel_init", "MPI_Init failed");
  int r = 0, s = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  *rank = r;
  *size = s;
  return PK_OK;
}

/* Rank 0 sends QUIT to the workers; then every rank calls MPI_Finalize (once). */
void pk_parallel_finalize(void)
{
  if (!mpi_is_running()) return;
  if (pk_mpi_rank() == 0) pk_command_send(PK_CMD_QUIT, 0, 0);
  MPI_Finalize();
}

/* Flush stdio and end the program with `code` on every rank. Never returns.
 *   code (in) exit code (1 internal, 2 bad input, 3 numerical) */
void pk_abort(int32_t code)
{
  fflush(NULL);
  if (pk_mpi_size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
  exit(code);
}

/* ---- the workers' table of MUMPS instances, keyed by rank 0's handle id ---- */
typedef struct {
  int64_t id;
  DMUMPS_STRUC_C *mumps;
} worker_instance;

typedef struct {
  worker_instance *items;
  int64_t count;
  int64_t capacity;
} worker_table;

/* Stop every rank from a worker with a one-line internal error (never returns).
 *   message (in) what went wrong */
static void worker_fatal(const char *message)
{
  fprintf(stderr, "*ERROR in pk_worker_loop: rank %d: %s\n", pk_mpi_rank(), message);
  pk_abort(PK_ERR_INTERNAL);
}

/* The instance of handle `id`; stops the program when the id is unknown.
 *   t  (in) table
 *   id (in) handle id from the command */
static DMUMPS_STRUC_C *table_find(const worker_table *t, int64_t id)
{
  for (int64_t i = 0; i < t->count; ++i)
    if (t->items[i].id == id) return t->items[i].mumps;
  worker_fatal("command for an unknown solver handle");
  return NULL;
}

/* Add a started instance for handle `id`.
 *   t  (inout) table, grown as needed
 *   id (in)    handle id
 *   m  (in)    malloc'd, started instance (owned by the table from now on) */
static void table_add(worker_table *t, int64_t id, DMUMPS_STRUC_C *m)
{
  if (t->count == t->capacity) {
    int64_t capacity = t->capacity > 0 ? 2 * t->capacity : 4;
    worker_instance *grown = realloc(t->items, (size_t)capacity * sizeof *grown);
    if (grown == NULL) worker_fatal("out of memory for the instance table");
    t->items = grown;
    t->capacity = capacity;
  }
  t->items[t->count].id = id;
  t->items[t->count].mumps = m;
  t->count += 1;
}

/* Remove handle `id` from the table and free its struct (MUMPS JOB=-2 already ran).
 *   t  (inout) table
 *   id (in)    handle id */
static void table_remove(worker_table *t, int64_t id)
{
  for (int64_t i = 0; i < t->count; ++i)
    if (t->items[i].id == id) {
      free(t->items[i].mumps);
      t->items[i] = t->items[t->count - 1];
      t->count -= 1;
      return;
    }
  worker_fatal("free of an unknown solver handle");
}

/* Take part in one command of rank 0. MUMPS errors are not judged here: every rank gets the same
 * INFOG, and rank 0 reports them.
 *   t (inout) table of this worker's instances
 *   c (in)    command received */
static void worker_execute(worker_table *t, const pk_command *c)
{
  const char *me = "pk_worker_loop";
  DMUMPS_STRUC_C *m = NULL;
  switch (c->what) {
  case PK_CMD_NEW:
    m = malloc(sizeof *m);
    if (m == NULL) worker_fatal("out of memory for a MUMPS instance");
    (void)pk_mumps_start(m, (int32_t)c->arg);
    table_add(t, c->id, m);
    break;
  case PK_CMD_ANALYSE:
    (void)pk_mumps_run(table_find(t, c->id), JOB_ANALYSE, me);
    break;
  case PK_CMD_FACTOR:
    m = table_find(t, c->id);
    m->ICNTL(14) = (MUMPS_INT)c->arg;
    (void)pk_mumps_run(m, JOB_FACTORIZE, me);
    break;
  case PK_CMD_SOLVE:
    (void)pk_mumps_run(table_find(t, c->id), JOB_SOLVE, me);
    break;
  case PK_CMD_FREE:
    (void)pk_mumps_run(table_find(t, c->id), JOB_END, me);
    table_remove(t, c->id);
    break;
  default:
    worker_fatal("unknown command");
  }
}

/* Ranks > 0: serve rank 0's commands until QUIT. Returns 0 at once on rank 0 or one rank. */
int pk_worker_loop(void)
{
  if (pk_mpi_size() < 2 || pk_mpi_rank() == 0) return PK_OK;
  worker_table table = {NULL, 0, 0};
  for (;;) {
    pk_command c;
    MPI_Bcast(&c, 3, MPI_INT64_T, 0, MPI_COMM_WORLD);
    if (c.what == PK_CMD_QUIT) break;
    worker_execute(&table, &c);
  }
  for (int64_t i = 0; i < table.count; ++i) free(table.items[i].mumps);
  free(table.items);
  return PK_OK;
}
