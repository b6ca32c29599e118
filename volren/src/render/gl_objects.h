// gl_objects.h - owning handles for the few GL objects volren creates.
#pragma once

#include <GL/glew.h>

#include <string>
#include <vector>

namespace volren {

class GlProgram {
 public:
  GlProgram(const char* vertex_src, const std::string& fragment_src);  // throws runtime_error
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  GLuint id() const { return id_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(id_, name); }

 private:
  GLuint id_ = 0;
};

class GlTexture {
 public:
  explicit GlTexture(GLenum target);
  ~GlTexture();
  GlTexture(const GlTexture&) = delete;
  GlTexture& operator=(const GlTexture&) = delete;
  GLuint id() const { return id_; }
  GLenum target() const { return target_; }
  // Linear filtering, clamp to edge on every axis.
  void set_linear_clamped();

 private:
  GLenum target_;
  GLuint id_ = 0;
};

// A colour-only framebuffer of one internal format (GL_RGBA8/16F/32F).
class GlFramebuffer {
 public:
  GlFramebuffer(int width, int height, GLenum internal_format);  // throws runtime_error
  ~GlFramebuffer();
  GlFramebuffer(const GlFramebuffer&) = delete;
  GlFramebuffer& operator=(const GlFramebuffer&) = delete;
  void bind() const;

 private:
  GLuint fbo_ = 0, colour_ = 0;
};

// Throws runtime_error naming `what` if GL reported an error.
void check_gl(const char* what);

}  // namespace volren
