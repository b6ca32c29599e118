// Programs that load GL themselves: a command of the registry looked up on a GL library's
// handle is answered with the shim's wrapper (which calls the function the handle gave, or
// that of a GL interposer preloaded after the shim, glremote's). The interposed dlsym itself
// is common/gl_dlsym's.
#include <dlfcn.h>

#include "gl_dlsym.h"
#include "spy_internal.h"

extern "C" void *gl_dlsym_answer(const char *name, void *real) {
  int index = real ? spy::find_command(name) : -1;
  if (index < 0)
    return nullptr;
  // A GL interposer after the shim (glremote) stands in for the library on handles too.
  void *next = gl_dlsym::glibc_dlsym()(RTLD_NEXT, name);
  if (next && spy::in_gl_interposer(next))
    real = next;
  void *expected = nullptr;
  __atomic_compare_exchange_n(&spy_real[index], &expected, real, false, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE);
  return spy_wrapper_address[index];
}
