// The wrappers the generator leaves to hand: glGetError, which hands back the
// errors the shim read, and the getters, which hand out the shim's wrappers.
#include "spy_internal.h"

namespace {

using proc = void (*)(void);
using getter_fn = void *(*)(const char *);

// The real getter's answer, traced; a known name gets the shim's wrapper back.
proc wrap_getter(int self, unsigned ns, const char *name, const void *caller) {
  auto real = reinterpret_cast<getter_fn>(spy::real_getter(ns));
  spy_arg args[1] = {{.u = static_cast<uint64_t>(reinterpret_cast<uintptr_t>(name))}};
  spy_call call;
  bool traced = self >= 0 && spy_state[self] != 0;
  if (traced)
    spy_begin(&call, static_cast<unsigned>(self), args, caller);
  void *p = real && name ? real(name) : nullptr;
  void *handed = p;
  if (p) {
    int index = spy::find_command(name);
    if (index < 0) {
      spy::note_untraced(name);
    } else {
      // The getter's answer is the real function for calls through the wrapper.
      void *expected = nullptr;
      __atomic_compare_exchange_n(&spy_real[index], &expected, p, false, __ATOMIC_ACQ_REL, __ATOMIC_ACQUIRE);
      handed = spy_wrapper_address[index];
    }
  }
  if (traced) {
    spy_arg r = {.u = static_cast<uint64_t>(reinterpret_cast<uintptr_t>(handed))};
    spy_end(&call, &r);
  }
  return reinterpret_cast<proc>(handed);
}

}  // namespace

extern "C" {

unsigned int spy_wrapper_glGetError(void) {
  static const int self = spy::find_command("glGetError");
  bool traced = self >= 0 && spy_state[self] != 0;
  spy_call call;
  if (traced)
    spy_begin(&call, static_cast<unsigned>(self), nullptr, SPY_CALLER());
  // The errors the shim read belong to the program, not to a library asking
  // from inside another call.
  unsigned error = 0;
  bool pending = !(traced && call.nested) && spy::take_pending_error(&error);
  if (!pending) {
    using fn = unsigned (*)(void);
    error = reinterpret_cast<fn>(SPY_REAL(self))();
  }
  if (traced) {
    spy_arg r = {.u = error};
    spy_end(&call, &r);  // glGetError carries SPY_F_NO_ERROR_CHECK
  }
  return error;
}

proc spy_wrapper_glXGetProcAddressARB(const unsigned char *name) {
  static const int self = spy::find_command("glXGetProcAddressARB");
  return wrap_getter(self, SPY_NS_GLX, reinterpret_cast<const char *>(name), SPY_CALLER());
}
proc spy_wrapper_glXGetProcAddress(const unsigned char *name) {
  static const int self = spy::find_command("glXGetProcAddress");
  return wrap_getter(self, SPY_NS_GLX, reinterpret_cast<const char *>(name), SPY_CALLER());
}
proc spy_wrapper_eglGetProcAddress(const char *name) {
  static const int self = spy::find_command("eglGetProcAddress");
  return wrap_getter(self, SPY_NS_EGL, name, SPY_CALLER());
}
proc spy_wrapper_OSMesaGetProcAddress(const char *name) {
  static const int self = spy::find_command("OSMesaGetProcAddress");
  return wrap_getter(self, SPY_NS_OSMESA, name, SPY_CALLER());
}

// Exported under the real names.
SPY_EXPORT unsigned int glGetError(void) __attribute__((alias("spy_wrapper_glGetError")));
SPY_EXPORT proc glXGetProcAddressARB(const unsigned char *) __attribute__((alias("spy_wrapper_glXGetProcAddressARB")));
SPY_EXPORT proc glXGetProcAddress(const unsigned char *) __attribute__((alias("spy_wrapper_glXGetProcAddress")));
SPY_EXPORT proc eglGetProcAddress(const char *) __attribute__((alias("spy_wrapper_eglGetProcAddress")));
SPY_EXPORT proc OSMesaGetProcAddress(const char *) __attribute__((alias("spy_wrapper_OSMesaGetProcAddress")));

}  // extern "C"
