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
