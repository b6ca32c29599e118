// The trace survives the signals that end a process (faults, abort, SIGTERM,
// SIGINT, SIGHUP, SIGQUIT), and the application's own handlers keep working.
//
// Our handler stays installed for those signals. When the application
// installs its own with sigaction(2) or signal(2), the call is interposed:
// the application's action is recorded (and reported back as the old one),
// and our handler, after flushing, runs it. Without one, the default action
// happens: a fault re-executes into it, a sent signal is raised again.
#include <dlfcn.h>
#include <signal.h>

#include <cstring>

#include "spy_internal.h"

namespace spy {

namespace {

const int fault_signals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};
const int ending_signals[] = {SIGTERM, SIGINT, SIGHUP, SIGQUIT};
struct sigaction app_action[NSIG];  // what the application asked for (at start: what it had)
bool watching[NSIG];

using SigactionFn = int (*)(int, const struct sigaction *, struct sigaction *);

SigactionFn real_sigaction() {
  static SigactionFn real = reinterpret_cast<SigactionFn>(dlsym(RTLD_NEXT, "sigaction"));
  return real;
}

bool is_watched(int sig) { return sig > 0 && sig < NSIG && watching[sig]; }

// Whether the application's action runs a handler of its own (or ignores a
// sent signal): then the process may well go on.
bool application_handles(const struct sigaction &app, const siginfo_t *info) {
  if (app.sa_flags & SA_SIGINFO)
    return app.sa_sigaction != nullptr;
  if (app.sa_handler == SIG_IGN)
    return info->si_code <= 0;
  return app.sa_handler != SIG_DFL;
}

void on_signal(int sig, siginfo_t *info, void *context) {
  struct sigaction app = app_action[sig];
  bool handled = application_handles(app, info);
  {
    SignalOutput out;
    close_open_line_for_signal(sig);
    if (!handled)
      finish_trace();  // the statistics too: the default action ends the process
  }
  if (handled && (app.sa_flags & SA_RESETHAND)) {
    // What the kernel would have done before running the handler: next time,
    // the default action, and sigaction reports SIG_DFL.
    std::memset(&app_action[sig], 0, sizeof app_action[sig]);
    app_action[sig].sa_handler = SIG_DFL;
  }
  if (app.sa_flags & SA_SIGINFO) {
    if (app.sa_sigaction)
      return app.sa_sigaction(sig, info, context);
  } else if (app.sa_handler == SIG_IGN) {
    if (info->si_code <= 0)
      return;  // a sent signal the application ignores
  } else if (app.sa_handler != SIG_DFL) {
    return app.sa_handler(sig);
  }
  // The default action (an ignored fault cannot be ignored either).
  struct sigaction dfl;
  std::memset(&dfl, 0, sizeof dfl);
  dfl.sa_handler = SIG_DFL;
  real_sigaction()(sig, &dfl, nullptr);
  if (info->si_code <= 0)
    raise(sig);
}

struct sigaction our_action(const struct sigaction &app) {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_sigaction = on_signal;
  // The application's mask and restart behaviour, on its alternate stack if it has one.
  sa.sa_mask = app.sa_mask;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK | (app.sa_flags & (SA_RESTART | SA_NODEFER));
  // SA_RESETHAND is done by on_signal, which must stay installed for the flush.
  return sa;
}


void watch(int sig) {
  struct sigaction current;
  if (real_sigaction()(sig, nullptr, &current) != 0)
    return;
  app_action[sig] = current;
  const struct sigaction sa = our_action(current);
  if (real_sigaction()(sig, &sa, nullptr) == 0)
    watching[sig] = true;
}

}  // namespace

void install_signal_handlers() {
  for (int sig : fault_signals)
    watch(sig);
  for (int sig : ending_signals) {
    struct sigaction current;
    // A signal ignored from the start (nohup, a background job) stays ignored.
    if (real_sigaction()(sig, nullptr, &current) == 0 && !(current.sa_flags & SA_SIGINFO) &&
        current.sa_handler == SIG_IGN)
      continue;
    watch(sig);
  }
}

}  // namespace spy

extern "C" {

SPY_EXPORT int sigaction(int sig, const struct sigaction *act, struct sigaction *old) {
  if (!spy::is_watched(sig))
    return spy::real_sigaction()(sig, act, old);
  if (old)
    *old = spy::app_action[sig];
  if (act) {
    const struct sigaction sa = spy::our_action(*act);
    if (spy::real_sigaction()(sig, &sa, nullptr) != 0)
      return -1;
    spy::app_action[sig] = *act;
  }
  return 0;
}

// glibc's signal(2) calls its internal sigaction, so it is interposed too,
// with its BSD semantics (SA_RESTART, the handler stays).
SPY_EXPORT sighandler_t signal(int sig, sighandler_t handler) {
  struct sigaction act, old;
  std::memset(&act, 0, sizeof act);
  act.sa_handler = handler;
  act.sa_flags = SA_RESTART;
  sigemptyset(&act.sa_mask);
  if (sigaction(sig, &act, &old) != 0)
    return SIG_ERR;
  return old.sa_handler;  // shares its storage with sa_sigaction
}

}  // extern "C"
