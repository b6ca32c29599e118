// The exec family. Before the image is replaced the trace is written out, and
// an environment the program passes keeps the tracer's variables, so that the
// new image is traced too (unless --no-follow took LD_PRELOAD out) and goes on
// appending to the file instead of starting it again. glibc's execl, execle,
// execlp and fexecve reach the kernel without calling execve by name, so each
// is interposed. Nothing here allocates: a vfork child shares our memory.
#include <alloca.h>
#include <dlfcn.h>
#include <unistd.h>

#include <cstdarg>
#include <cstring>

#include "spy_internal.h"

extern char **environ;

namespace {

template <typename T> T next(const char *name) { return reinterpret_cast<T>(dlsym(RTLD_NEXT, name)); }

bool is_ours(const char *entry) {
  return std::strncmp(entry, "SPYGLASS_", 9) == 0 || std::strncmp(entry, "LD_PRELOAD=", 11) == 0;
}

bool has_name(char *const *env, const char *entry) {
  size_t n = std::strcspn(entry, "=") + 1;
  for (; env && *env; ++env)
    if (std::strncmp(*env, entry, n) == 0)
      return true;
  return false;
}

size_t count(char *const *v) {
  size_t n = 0;
  while (v && v[n])
    ++n;
  return n;
}

// envp, then each of our variables it lacks; out holds count(envp) + count(environ) + 1.
void with_our_variables(char *const *envp, char **out) {
  size_t n = 0;
  for (char *const *e = envp; e && *e; ++e)
    out[n++] = *e;
  for (char **e = environ; e && *e; ++e)
    if (is_ours(*e) && !has_name(envp, *e))
      out[n++] = *e;
  out[n] = nullptr;
}

using execve_fn = int (*)(const char *, char *const[], char *const[]);
using fexecve_fn = int (*)(int, char *const[], char *const[]);

// The real call of kind `real` (execve or execvpe, by path or by PATH search).
#define OUR_ENVIRONMENT(envp) static_cast<char **>(alloca((count(envp) + count(environ) + 1) * sizeof(char *)))
#define ARGUMENTS(ap) static_cast<char **>(alloca((count_args(ap) + 2) * sizeof(char *)))

int exec_traced(execve_fn real, const char *path, char *const argv[], char *const envp[]) {
  spy::flush_output();
  char **env = OUR_ENVIRONMENT(envp);
  with_our_variables(envp, env);
  return real(path, argv, env);
}

execve_fn real_execve() {
  static execve_fn real = next<execve_fn>("execve");
  return real;
}
execve_fn real_execvpe() {
  static execve_fn real = next<execve_fn>("execvpe");
  return real;
}

// execl's arguments after the first, up to the NULL: how many, then into argv.
size_t count_args(va_list ap) {
  va_list copy;
  va_copy(copy, ap);
  size_t n = 0;
  while (va_arg(copy, char *))
    ++n;
  va_end(copy);
  return n;
}

void take_args(const char *first, va_list ap, char **argv) {
  size_t i = 0;
  argv[i++] = const_cast<char *>(first);
  while ((argv[i++] = va_arg(ap, char *)))
    ;
}

}  // namespace

extern "C" {

SPY_EXPORT int execve(const char *path, char *const argv[], char *const envp[]) {
  return exec_traced(real_execve(), path, argv, envp);
}

SPY_EXPORT int execv(const char *path, char *const argv[]) {
  return exec_traced(real_execve(), path, argv, environ);
}

SPY_EXPORT int execvp(const char *file, char *const argv[]) {
  return exec_traced(real_execvpe(), file, argv, environ);
}

SPY_EXPORT int execvpe(const char *file, char *const argv[], char *const envp[]) {
  return exec_traced(real_execvpe(), file, argv, envp);
}

SPY_EXPORT int execl(const char *path, const char *arg, ...) {
  va_list ap;
  va_start(ap, arg);
  char **argv = ARGUMENTS(ap);
  take_args(arg, ap, argv);
  va_end(ap);
  return exec_traced(real_execve(), path, argv, environ);
}

SPY_EXPORT int execlp(const char *file, const char *arg, ...) {
  va_list ap;
  va_start(ap, arg);
  char **argv = ARGUMENTS(ap);
  take_args(arg, ap, argv);
  va_end(ap);
  return exec_traced(real_execvpe(), file, argv, environ);
}

SPY_EXPORT int execle(const char *path, const char *arg, ...) {
  va_list ap;
  va_start(ap, arg);
  char **argv = ARGUMENTS(ap);
  take_args(arg, ap, argv);
  char *const *envp = va_arg(ap, char *const *);  // after the NULL
  va_end(ap);
  return exec_traced(real_execve(), path, argv, envp);
}

SPY_EXPORT int fexecve(int fd, char *const argv[], char *const envp[]) {
  spy::flush_output();
  static fexecve_fn real = next<fexecve_fn>("fexecve");
  char **env = OUR_ENVIRONMENT(envp);
  with_our_variables(envp, env);
  return real(fd, argv, env);
}

}  // extern "C"
