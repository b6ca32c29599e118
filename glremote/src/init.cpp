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

Backend &backend() {
    static Backend *chosen = nullptr;
    static std::once_flag once;
    std::call_once(once, [] {
        const char *name = std::getenv("GLREMOTE_BACKEND");
        if (name == nullptr || *name == '\0') name = "egl";
        std::string error;
        std::unique_ptr<Backend> made;
        if (std::strcmp(name, "egl") == 0) made = make_egl_backend(error);
        else if (std::strcmp(name, "glx") == 0) made = make_glx_backend(error);
        else fatal("GLREMOTE_BACKEND: unknown back end '%s' (this build has: egl, glx)", name);
        if (!made) fatal("back end %s: %s", name, error.c_str());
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
