// Programs that load GL themselves (GLFW, glad2's loader, SDL2, Python's
// ctypes): dlopen("libGL.so.1"), then dlsym on that handle. A symbol looked up
// that way bypasses the preloaded shim, so dlsym is interposed: on the handle
// of a GL library, a command of the registry is answered with the shim's
// wrapper (which calls the function the handle gave). Everything else is
// glibc's own dlsym, reached by a jump that keeps the caller's return address,
// since glibc reads the caller to answer RTLD_NEXT. dlopen and dlclose are not
// touched: the program sees the real library's behaviour.
//
// dlvsym is left alone: the GL libraries' symbols carry no version, so dlvsym
// finds none of them, and it is how the shim reaches glibc's dlsym (a symbol
// reference to dlsym would bind to the shim's own, which comes first).
#include <dlfcn.h>
#include <link.h>

#include <cstring>

#include "spy_internal.h"

#if !defined(__x86_64__)
#error "the dlsym trampolines are written for x86-64"
#endif

using dlsym_fn = void *(*)(void *, const char *);

// glibc's dlsym; the trampoline below jumps through it.
extern "C" SPY_HIDDEN dlsym_fn spy_glibc_dlsym;
dlsym_fn spy_glibc_dlsym;

namespace {

dlsym_fn glibc_dlsym() {
  if (!spy_glibc_dlsym) {
    // The next object after the shim that defines dlsym: glibc. GLIBC_2.2.5
    // is the version every x86-64 glibc has (2.34 moved it into libc.so.6).
    void *found = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.2.5");
    if (!found)
      found = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.34");
    __atomic_store_n(&spy_glibc_dlsym, reinterpret_cast<dlsym_fn>(found), __ATOMIC_RELEASE);
  }
  return spy_glibc_dlsym;
}

// The libraries a program loads GL from, by the name before ".so".
bool is_gl_library(void *handle) {
  static const char *const names[] = {"libGL", "libOpenGL", "libGLX", "libEGL", "libOSMesa", "libGLESv2",
                                      "libGLESv1_CM"};
  struct link_map *map = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map || !map->l_name)
    return false;
  const char *base = std::strrchr(map->l_name, '/');
  base = base ? base + 1 : map->l_name;
  const char *so = std::strstr(base, ".so");
  if (!so)
    return false;
  for (const char *name : names)
    if (std::strlen(name) == static_cast<size_t>(so - base) && std::strncmp(base, name, so - base) == 0)
      return true;
  return false;
}

bool from_the_shim(const void *caller) {
  static const void *self = [] {
    Dl_info info;
    return dladdr(reinterpret_cast<void *>(&is_gl_library), &info) ? info.dli_fbase : nullptr;
  }();
  Dl_info info;
  return dladdr(caller, &info) && info.dli_fbase == self;
}

// The shim's wrapper for a command the program found on a GL library's handle.
void *wrapper_for(const char *name, void *real) {
  int index = real ? spy::find_command(name) : -1;
  if (index < 0)
    return nullptr;
  void *expected = nullptr;
  __atomic_compare_exchange_n(&spy_real[index], &expected, real, false, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE);
  return spy_wrapper_address[index];
}

}  // namespace

// What dlsym(handle, name) answers when a GL library's handle is asked for a
// command, or null: then glibc's dlsym answers, as if the shim were not there.
extern "C" SPY_HIDDEN void *spy_dlsym_override(void *handle, const char *name, const void *caller) {
  dlsym_fn real = glibc_dlsym();
  if (!real || handle == RTLD_DEFAULT || handle == RTLD_NEXT || !name || from_the_shim(caller) ||
      !is_gl_library(handle))
    return nullptr;
  return wrapper_for(name, real(handle, name));
}

// dlsym(handle, name): ask the override with the caller's return address;
// when it answers null, jump to glibc's with the arguments and the return
// address as they came.
__asm__(R"(
    .text
    .globl dlsym
    .type dlsym, @function
dlsym:
    push %rdi
    push %rsi
    mov 16(%rsp), %rdx
    sub $8, %rsp
    call spy_dlsym_override
    add $8, %rsp
    pop %rsi
    pop %rdi
    test %rax, %rax
    jz 1f
    ret
1:  jmp *spy_glibc_dlsym(%rip)
    .size dlsym, .-dlsym
)");
