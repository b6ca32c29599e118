/*
 * Times glewInit on one context: the first call in the process (cold: the
 * driver's getter has not cached any name yet) and the median of repeated
 * calls (warm). Compiled once per loader: ours (full and subset) and, when
 * installed, Debian's stock GLEW 2.2 against its own header.
 *
 * glewinit_bench PLATFORM REPEATS  ->  "<loader> <platform> cold_us warm_us flags"
 */
#define _POSIX_C_SOURCE 200809L
#include <GL/glew.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "glcontext.h"

#ifndef LOADER_NAME
#define LOADER_NAME "unknown"
#endif

static double now_us(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec / 1e3;
}

static int compare_double(const void *a, const void *b) {
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s glx|egl|osmesa REPEATS\n", argv[0]);
    return 2;
  }
  glctx_options o;
  glctx_default_options(&o);
  if (glctx_parse_platform(argv[1], &o.platform)) {
    fprintf(stderr, "glewinit_bench: error: %s: unknown platform\n", argv[1]);
    return 2;
  }
  int repeats = atoi(argv[2]);
  if (repeats < 1 || repeats > 100000) {
    fprintf(stderr, "glewinit_bench: error: %s: repeats must be 1..100000\n", argv[2]);
    return 2;
  }
  char err[256];
  glctx *ctx = glctx_create(&o, err, sizeof err);
  if (!ctx) {
    fprintf(stderr, "glewinit_bench: error: %s: %s\n", argv[1], err);
    return 1;
  }
  double t0 = now_us();
  GLenum status = glewInit();
  double cold = now_us() - t0;
  if (status != GLEW_OK) {
    fprintf(stderr, "glewinit_bench: error: glewInit: %s\n", glewGetErrorString(status));
    return 1;
  }
  double *warm = malloc(sizeof *warm * (size_t)repeats);
  for (int i = 0; i < repeats; ++i) {
    double t = now_us();
    glewInit();
    warm[i] = now_us() - t;
  }
  qsort(warm, (size_t)repeats, sizeof *warm, compare_double);
  /* A few flags, to show the loaders agree on what they found. */
  printf("%s %s %.1f %.1f %d%d%d\n", LOADER_NAME, argv[1], cold, warm[repeats / 2],
         GLEW_VERSION_3_3, GLEW_ARB_texture_storage, GLEW_KHR_debug);
  free(warm);
  glctx_destroy(ctx);
  return 0;
}
