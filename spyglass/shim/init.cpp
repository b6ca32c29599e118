// Start and end of a traced process: reading the options, opening the trace,
// and making sure the trace is complete however the process ends (exit,
// _exit, exec, or a fatal signal), without changing how it handles signals.
#include <dlfcn.h>
#include <pthread.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "spy_internal.h"

namespace spy {

namespace {

std::atomic<bool> finished{false};
pid_t image_pid;  // this process's; a vfork child runs on our memory with its own

void after_fork_in_child() {
  image_pid = getpid();
  states_after_fork_in_child();
  dump_after_fork_in_child();
  debugger_after_fork_in_child();
}

// A normal exit: the debugger's server closes its connections first (after a fatal signal
// or _exit the kernel closes them).
void finish() {
  debugger_finish();
  finish_trace();
}

// With --no-follow, programs this one executes do not load the shim.
void strip_self_from(std::string &preload) {
  Dl_info self;
  if (!dladdr(reinterpret_cast<void *>(&strip_self_from), &self) || !self.dli_fname)
    return;
  std::string out, item;
  size_t start = 0;
  while (start <= preload.size()) {
    size_t end = preload.find_first_of(": ", start);
    if (end == std::string::npos)
      end = preload.size();
    item = preload.substr(start, end - start);
    if (!item.empty() && item != self.dli_fname && item.find("libspyglass") == std::string::npos)
      out += (out.empty() ? "" : ":") + item;
    start = end + 1;
  }
  preload = out;
}

void apply_follow() {
  if (config().follow)
    return;
  const char *preload = std::getenv("LD_PRELOAD");
  if (!preload)
    return;
  std::string value = preload;
  strip_self_from(value);
  if (value.empty())
    unsetenv("LD_PRELOAD");
  else
    setenv("LD_PRELOAD", value.c_str(), 1);
}

}  // namespace

void finish_trace() {
  // A vfork child that exits shares the parent's trace state: leave it alone.
  if (getpid() != image_pid || finished.exchange(true))
    return;
  close_open_line_for_signal(0);  // an exit from inside a call (a callback's)
  if (config().stats)
    print_stats();
  report_unreached_calls();
  flush_output();
}

namespace {

__attribute__((constructor)) void start() {
  image_pid = getpid();
  pthread_atfork(nullptr, dump_after_fork_in_parent, after_fork_in_child);
  load_config();
  apply_states();
  if (config().stats)
    enable_stats();
  open_output();
  install_signal_handlers();
  ensure_signal_stack();
  apply_follow();
  std::atexit(finish);
}

__attribute__((destructor)) void stop() { finish(); }

}  // namespace

}  // namespace spy

// _exit skips atexit, so it finishes the trace first (exec: exec.cpp).
extern "C" {

SPY_EXPORT void _exit(int status) {
  spy::finish_trace();
  syscall(SYS_exit_group, status);
  __builtin_unreachable();
}

SPY_EXPORT void _Exit(int status) { _exit(status); }

}  // extern "C"
