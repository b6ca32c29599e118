/*
 * crash_after N: exactly N glClearColor calls, then death by SIGSEGV. A tracer
 * that buffers its output must still have written all N calls when the
 * process dies without running atexit handlers or stdio flushes.
 */
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>

int main(int argc, char **argv) {
  static unsigned char pixels[16 * 16 * 4];
  spy_set_progname(argv[0]);
  if (argc != 2)
    spy_die("usage: %s N", spy_progname);
  long n = spy_count_arg(argv[1], "N");
  OSMesaContext ctx = spy_osmesa_context(pixels, 16, 16);
  if (!ctx)
    spy_die("cannot create an OSMesa context");

  for (long i = 0; i < n; i++)
    glClearColor((float)i / (float)n, 0.0f, 0.0f, 1.0f);

  /* Flushed by hand: stdio buffers are lost in the crash. */
  printf("crashing after %ld calls\n", n);
  fflush(stdout);

  /* The pointer itself is volatile too, so no optimiser can prove it NULL
   * and replace the store with a trap (SIGILL); the tests expect SIGSEGV. */
  volatile int *volatile p = NULL;
  *p = 1;
  (void)ctx;
  return 1;
}
