/*
 * cancel N: a thread calls glClearColor(..., 1, 0, 1) in a loop, testing for
 * cancellation every 50000 calls (rarer than the tracer flushes), until main cancels it; main then makes N
 * glClearColor(..., 2, 0, 1) calls and exits 0. A tracer that lets a thread
 * be cancelled while it holds the trace's lock deadlocks main here.
 */
#define _POSIX_C_SOURCE 200809L
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <pthread.h>
#include <time.h>

static void *spin(void *arg) {
  (void)arg;
  for (long i = 0;; i++) {
    glClearColor((float)(i % 1000) / 1000.0f, 1.0f, 0.0f, 1.0f);
    if (i % 50000 == 49999)
      pthread_testcancel();
  }
  return NULL;
}

int main(int argc, char **argv) {
  static unsigned char pixels[16 * 16 * 4];
  spy_set_progname(argv[0]);
  if (argc != 2)
    spy_die("usage: %s N", spy_progname);
  long n = spy_count_arg(argv[1], "N");
  if (!spy_osmesa_context(pixels, 16, 16))
    spy_die("cannot create an OSMesa context");
  pthread_t thread;
  if (pthread_create(&thread, NULL, spin, NULL) != 0)
    spy_die("pthread_create failed");
  const struct timespec pause = {0, 50 * 1000 * 1000};
  nanosleep(&pause, NULL);
  pthread_cancel(thread);
  void *result = NULL;
  pthread_join(thread, &result);
  if (result != PTHREAD_CANCELED)
    spy_die("the thread was not cancelled");
  for (long i = 0; i < n; i++)
    glClearColor((float)i / (float)n, 2.0f, 0.0f, 1.0f);
  printf("done\n");
  return 0;
}
