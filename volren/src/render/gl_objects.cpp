#include "render/gl_objects.h"

#include <stdexcept>

namespace volren {

namespace {

// Throws with the info log if `status` of a shader or program is false;
// `remove` deletes the object first.
template <typename GetIv, typename GetLog, typename Remove>
void check_status(GLuint id, GLenum status, GetIv get_iv, GetLog get_log, Remove remove, const char* what) {
  GLint ok = 0;
  get_iv(id, status, &ok);
  if (ok) return;
  char log[2048] = "";
  get_log(id, sizeof log, nullptr, log);
  remove(id);
  throw std::runtime_error(std::string(what) + log);
}

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  check_status(s, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, glDeleteShader, "shader compilation failed: ");
  return s;
}

}  // namespace

GlProgram::GlProgram(const char* vertex_src, const std::string& fragment_src) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_src);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_src.c_str());
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  check_status(id_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, glDeleteProgram, "shader link failed: ");
}

GlProgram::~GlProgram() { glDeleteProgram(id_); }

GlTexture::GlTexture(GLenum target) : target_(target) { glGenTextures(1, &id_); }
GlTexture::~GlTexture() { glDeleteTextures(1, &id_); }

void GlTexture::set_linear_clamped() {
  glBindTexture(target_, id_);
  glTexParameteri(target_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(target_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(target_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(target_, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

GlFramebuffer::GlFramebuffer(int width, int height, GLenum internal_format) {
  glGenFramebuffers(1, &fbo_);
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, internal_format, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("the render target is not supported by this driver");
}

GlFramebuffer::~GlFramebuffer() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &colour_);
}

void GlFramebuffer::bind() const { glBindFramebuffer(GL_FRAMEBUFFER, fbo_); }

void check_gl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    throw std::runtime_error(std::string(what) + ": GL error 0x" + [e] {
      char b[16];
      snprintf(b, sizeof b, "%04x", e);
      return std::string(b);
    }());
}

}  // namespace volren
