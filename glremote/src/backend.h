// backend.h - where glremote's GL runs: one small interface over the bare contexts of
// common/glcontext (glcontext_bare.h), whose platform files (EGL, GLX, OSMesa) are the
// project's one context maker (backend.cpp).
//
// A back end makes GL contexts and makes them current with no window of its own; every
// drawable the application sees is a framebuffer object inside that context
// (framebuffers.h), so the back ends never deal with windows, pixel formats or readback.
#pragma once

#include <memory>
#include <string>

#include "context_request.h"

namespace glr {

// Version, profile and flags (0.0: the back end's default, legacy context); the attribute
// lists each back end passes are built from it once, in common/glcontext.
using ContextRequest = context_request;

// One GL context of a back end; destroyed with its owner.
class BackendContext {
  public:
    virtual ~BackendContext() = default;
};

class Backend {
  public:
    virtual ~Backend() = default;
    // What the back end runs on, for --stats and errors: "EGL device 0", "EGL surfaceless", "OSMesa".
    virtual std::string description() const = 0;
    // nullptr and `error` set when the back end cannot make such a context.
    virtual std::unique_ptr<BackendContext> create_context(const ContextRequest &request, BackendContext *share,
                                                           std::string &error) = 0;
    // Makes `context` current on the calling thread; nullptr releases the current one.
    virtual bool make_current(BackendContext *context) = 0;
    // A GL function of the back end's library, or nullptr.
    virtual void *proc_address(const char *name) = 0;
};

// Whether the back end GLREMOTE_BACKEND names needs libglremote_gl.so's GL entries
// (gl_entries.h); known before the back end starts.
bool backend_needs_gl_entries();

// The process's back end, chosen by GLREMOTE_BACKEND and made on first use. A back end
// that cannot start is fatal: one `glremote: error:` line and exit 1.
Backend &backend();

// The calling thread is glremote's own (spyglass traces nothing on it); first thing on it.
void mark_own_thread();

}  // namespace glr
