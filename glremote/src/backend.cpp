// backend.cpp - glremote's back ends: bare contexts of common/glcontext (glcontext_bare.h),
// the project's one context maker, on the platform GLREMOTE_BACKEND names. What differs per
// back end is only what glremote asks of it first (kBackends).
#include "backend.h"

#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>

#include "gl_dlsym.h"
#include "glcontext_bare.h"
#include "log.h"
#include "stats.h"

namespace glr {
namespace {

// GLREMOTE_RENDER_DISPLAY: the glx back end's display, never $DISPLAY (the one shown on).
const char *render_display(std::string &error) {
    const char *name = std::getenv("GLREMOTE_RENDER_DISPLAY");
    if (!name || !*name) error = "GLX: no render display (--render-display)";
    return name && *name ? name : nullptr;
}

// OSMesa makes its contexts current in Mesa's own dispatch, which libGL's entries (through
// libglvnd) never reach: its GL entries are libglremote_gl.so's (gl_entries.h).
bool gl_entries_preloaded(std::string &error) {
    if (gl_dlsym::glibc_dlsym()(RTLD_DEFAULT, "glremote_gl_entry_points")) return true;
    error = "libglremote_gl.so is not preloaded after libglremote.so (the glremote launcher does this)";
    return false;
}

struct BackendKind {
    const char *name;
    glctx_platform platform;
    // The display glcontext opens ("gpu": a GPU through EGL_EXT_platform_device, else
    // Mesa's surfaceless platform; "": none); nullptr and `error` set where it cannot start.
    const char *(*display)(std::string &error);
    bool needs_gl_entries;
};

constexpr BackendKind kBackends[] = {
    {"egl", GLCTX_PLATFORM_EGL, [](std::string &) { return "gpu"; }, false},
    {"glx", GLCTX_PLATFORM_GLX, render_display, false},
    {"osmesa", GLCTX_PLATFORM_OSMESA, [](std::string &) { return ""; }, true},
};

const BackendKind &chosen_kind() {
    const char *name = std::getenv("GLREMOTE_BACKEND");
    if (name == nullptr || *name == '\0') name = "egl";
    for (const BackendKind &kind : kBackends)
        if (std::strcmp(kind.name, name) == 0) return kind;
    fatal("GLREMOTE_BACKEND: unknown back end '%s' (this build has: egl, glx, osmesa)", name);
}

class BareContext : public BackendContext {
  public:
    BareContext(glctx_bare_display *display, glctx_bare_context *context) : display_(display), context_(context) {}
    ~BareContext() override { glctx_bare_destroy(display_, context_); }
    glctx_bare_context *handle() const { return context_; }

  private:
    glctx_bare_display *display_;
    glctx_bare_context *context_;
};

class BareBackend : public Backend {
  public:
    BareBackend(glctx_bare_display *display, glctx_platform platform) : display_(display), platform_(platform) {}
    // The display stays open: the application's atexit handlers may still run GL after ours.
    ~BareBackend() override = default;

    std::string description() const override { return glctx_bare_description(display_); }

    std::unique_ptr<BackendContext> create_context(const ContextRequest &request, BackendContext *share,
                                                   std::string &error) override {
        // OSMesa has no debug or forward-compatible flag; Mesa's debug output still works
        // once the program enables GL_DEBUG_OUTPUT.
        if (platform_ == GLCTX_PLATFORM_OSMESA && (request.debug || request.forward_compatible) &&
            !warned_flags_.exchange(true)) {
            warn("OSMesa makes no debug or forward-compatible contexts; such flags are left out");
        }
        char why[256];
        glctx_bare_context *shared = share ? static_cast<BareContext *>(share)->handle() : nullptr;
        glctx_bare_context *context = glctx_bare_create(display_, &request, shared, why, sizeof why);
        if (!context) {
            error = why;
            return nullptr;
        }
        return std::make_unique<BareContext>(display_, context);
    }

    bool make_current(BackendContext *context) override {
        return glctx_bare_make_current(display_, context ? static_cast<BareContext *>(context)->handle() : nullptr) == 0;
    }

    void *proc_address(const char *name) override { return glctx_bare_proc_address(display_, name); }

  private:
    glctx_bare_display *display_;
    glctx_platform platform_;
    std::atomic<bool> warned_flags_{false};
};

std::unique_ptr<Backend> make_backend(const BackendKind &kind, std::string &error) {
    const char *display = kind.display(error);
    if (!display || (kind.needs_gl_entries && !gl_entries_preloaded(error))) return nullptr;
    // The libraries' functions from glibc's dlsym: glremote's own dlsym answers GL and GLX
    // names with glremote's entries, and a tracer's never answers on a library's handle.
    glctx_set_symbol_lookup(gl_dlsym::glibc_dlsym());
    char why[256];
    glctx_bare_display *opened = glctx_bare_open(kind.platform, *display ? display : nullptr, why, sizeof why);
    if (!opened) {
        error = why;
        return nullptr;
    }
    return std::make_unique<BareBackend>(opened, kind.platform);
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
        std::unique_ptr<Backend> made = make_backend(kind, error);
        if (!made) fatal("back end %s: %s", kind.name, error.c_str());
        stats().set_backend(made->description().c_str());
        chosen = made.release();  // never destroyed: exit handlers may still draw
    });
    return *chosen;
}

}  // namespace glr
