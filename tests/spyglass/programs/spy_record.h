/*
 * The program's own record of the GL calls it makes, the oracle a trace is
 * compared with (tests/oracle/trace_record.py). Each call site goes through
 * RECORDED, which writes one line before making the call:
 *
 *   PID THREAD NAME ARG...
 *
 * to the file named by $SPY_RECORD (nothing when it is unset). THREAD counts
 * the program's threads in the order they first record. ARG is written per
 * the call site's type letters: i (int), u (unsigned: enums, bitfields,
 * booleans), f (float or double), s (a string, percent-encoded), p (a pointer,
 * written as *, which the comparison skips). Nothing here comes from the tracer: the names
 * and values are the ones the program's own code passes.
 */
#ifndef SPY_RECORD_H
#define SPY_RECORD_H

#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* RECORDED(glClear, "u", GL_COLOR_BUFFER_BIT) records and calls glClear;
   RECORDED_AS("glBlendFunc", blend_func, "uu", a, b) calls through a pointer. */
#define RECORDED(fn, types, ...) (spy_record(#fn, types, __VA_ARGS__), fn(__VA_ARGS__))
#define RECORDED0(fn) (spy_record(#fn, ""), fn())
#define RECORDED_AS(name, pointer, types, ...) (spy_record(name, types, __VA_ARGS__), pointer(__VA_ARGS__))
#define RECORDED0_AS(name, pointer) (spy_record(name, ""), pointer())

static int spy_record_fd = -2; /* -2: not opened yet, -1: no record */
static int spy_record_threads;
static _Thread_local int spy_record_thread;

static int spy_record_open(void) {
  const char *path = getenv("SPY_RECORD");
  return path && *path ? open(path, O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644) : -1;
}

__attribute__((unused)) static void spy_record(const char *name, const char *types, ...) {
  if (spy_record_fd == -2)
    spy_record_fd = spy_record_open();
  if (spy_record_fd < 0)
    return;
  if (!spy_record_thread)
    spy_record_thread = __atomic_add_fetch(&spy_record_threads, 1, __ATOMIC_RELAXED);
  char line[1024];
  int n = snprintf(line, sizeof line, "%ld %d %s", (long)getpid(), spy_record_thread, name);
  va_list ap;
  va_start(ap, types);
  for (const char *t = types; *t && n < (int)sizeof line - 64; ++t) {
    switch (*t) {
    case 'i': n += snprintf(line + n, sizeof line - (size_t)n, " %d", va_arg(ap, int)); break;
    case 'u': n += snprintf(line + n, sizeof line - (size_t)n, " %u", va_arg(ap, unsigned)); break;
    case 'f': n += snprintf(line + n, sizeof line - (size_t)n, " %.17g", va_arg(ap, double)); break;
    case 's': {
      /* Percent-encoded, so that one argument stays one word. */
      const char *s = va_arg(ap, const char *);
      n += snprintf(line + n, sizeof line - (size_t)n, " s:");
      for (; s && *s && n < (int)sizeof line - 64; ++s) {
        unsigned char c = (unsigned char)*s;
        int plain = (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
        n += plain ? snprintf(line + n, sizeof line - (size_t)n, "%c", c)
                   : snprintf(line + n, sizeof line - (size_t)n, "%%%02X", c);
      }
      break;
    }
    default: (void)va_arg(ap, void *); n += snprintf(line + n, sizeof line - (size_t)n, " *"); break;
    }
  }
  va_end(ap);
  line[n < (int)sizeof line - 1 ? n : (int)sizeof line - 2] = '\0';
  n = (int)strlen(line);
  line[n++] = '\n';
  /* One write per line: whole lines, whatever the threads and forks do. A
     program that closed every descriptor (robustness closefds) closed this
     one too: it is opened again. */
  if (write(spy_record_fd, line, (size_t)n) != n &&
      ((spy_record_fd = spy_record_open()) < 0 || write(spy_record_fd, line, (size_t)n) != n))
    abort();
}

#endif
