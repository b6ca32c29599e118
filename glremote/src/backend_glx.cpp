// backend_glx.cpp - contexts on a GLX display of this machine (the thesis's render server,
// `--backend glx --render-display :0`): each made current on one 1x1 pbuffer, since every
// drawable the program sees is a framebuffer object. GLX is taken from libGL.so.1 opened
// here, through glibc's dlsym, so neither glremote's own GLX entries nor a tracer answer.
#include "backend.h"

#include "xlib_internal.h"  // before glx.h: the wire-to-error hook of Xlib's internals

#include <GL/glx.h>

#include <cstdlib>

#include "backend_library.h"

namespace glr {
namespace {

// The GLX functions this back end calls, from libGL.so.1.
struct RealGlx {
    decltype(&::glXQueryVersion) QueryVersion = nullptr;
    decltype(&::glXChooseFBConfig) ChooseFBConfig = nullptr;
    decltype(&::glXCreatePbuffer) CreatePbuffer = nullptr;
    decltype(&::glXCreateNewContext) CreateNewContext = nullptr;
    decltype(&::glXDestroyContext) DestroyContext = nullptr;
    decltype(&::glXMakeContextCurrent) MakeContextCurrent = nullptr;
    decltype(&::glXGetProcAddressARB) GetProcAddressARB = nullptr;
    PFNGLXCREATECONTEXTATTRIBSARBPROC CreateContextAttribsARB = nullptr;

    bool load(std::string &error) {
        BackendLibrary library("GLX", "libGL.so.1", "libgl1");
        return library.open(error) && library.find(QueryVersion, "glXQueryVersion", error) &&
               library.find(ChooseFBConfig, "glXChooseFBConfig", error) &&
               library.find(CreatePbuffer, "glXCreatePbuffer", error) &&
               library.find(CreateNewContext, "glXCreateNewContext", error) &&
               library.find(DestroyContext, "glXDestroyContext", error) &&
               library.find(MakeContextCurrent, "glXMakeContextCurrent", error) &&
               library.find(GetProcAddressARB, "glXGetProcAddressARB", error);
    }
};

// Errors of the render display are glremote's own (a version the driver lacks): dropped.
Bool drop_error(Display *, XErrorEvent *, xError *) { return False; }

class GlxContext : public BackendContext {
  public:
    GlxContext(const RealGlx &glx, Display *display, GLXContext context)
        : glx_(glx), display_(display), context_(context) {}
    ~GlxContext() override { glx_.DestroyContext(display_, context_); }
    GLXContext handle() const { return context_; }

  private:
    const RealGlx &glx_;
    Display *display_;
    GLXContext context_;
};

class GlxBackend : public Backend {
  public:
    bool start(std::string &error) {
        const char *name = std::getenv("GLREMOTE_RENDER_DISPLAY");
        if (!name || !*name) {
            error = "GLX: no render display (--render-display)";
            return false;
        }
        if (!glx_.load(error)) return false;
        display_ = XOpenDisplay(name);
        if (!display_) {
            error = std::string("GLX: cannot open the render display '") + name + "'";
            return false;
        }
        for (int code = 1; code < 256; ++code) XESetWireToError(display_, code, drop_error);
        int major = 0, minor = 0;
        if (!glx_.QueryVersion(display_, &major, &minor) || major * 10 + minor < 13) {
            error = std::string("GLX: '") + name + "' has no GLX 1.3";
            return false;
        }
        glx_.CreateContextAttribsARB = reinterpret_cast<PFNGLXCREATECONTEXTATTRIBSARBPROC>(
            glx_.GetProcAddressARB(reinterpret_cast<const GLubyte *>("glXCreateContextAttribsARB")));
        const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, None};
        int count = 0;
        GLXFBConfig *configs = glx_.ChooseFBConfig(display_, DefaultScreen(display_), attributes, &count);
        if (!configs || count == 0) {
            error = std::string("GLX: '") + name + "' has no pbuffer config";
            return false;
        }
        config_ = configs[0];
        XFree(configs);
        const int size[] = {GLX_PBUFFER_WIDTH, 1, GLX_PBUFFER_HEIGHT, 1, None};
        pbuffer_ = glx_.CreatePbuffer(display_, config_, size);
        description_ = std::string("GLX on ") + name;
        return pbuffer_ != None;
    }

    std::string description() const override { return description_; }

    std::unique_ptr<BackendContext> create_context(const ContextRequest &request, BackendContext *share,
                                                   std::string &error) override {
        GLXContext share_handle = share ? static_cast<GlxContext *>(share)->handle() : nullptr;
        GLXContext context = nullptr;
        if (context_request_is_default(&request)) {
            context = glx_.CreateNewContext(display_, config_, GLX_RGBA_TYPE, share_handle, True);
        } else if (glx_.CreateContextAttribsARB) {
            int attributes[CONTEXT_ATTRIBUTES_MAX];
            context_request_glx_attributes(&request, attributes);
            context = glx_.CreateContextAttribsARB(display_, config_, share_handle, True, attributes);
        }
        XSync(display_, False);  // its errors, if any, arrive (and are dropped) now
        if (!context) {
            error = description_ + ": no such context";
            return nullptr;
        }
        return std::make_unique<GlxContext>(glx_, display_, context);
    }

    bool make_current(BackendContext *context) override {
        if (!context) return glx_.MakeContextCurrent(display_, None, None, nullptr);
        return glx_.MakeContextCurrent(display_, pbuffer_, pbuffer_, static_cast<GlxContext *>(context)->handle());
    }

    void *proc_address(const char *name) override {
        return reinterpret_cast<void *>(glx_.GetProcAddressARB(reinterpret_cast<const GLubyte *>(name)));
    }

  private:
    RealGlx glx_;
    Display *display_ = nullptr;
    GLXFBConfig config_ = nullptr;
    GLXPbuffer pbuffer_ = None;
    std::string description_;
};

}  // namespace

std::unique_ptr<Backend> make_glx_backend(std::string &error) {
    auto backend = std::make_unique<GlxBackend>();
    if (!backend->start(error)) return nullptr;
    return backend;
}

}  // namespace glr
