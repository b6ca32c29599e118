// Start and end of a traced process: reading the options, opening the trace,
// and making sure the trace is complete however the process ends (exit,
// _exit, exec, or a fatal signal), without changing how it handles signals.
#include <dlfcn.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdarg>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "spy_internal.h"

namespace spy {

namespace {

bool finished = false;

void finish() {
  if (finished)
    return;
  finished = true;
  close_open_line_for_signal(0);  // an exit from inside a call (a callback's)
  if (config().stats)
    print_stats();
  flush_output();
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

__attribute__((constructor)) void start() {
  load_config();
  apply_states();
  if (config().stats)
    enable_stats();
  open_output();
  install_signal_handlers();
  apply_follow();
  std::atexit(finish);
}

__attribute__((destructor)) void stop() { finish(); }

template <typename T> T next(const char *name) { return reinterpret_cast<T>(dlsym(RTLD_NEXT, name)); }

}  // namespace

}  // namespace spy

// _exit skips atexit; exec replaces the image. Both flush first.
extern "C" {

SPY_EXPORT void _exit(int status) {
  spy::finish();
  syscall(SYS_exit_group, status);
  __builtin_unreachable();
}

SPY_EXPORT void _Exit(int status) { _exit(status); }

SPY_EXPORT int execve(const char *path, char *const argv[], char *const envp[]) {
  spy::flush_output();
  static auto real = spy::next<int (*)(const char *, char *const[], char *const[])>("execve");
  return real(path, argv, envp);
}

SPY_EXPORT int execv(const char *path, char *const argv[]) {
  spy::flush_output();
  static auto real = spy::next<int (*)(const char *, char *const[])>("execv");
  return real(path, argv);
}

SPY_EXPORT int execvp(const char *file, char *const argv[]) {
  spy::flush_output();
  static auto real = spy::next<int (*)(const char *, char *const[])>("execvp");
  return real(file, argv);
}

SPY_EXPORT int execvpe(const char *file, char *const argv[], char *const envp[]) {
  spy::flush_output();
  static auto real = spy::next<int (*)(const char *, char *const[], char *const[])>("execvpe");
  return real(file, argv, envp);
}

}  // extern "C"
