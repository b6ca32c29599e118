// init.cpp - the library's start, and what it tells spyglass.
#include <X11/Xlib.h>

#include "backend.h"
#include "displays.h"
#include "stats.h"

__attribute__((constructor)) static void glremote_start() {
    // The frame thread and the program's threads share displays (the glx back end's, glremote's
    // own connections): Xlib must lock them. libX11 1.8 does so by itself; older ones need this
    // before any other Xlib call, which a preloaded constructor comes before.
    XInitThreads();
    glr::install_stats_report();
    glr::take_over_default_io_errors();
}

// spyglass treats an object that exports this as a GL interposer: the GL calls it makes are
// not the program's (glremote's readbacks, its frame thread), and its GLX functions stand in
// for the GL library's, also on a handle from dlopen.
extern "C" __attribute__((visibility("default"))) const int spyglass_gl_interposer = 1;

// And a thread of glremote's (the frame thread) is glremote's altogether: even the calls a
// GL library makes of its own exported functions on it (OSMesa's OSMesaGetCurrentContext
// inside OSMesaMakeCurrent) are not the program's. spyglass asks once per thread.
namespace glr {
thread_local bool g_own_thread = false;
void mark_own_thread() { g_own_thread = true; }
}  // namespace glr
extern "C" __attribute__((visibility("default"))) bool spyglass_gl_interposer_thread() { return glr::g_own_thread; }
