/* pk_util.c -- last-error text, wall clock and peak memory of the C solver layer. */
#define _POSIX_C_SOURCE 200809L
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>
#include "pk_internal.h"

/* The one buffer of the last error text. pakfsi_c.h's pk_last_error(buf, len) takes no handle
 * (errors also come from pk_solver_new, before a handle exists), so the text cannot live in a
 * handle: it is kept in this function-scope, thread-local buffer, reached only through here. */
static char *pk_error_buffer(void)
{
  static _Thread_local char text[PK_ERROR_CAPACITY];
  return text;
}

/* Record "routine: message" as the last error text and return `code` unchanged.
 *   code    (in) PK_ERR_* value to return
 *   routine (in) name of the failing routine (NUL-terminated)
 *   fmt     (in) printf format of the message, then its arguments */
int pk_fail(int code, const char *routine, const char *fmt, ...)
{
  char *text = pk_error_buffer();
  int used = snprintf(text, PK_ERROR_CAPACITY, "%s: ", routine);
  if (used < 0 || used >= PK_ERROR_CAPACITY) return code;
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text + used, (size_t)(PK_ERROR_CAPACITY - used), fmt, ap);
  va_end(ap);
  return code;
}

/* Copy the last error text into buf.
 *   buf (out) receives at most len-1 characters and a NUL
 *   len (in)  capacity of buf, characters (nothing is written when len < 1) */
void pk_last_error(char *buf, int32_t len)
{
  if (buf == NULL || len < 1) return;
  snprintf(buf, (size_t)len, "%s", pk_error_buffer());
}

/* Wall-clock time in seconds (CLOCK_MONOTONIC). */
double pk_wall_time(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1.0e-9 * (double)t.tv_nsec;
}

/* Peak resident memory of this process so far (VmHWM of /proc/self/status), bytes; -1 when it
 * cannot be read. */
int64_t pk_peak_memory(void)
{
  const int64_t bytes_per_kib = 1024;
  FILE *f = fopen("/proc/self/status", "r");
  if (f == NULL) return -1;
  char line[256];
  long long kib = -1;
  while (fgets(line, sizeof line, f) != NULL) {
    if (strncmp(line, "VmHWM:", 6) == 0) {
      if (sscanf(line + 6, "%lld", &kib) != 1) kib = -1;
      break;
    }
  }
  fclose(f);
  return kib < 0 ? -1 : (int64_t)kib * bytes_per_kib;
}
