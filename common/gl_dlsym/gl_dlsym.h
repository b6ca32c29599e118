// gl_dlsym.h - dlsym interposed for the project's preload libraries (spyglass, glremote).
//
// Programs that load GL themselves (GLFW, glad2's loader, SDL2, Python's ctypes) dlopen
// "libGL.so.1" and call dlsym on that handle, which bypasses a preloaded library. A library
// that links this one exports `dlsym`: on the handle of a GL library, gl_dlsym_answer (which
// the library defines) may answer with its own function; everything else is glibc's own
// dlsym, reached by a jump that keeps the caller's return address, since glibc reads the
// caller to answer RTLD_NEXT. dlopen and dlclose are not touched.
//
// dlvsym is left alone: the GL libraries' symbols carry no version, so dlvsym finds none of
// them, and it is how this reaches glibc's dlsym (a reference to dlsym would bind to ours).
#pragma once

extern "C" {

// The library's answer for `name` looked up on a GL library's handle, given what the
// handle itself has (`real`, may be null); null: glibc's answer stands. Defined by the
// library that links gl_dlsym.
__attribute__((visibility("hidden"))) void *gl_dlsym_answer(const char *name, void *real);

}  // extern "C"

namespace gl_dlsym {

// glibc's dlsym, whatever is interposed.
using dlsym_fn = void *(*)(void *, const char *);
dlsym_fn glibc_dlsym();

}  // namespace gl_dlsym
