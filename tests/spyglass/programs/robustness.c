/*
 * robustness MODE N: N glClearColor calls, then what a traced program may do
 * that must not cost the trace a line:
 *   overflow         recurses without limit (a stack overflow, SIGSEGV);
 *   overflow-own     the same, on an alternate signal stack of its own;
 *   resethand        a SA_SIGINFO|SA_RESETHAND SIGSEGV handler, then two
 *                    faults: the handler runs once ("handled 1"), sigaction
 *                    then reports SIG_DFL ("reset"), and the second kills;
 *   closefds         closes every descriptor, then N glClearDepth, exit 0;
 *   vfork            a vfork child that _exits, then N glClearDepth;
 *   execl|execlp|execle|execv|fexecve
 *                    execs itself as "child N" by that call (execle and
 *                    fexecve with an environment of PATH and SPY_RECORD
 *                    alone), which makes its own context
 *                    and N glClearDepth calls;
 *   child            that second image;
 *   inside           faults inside a GL call (glGetIntegerv into address 16);
 *   raise-SIG        raises SIG (abrt, bus, fpe, ill, segv, term, int, hup, quit);
 *   untraced         asks OSMesaGetProcAddress for a name no registry has.
 * Every call is RECORDED (spy_record.h).
 */
#define _GNU_SOURCE
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <fcntl.h>
#include <setjmp.h>
#include <signal.h>
#include <unistd.h>

static sigjmp_buf after_fault;
static volatile sig_atomic_t handled;

static void on_segv(int sig, siginfo_t *info, void *context) {
  (void)sig, (void)info, (void)context;
  handled++;
  siglongjmp(after_fault, 1);
}

static void fault(void) {
  volatile int *volatile p = NULL;
  *p = 1;
}

/* Deep enough to overflow any stack; the volatile array keeps each frame. */
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Winfinite-recursion"
static int recurse(int depth) {
  volatile char frame[512];
  frame[0] = (char)depth;
  return recurse(depth + 1) + frame[0];
}
#pragma GCC diagnostic pop

static void clear_depths(long n) {
  for (long i = 0; i < n; i++)
    RECORDED(glClearDepth, "f", (double)i / (double)(n ? n : 1));
}

static void exec_self(const char *how, const char *self, const char *count) {
  char *const argv[] = {(char *)self, "child", (char *)count, NULL};
  /* Stripped of the tracer's variables; the record's is the program's own. */
  static char record[4096];
  snprintf(record, sizeof record, "SPY_RECORD=%s", getenv("SPY_RECORD") ? getenv("SPY_RECORD") : "");
  char *const env[] = {"PATH=/usr/bin:/bin", record, NULL};
  fflush(stdout);
  if (strcmp(how, "execl") == 0)
    execl(self, self, "child", count, (char *)NULL);
  else if (strcmp(how, "execlp") == 0)
    execlp(self, self, "child", count, (char *)NULL);
  else if (strcmp(how, "execle") == 0)
    execle(self, self, "child", count, (char *)NULL, env);
  else if (strcmp(how, "execv") == 0)
    execv(self, argv);
  else if (strcmp(how, "fexecve") == 0) {
    int fd = open(self, O_RDONLY | O_CLOEXEC);
    if (fd >= 0)
      fexecve(fd, argv, env);
  }
  spy_die("%s %s failed", how, self);
}

int main(int argc, char **argv) {
  static unsigned char pixels[16 * 16 * 4];
  spy_set_progname(argv[0]);
  if (argc != 3)
    spy_die("usage: %s MODE N", spy_progname);
  const char *mode = argv[1];
  long n = spy_count_arg(argv[2], "N");
  if (!spy_osmesa_context(pixels, 16, 16))
    spy_die("cannot create an OSMesa context");
  if (strcmp(mode, "child") == 0) {
    clear_depths(n);
    return 0;
  }
  for (long i = 0; i < n; i++)
    RECORDED(glClearColor, "ffff", (float)i / (float)n, 0.0f, 0.0f, 1.0f);

  if (strcmp(mode, "overflow") == 0 || strcmp(mode, "overflow-own") == 0) {
    if (strcmp(mode, "overflow-own") == 0) {
      static char stack[64 * 1024];
      stack_t own = {.ss_sp = stack, .ss_size = sizeof stack};
      if (sigaltstack(&own, NULL) != 0)
        spy_die("sigaltstack failed");
    }
    return recurse(0);
  }
  if (strcmp(mode, "resethand") == 0) {
    struct sigaction sa, now;
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_segv;
    sa.sa_flags = SA_SIGINFO | SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    if (sigaction(SIGSEGV, &sa, NULL) != 0)
      spy_die("sigaction failed");
    if (sigsetjmp(after_fault, 1) == 0)
      fault();
    printf("handled %d\n", (int)handled);
    if (sigaction(SIGSEGV, NULL, &now) == 0 && !(now.sa_flags & SA_SIGINFO ? (void *)now.sa_sigaction
                                                                          : (void *)now.sa_handler))
      printf("reset\n");
    fflush(stdout);
    if (sigsetjmp(after_fault, 1) == 0)
      fault();
    printf("handled %d\n", (int)handled); /* only if the handler ran again */
    return 1;
  }
  if (strcmp(mode, "inside") == 0) {
    RECORDED(glGetIntegerv, "up", GL_VIEWPORT, (GLint *)16);
    return 1;
  }
  if (strncmp(mode, "raise-", 6) == 0) {
    static const struct { const char *name; int sig; } sigs[] = {
      {"abrt", SIGABRT}, {"bus", SIGBUS}, {"fpe", SIGFPE}, {"ill", SIGILL}, {"segv", SIGSEGV},
      {"term", SIGTERM}, {"int", SIGINT}, {"hup", SIGHUP}, {"quit", SIGQUIT}};
    for (size_t i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
      if (strcmp(mode + 6, sigs[i].name) == 0)
        raise(sigs[i].sig);
    spy_die("unknown signal in '%s'", mode);
  }
  if (strcmp(mode, "untraced") == 0) {
    RECORDED(OSMesaGetProcAddress, "s", "glNoSuchFunctionInAnyRegistry");
    return 0;
  }
  if (strcmp(mode, "closefds") == 0) {
    for (int fd = 0; fd < 1024; fd++)
      close(fd);
    clear_depths(n);
    return 0;
  }
  if (strcmp(mode, "vfork") == 0) {
    pid_t child = vfork();
    if (child == 0)
      _exit(0);
    if (child < 0)
      spy_die("vfork failed");
    clear_depths(n);
    return 0;
  }
  exec_self(mode, argv[0], argv[2]);
  return 1;
}
