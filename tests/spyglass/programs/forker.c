/*
 * forker: GL calls on both sides of a fork(). The child never touches the
 * context it inherited (its driver threads did not survive the fork) and
 * makes its own, so each process has a complete, separate call stream: 10
 * glClearColor then 10 glClearStencil in the parent, 5 glClearDepth in the
 * child, which runs while the parent waits. Each process records its own
 * calls (spy_record.h), under its own pid.
 */
#define _POSIX_C_SOURCE 200809L
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

static void child(void) {
  static unsigned char pixels[16 * 16 * 4];
  OSMesaContext ctx = spy_osmesa_context(pixels, 16, 16);
  if (!ctx) {
    fprintf(stderr, "%s: error: child cannot create an OSMesa context\n", spy_progname);
    _exit(1);
  }
  for (int i = 0; i < 5; i++)
    RECORDED(glClearDepth, "f", 0.5);
  RECORDED(OSMesaDestroyContext, "p", ctx);
  printf("child done\n");
  fflush(stdout);
  /* _exit: the parent's atexit handlers (a tracer's among them) are not
   * the child's to run. */
  _exit(0);
}

int main(int argc, char **argv) {
  static unsigned char pixels[16 * 16 * 4];
  (void)argc;
  spy_set_progname(argv[0]);
  OSMesaContext ctx = spy_osmesa_context(pixels, 16, 16);
  if (!ctx)
    spy_die("cannot create an OSMesa context");
  for (int i = 0; i < 10; i++)
    RECORDED(glClearColor, "ffff", 0.1f * (float)i, 0.0f, 0.0f, 1.0f);

  /* Nothing may sit in stdio's buffer for the child to print again. */
  fflush(stdout);
  pid_t pid = fork();
  if (pid < 0)
    spy_die("fork failed");
  if (pid == 0)
    child();

  int status = 0;
  if (waitpid(pid, &status, 0) != pid)
    spy_die("waitpid failed");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    spy_die("child failed (wait status 0x%x)", (unsigned)status);

  for (int i = 0; i < 10; i++)
    RECORDED(glClearStencil, "i", i);
  RECORDED(OSMesaDestroyContext, "p", ctx);
  printf("parent done\n");
  return 0;
}
