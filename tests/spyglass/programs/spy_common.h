/*
 * Shared by the spyglass test programs: the one-line error convention, the
 * program's own record of its calls (spy_record.h) and an OSMesa context. Everything here is static, so each program stays a single
 * translation unit that links only system libraries.
 */
#ifndef SPY_COMMON_H
#define SPY_COMMON_H

/* POSIX for the record's open(2) and write(2): the programs are C11 without extensions. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L
#endif

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spy_record.h"

/* Set from argv[0] in main, so a failure names the binary that was run. */
static const char *spy_progname = "program";

static inline void spy_set_progname(const char *argv0) {
  const char *slash = argv0 ? strrchr(argv0, '/') : NULL;
  if (argv0 && *argv0)
    spy_progname = slash ? slash + 1 : argv0;
}

/* One line on stderr and exit status 1: tests match "NAME: error: ". */
__attribute__((format(printf, 1, 2), noreturn))
static inline void spy_die(const char *fmt, ...) {
  va_list ap;
  fflush(stdout);
  fprintf(stderr, "%s: error: ", spy_progname);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
  exit(1);
}

/* Parses a non-negative count; anything else is a usage error. */
static inline long spy_count_arg(const char *s, const char *what) {
  char *end = NULL;
  long v = strtol(s, &end, 10);
  if (!*s || *end || v < 0)
    spy_die("%s: expected a non-negative integer, got '%s'", what, s);
  return v;
}

#ifdef SPY_WITH_OSMESA
#include <GL/osmesa.h>

/*
 * A compat-profile RGBA context with a 24-bit depth buffer, current on the
 * calling thread (OSMesa binds contexts per thread). Returns NULL on failure
 * so that threads can report instead of exiting the whole process.
 */
static inline OSMesaContext spy_osmesa_context(void *pixels, int width, int height) {
  static const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA,
    OSMESA_DEPTH_BITS, 24,
    OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
    0
  };
  OSMesaContext ctx = RECORDED(OSMesaCreateContextAttribs, "pp", attribs, NULL);
  if (!ctx)
    return NULL;
  if (!RECORDED(OSMesaMakeCurrent, "ppuii", ctx, pixels, GL_UNSIGNED_BYTE, width, height)) {
    RECORDED(OSMesaDestroyContext, "p", ctx);
    return NULL;
  }
  return ctx;
}
#endif

#endif
