// init.cpp - the back end, chosen once per process, and the library's start.
#include <cstdlib>
#include <cstring>
#include <mutex>

#include <X11/Xlib.h>

#include "backend.h"
#include "displays.h"
#include "log.h"
#include "stats.h"

namespace glr {

namespace {

struct BackendKind {
    const char *name;
    std::unique_ptr<Backend> (*make)(std::string &error);
    bool needs_gl_entries;
};

constexpr BackendKind kBackends[] = {
    {"egl", make_egl_backend, false},
    {"glx", make_glx_backend, false},
    {"osmesa", make_osmesa_backend, true},
};

const BackendKind &chosen_kind() {
    const char *name = std::getenv("GLREMOTE_BACKEND");
    if (name == nullptr || *name == '\0') name = "egl";
    for (const BackendKind &kind : kBackends)
        if (std::strcmp(kind.name, name) == 0) return kind;
    fatal("GLREMOTE_BACKEND: unknown back end '%s' (this build has: egl, glx, osmesa)", name);
}

}  // namespace

bool backend_needs_gl_entries() {
    static const bool needs = chosen_kind().needs_gl_entries;
    return needs;
}

Backend &backend() {
    static Backend *chosen = nullptr;
    static std::once_flag once;
    std::call_once(once, [] {
        const BackendKind &kind = chosen_kind();
        std::string error;
        std::unique_ptr<Backend> made = kind.make(error);
        if (!made) fatal("back end %s: %s", kind.name, error.c_str());
        stats().set_backend(made->description().c_str());
        chosen = made.release();  // never destroyed: exit handlers may still draw
    });
    return *chosen;
}

}  // namespace glr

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
