#include "render/gl_context.h"

#include <GL/glew.h>

// Only the project's generated header defines this; a system GLEW found
// first on the include path would fail here, not at run time.
#ifndef GLEW_ERROR_NO_CONTEXT
#error "volren must be built against the project's generated GL/glew.h (volren_glew)"
#endif

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/error.h"
#include "glcontext.h"

namespace volren {

ContextPlatform parse_context_platform(const std::string& s) {
  if (s == "osmesa") return ContextPlatform::osmesa;
  if (s == "egl" || s == "egl-surfaceless") return ContextPlatform::egl_surfaceless;
  if (s == "egl-device") return ContextPlatform::egl_device;
  throw InputError("--context", "unknown context '" + s + "' (expected osmesa, egl, egl-device)");
}

const char* context_platform_name(ContextPlatform p) {
  switch (p) {
    case ContextPlatform::osmesa: return "osmesa";
    case ContextPlatform::egl_surfaceless: return "egl";
    case ContextPlatform::egl_device: return "egl-device";
  }
  return "unknown";
}

// llvmpipe filters 8-bit textures on a fast path (gallivm's AoS sampling)
// whose weights and results are 8-bit: on the stent quantized to 8 bits that
// put an 8-bit texture 10.6 LSB from a float one, and made it 40% slower.
// Mesa reads GALLIVM_PERF when it makes its first screen.
void prefer_exact_texture_filtering() {
  const char* set = std::getenv("GALLIVM_PERF");
  std::string flags = set ? set : "";
  if (flags.find("no_aos_sampling") != std::string::npos) return;
  flags += flags.empty() ? "no_aos_sampling" : ",no_aos_sampling";
  setenv("GALLIVM_PERF", flags.c_str(), 1);
}

GlContext::GlContext(ContextPlatform p) : platform_(p) {
  prefer_exact_texture_filtering();
  glctx_options o;
  glctx_default_options(&o);
  o.platform = p == ContextPlatform::osmesa ? GLCTX_PLATFORM_OSMESA : GLCTX_PLATFORM_EGL;
  o.display = p == ContextPlatform::egl_device ? "device" : "surfaceless";
  o.major = 3;
  o.minor = 3;
  o.profile = GLCTX_PROFILE_CORE;
  char err[256] = "";
  ctx_ = glctx_create(&o, err, sizeof err);
  if (!ctx_) throw std::runtime_error(std::string("cannot create a GL 3.3 core context: ") + err);
  const GLenum status = glewInit();
  if (status != GLEW_OK) {
    glctx_destroy(ctx_);
    throw std::runtime_error(std::string("glewInit: ") +
                             reinterpret_cast<const char*>(glewGetErrorString(status)));
  }
  if (!GLEW_VERSION_3_3) {
    glctx_destroy(ctx_);
    throw std::runtime_error("the driver does not offer OpenGL 3.3");
  }
  renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_3d_);
  GLint rb = 0, tex = 0, vp[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &rb);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &tex);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vp);
  max_image_ = std::min({rb, tex, vp[0], vp[1]});
}

GlContext::~GlContext() { glctx_destroy(ctx_); }

}  // namespace volren
