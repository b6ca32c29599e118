// backend_egl.cpp - contexts on EGL with no surface at all (EGL_KHR_surfaceless_context and
// EGL_KHR_no_config_context): a GPU through EGL_EXT_platform_device where there is one,
// else Mesa's surfaceless platform (llvmpipe on a machine without a GPU).
#include "backend.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

namespace glr {
namespace {

bool has_extension(const char *list, const char *name) {
    const std::size_t n = std::strlen(name);
    for (const char *p = list; p != nullptr && (p = std::strstr(p, name)) != nullptr; p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

class EglContext : public BackendContext {
  public:
    EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
    ~EglContext() override { eglDestroyContext(display_, context_); }
    EGLContext handle() const { return context_; }

  private:
    EGLDisplay display_;
    EGLContext context_;
};

class EglBackend : public Backend {
  public:
    bool start(std::string &error) {
        const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!has_extension(client, "EGL_EXT_platform_base")) {
            error = "EGL: no EGL_EXT_platform_base (is libEGL from libglvnd and Mesa installed?)";
            return false;
        }
        auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (has_extension(client, "EGL_EXT_platform_device")) open_hardware_device(get_platform_display);
        if (display_ == EGL_NO_DISPLAY && has_extension(client, "EGL_MESA_platform_surfaceless")) {
            display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            description_ = "EGL surfaceless";
            if (display_ != EGL_NO_DISPLAY && !eglInitialize(display_, nullptr, nullptr)) display_ = EGL_NO_DISPLAY;
        }
        if (display_ == EGL_NO_DISPLAY) {
            error = "EGL: neither a GPU device nor the surfaceless platform could be initialized";
            return false;
        }
        const char *extensions = eglQueryString(display_, EGL_EXTENSIONS);
        for (const char *needed : {"EGL_KHR_surfaceless_context", "EGL_KHR_create_context"}) {
            if (!has_extension(extensions, needed)) {
                error = description_ + ": no " + needed;
                return false;
            }
        }
        if (!has_extension(extensions, "EGL_KHR_no_config_context") &&
            !has_extension(extensions, "EGL_MESA_configless_context")) {
            error = description_ + ": no EGL_KHR_no_config_context";
            return false;
        }
        return true;
    }

    ~EglBackend() override {
        // Left initialized: the application's atexit handlers may still run GL after ours.
    }

    std::string description() const override { return description_; }

    std::unique_ptr<BackendContext> create_context(const ContextRequest &request, BackendContext *share,
                                                   std::string &error) override {
        EGLint attributes[CONTEXT_ATTRIBUTES_MAX];
        context_request_egl_attributes(&request, 1, attributes);  // EGL_KHR_create_context: start() checked it
        eglBindAPI(EGL_OPENGL_API);  // per thread
        EGLContext share_handle = share ? static_cast<EglContext *>(share)->handle() : EGL_NO_CONTEXT;
        EGLContext context = eglCreateContext(display_, EGL_NO_CONFIG_KHR, share_handle, attributes);
        if (context == EGL_NO_CONTEXT) {
            char code[32];
            std::snprintf(code, sizeof code, "0x%04x", eglGetError());
            error = description_ + ": eglCreateContext failed (EGL error " + code + ")";
            return nullptr;
        }
        return std::make_unique<EglContext>(display_, context);
    }

    bool make_current(BackendContext *context) override {
        eglBindAPI(EGL_OPENGL_API);
        EGLContext handle = context ? static_cast<EglContext *>(context)->handle() : EGL_NO_CONTEXT;
        return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, handle) == EGL_TRUE;
    }

    void *proc_address(const char *name) override {
        return reinterpret_cast<void *>(eglGetProcAddress(name));
    }

  private:
    // The first device that is not Mesa's software one: a GPU.
    void open_hardware_device(PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display) {
        auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
        auto query_string =
            reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (!query_devices || !query_string || !query_devices(16, devices, &count)) return;
        for (EGLint i = 0; i < count; ++i) {
            if (has_extension(query_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
            EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
            if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
                display_ = display;
                description_ = "EGL device " + std::to_string(i);
                return;
            }
        }
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    std::string description_;
};

}  // namespace

std::unique_ptr<Backend> make_egl_backend(std::string &error) {
    auto backend = std::make_unique<EglBackend>();
    if (!backend->start(error)) return nullptr;
    return backend;
}

}  // namespace glr
