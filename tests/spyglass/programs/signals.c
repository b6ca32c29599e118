/*
 * signals MODE N: N glClearColor calls, then one of
 *   wait        prints "ready" and waits to be killed (SIGTERM or SIGINT);
 *   own-segv    has installed its own SIGSEGV handler (sigaction), which prints
 *               "handled" and exits 3, and then faults;
 *   keep-term   has installed its own SIGTERM handler (signal), prints
 *               "ready", survives a SIGTERM, makes one more call, exits 0.
 * Under a tracer the trace holds every call, and the handlers still work.
 */
#define _POSIX_C_SOURCE 200809L
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <signal.h>
#include <unistd.h>

static volatile sig_atomic_t got_term = 0;

static void on_segv(int sig, siginfo_t *info, void *context) {
  (void)sig, (void)info, (void)context;
  static const char msg[] = "handled\n";
  if (write(STDOUT_FILENO, msg, sizeof msg - 1) < 0)
    _exit(4);
  _exit(3);
}

static void on_term(int sig) {
  (void)sig;
  got_term = 1;
}

int main(int argc, char **argv) {
  static unsigned char pixels[16 * 16 * 4];
  spy_set_progname(argv[0]);
  if (argc != 3)
    spy_die("usage: %s wait|own-segv|keep-term N", spy_progname);
  const char *mode = argv[1];
  long n = spy_count_arg(argv[2], "N");
  if (!spy_osmesa_context(pixels, 16, 16))
    spy_die("cannot create an OSMesa context");

  if (strcmp(mode, "own-segv") == 0) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_segv;
    sa.sa_flags = SA_SIGINFO;
    sigemptyset(&sa.sa_mask);
    if (sigaction(SIGSEGV, &sa, NULL) != 0)
      spy_die("sigaction failed");
  } else if (strcmp(mode, "keep-term") == 0) {
    if (signal(SIGTERM, on_term) == SIG_ERR)
      spy_die("signal failed");
  } else if (strcmp(mode, "wait") != 0) {
    spy_die("unknown mode '%s'", mode);
  }

  for (long i = 0; i < n; i++)
    glClearColor((float)i / (float)n, 0.0f, 0.0f, 1.0f);

  if (strcmp(mode, "own-segv") == 0) {
    volatile int *volatile p = NULL;
    *p = 1;
    return 1;
  }
  printf("ready\n");
  fflush(stdout);
  if (strcmp(mode, "wait") == 0)
    for (;;)
      pause();
  while (!got_term)
    pause();
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  return 0;
}
