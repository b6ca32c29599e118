// gl_context.h - a headless GL 3.3 core context with our loader initialized.
//
// OSMesa is the default; EGL (surfaceless, or the device platform) when asked.
// Include <GL/glew.h> (the generated subset loader) before using GL calls.
#pragma once

#include <string>

struct glctx;

namespace volren {

enum class ContextPlatform { osmesa, egl_surfaceless, egl_device };

ContextPlatform parse_context_platform(const std::string& s);  // throws InputError
const char* context_platform_name(ContextPlatform p);

// Turns off llvmpipe's 8-bit texture sampling path (GALLIVM_PERF=
// no_aos_sampling, added to a value the user set): its 8-bit weights put a
// GL_R8 texture 10.6 LSB from a float one. Programs call it first thing in
// main, before MPI's threads or any GL; GlContext calls it too, for the
// programs that do not.
void prefer_exact_texture_filtering();

class GlContext {
 public:
  explicit GlContext(ContextPlatform p);  // throws std::runtime_error
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  ContextPlatform platform() const { return platform_; }
  const std::string& renderer() const { return renderer_; }
  int max_3d_texture_size() const { return max_3d_; }
  int max_image_size() const { return max_image_; }  // FBO and viewport limit

 private:
  ContextPlatform platform_;
  glctx* ctx_ = nullptr;
  std::string renderer_;
  int max_3d_ = 0, max_image_ = 0;
};

}  // namespace volren
