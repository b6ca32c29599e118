/*
 * threads [THREADS] [CALLS]: every thread makes its own OSMesa context current
 * (OSMesa binds per thread) and then makes CALLS glClearColor calls, all
 * threads starting together at a barrier so their calls interleave as much
 * as the machine allows. The second argument is the thread's index, so a
 * test can attribute each traced line and spot one torn by another thread.
 */
#define _POSIX_C_SOURCE 200809L
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <pthread.h>

struct worker {
  pthread_t thread;
  int index;
  long calls;
  int failed;
};

static pthread_barrier_t start_line;

static void *work(void *arg) {
  struct worker *w = arg;
  unsigned char *pixels = malloc(16 * 16 * 4);
  OSMesaContext ctx = pixels ? spy_osmesa_context(pixels, 16, 16) : NULL;
  w->failed = ctx == NULL;
  /* A failed thread still waits, or the others would wait for ever. */
  pthread_barrier_wait(&start_line);
  if (ctx) {
    for (long i = 0; i < w->calls; i++)
      RECORDED(glClearColor, "ffff", (float)(i % 256) / 255.0f, (float)w->index, 0.0f, 1.0f);
    RECORDED(OSMesaMakeCurrent, "ppuii", NULL, NULL, 0, 0, 0);
    RECORDED(OSMesaDestroyContext, "p", ctx);
  }
  free(pixels);
  return NULL;
}

int main(int argc, char **argv) {
  spy_set_progname(argv[0]);
  if (argc > 3)
    spy_die("usage: %s [THREADS] [CALLS]", spy_progname);
  long threads = argc > 1 ? spy_count_arg(argv[1], "THREADS") : 8;
  long calls = argc > 2 ? spy_count_arg(argv[2], "CALLS") : 100000;
  if (threads < 1 || threads > 1024)
    spy_die("THREADS: expected 1 to 1024, got %ld", threads);

  struct worker *workers = calloc((size_t)threads, sizeof *workers);
  if (!workers || pthread_barrier_init(&start_line, NULL, (unsigned)threads) != 0)
    spy_die("cannot set up %ld threads", threads);
  for (long t = 0; t < threads; t++) {
    workers[t].index = (int)t;
    workers[t].calls = calls;
    if (pthread_create(&workers[t].thread, NULL, work, &workers[t]) != 0)
      spy_die("cannot start thread %ld", t);
  }
  int failed = 0;
  for (long t = 0; t < threads; t++) {
    pthread_join(workers[t].thread, NULL);
    failed += workers[t].failed;
  }
  pthread_barrier_destroy(&start_line);
  free(workers);
  if (failed)
    spy_die("%d of %ld threads could not create an OSMesa context", failed, threads);

  printf("threads=%ld calls=%ld total=%ld\n", threads, calls, threads * calls);
  return 0;
}
