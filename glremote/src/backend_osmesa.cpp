// backend_osmesa.cpp - contexts of Mesa's off-screen library, libOSMesa.so.8, opened here
// (so a process of another back end never loads it). Each context is made current on a
// 1x1 buffer, since every drawable the program sees is a framebuffer object.
//
// OSMesa makes its contexts current in Mesa's own dispatch, which libGL's entries (through
// libglvnd) never reach: this back end needs libglremote_gl.so preloaded (gl_entries.h).
#include "backend.h"

#include <GL/osmesa.h>

#include <atomic>

#include "backend_library.h"
#include "gl_dlsym.h"
#include "log.h"

namespace glr {
namespace {

// The OSMesa functions this back end calls.
struct RealOsmesa {
    decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
    decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
    decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
    decltype(&::OSMesaGetProcAddress) GetProcAddress = nullptr;

    bool load(std::string &error) {
        BackendLibrary library("OSMesa", "libOSMesa.so.8", "libosmesa6");
        return library.open(error) && library.find(CreateContextAttribs, "OSMesaCreateContextAttribs", error) &&
               library.find(DestroyContext, "OSMesaDestroyContext", error) &&
               library.find(MakeCurrent, "OSMesaMakeCurrent", error) &&
               library.find(GetProcAddress, "OSMesaGetProcAddress", error);
    }
};

// What OSMesa's own framebuffer renders into: nothing, as the program only ever draws into
// glremote's framebuffer objects. One pixel for every context, which OSMesa may overwrite
// at a flush from any thread; nobody reads it.
unsigned char g_unused_pixel[4];

class OsmesaContext : public BackendContext {
  public:
    OsmesaContext(const RealOsmesa &osmesa, OSMesaContext context) : osmesa_(osmesa), context_(context) {}
    ~OsmesaContext() override { osmesa_.DestroyContext(context_); }
    OSMesaContext handle() const { return context_; }

  private:
    const RealOsmesa &osmesa_;
    OSMesaContext context_;
};

class OsmesaBackend : public Backend {
  public:
    bool start(std::string &error) {
        if (!gl_dlsym::glibc_dlsym()(RTLD_DEFAULT, "glremote_gl_entry_points")) {
            error = "libglremote_gl.so is not preloaded after libglremote.so (the glremote launcher does this)";
            return false;
        }
        return osmesa_.load(error);
    }

    std::string description() const override { return "OSMesa"; }

    std::unique_ptr<BackendContext> create_context(const ContextRequest &request, BackendContext *share,
                                                   std::string &error) override {
        // No depth or stencil buffer of its own: the drawables have theirs.
        int attributes[CONTEXT_ATTRIBUTES_MAX];
        context_request_osmesa_attributes(&request, 0, 0, attributes);
        // OSMesa has no debug or forward-compatible flag; Mesa's debug output still works
        // once the program enables GL_DEBUG_OUTPUT.
        if ((request.debug || request.forward_compatible) && !warned_flags_.exchange(true)) {
            warn("OSMesa makes no debug or forward-compatible contexts; such flags are left out");
        }
        OSMesaContext share_handle = share ? static_cast<OsmesaContext *>(share)->handle() : nullptr;
        OSMesaContext context = osmesa_.CreateContextAttribs(attributes, share_handle);
        if (!context) {
            error = "OSMesa: no such context";
            return nullptr;
        }
        return std::make_unique<OsmesaContext>(osmesa_, context);
    }

    bool make_current(BackendContext *context) override {
        if (!context) return osmesa_.MakeCurrent(nullptr, nullptr, 0, 0, 0);
        return osmesa_.MakeCurrent(static_cast<OsmesaContext *>(context)->handle(), g_unused_pixel,
                                   GL_UNSIGNED_BYTE, 1, 1);
    }

    void *proc_address(const char *name) override {
        return reinterpret_cast<void *>(osmesa_.GetProcAddress(name));
    }

  private:
    RealOsmesa osmesa_;
    std::atomic<bool> warned_flags_{false};
};

}  // namespace

std::unique_ptr<Backend> make_osmesa_backend(std::string &error) {
    auto backend = std::make_unique<OsmesaBackend>();
    if (!backend->start(error)) return nullptr;
    return backend;
}

}  // namespace glr
