// framebuffers.h - a drawable as one context sees it: a framebuffer object whose
// renderbuffers have the drawable's config and size. To the application it is framebuffer
// 0, the window's: gl_default_framebuffer.cpp translates the names.
#pragma once

#include "fbconfigs.h"
#include "glr_enums.h"
#include "glr_types.h"

namespace glr {

class Framebuffer {
  public:
    // Made in the current context; bound to nothing on return.
    Framebuffer(const FBConfig &config, int width, int height);
    ~Framebuffer();
    Framebuffer(const Framebuffer &) = delete;
    Framebuffer &operator=(const Framebuffer &) = delete;

    GLuint name() const { return fbo_; }
    int width() const { return width_; }
    int height() const { return height_; }
    bool double_buffered() const { return double_buffered_; }
    // The owning context is gone or not current: its objects go with it, not through GL.
    void abandon() { fbo_ = color_ = depth_stencil_ = 0; }
    // New storage of the new size (contents undefined, as a resized window's).
    void resize(int width, int height);

    // The attachment a buffer name of the default framebuffer stands for (GL_BACK:
    // the back buffer; GL_FRONT: the front, which is the back too until front-buffer
    // drawing is built); GL_NONE for GL_NONE, 0 for a name this framebuffer lacks.
    GLenum attachment(GLenum buffer) const;
    // The attachment the swap shows.
    GLenum back_attachment() const { return GL_COLOR_ATTACHMENT0; }

    // What the application set and reads back: GL_BACK or GL_FRONT, say.
    GLenum draw_buffer = GL_BACK;
    GLenum read_buffer = GL_BACK;

  private:
    void allocate();

    GLuint fbo_ = 0, color_ = 0, depth_stencil_ = 0;
    int width_, height_;
    bool double_buffered_;
    int depth_, stencil_;
};

}  // namespace glr
