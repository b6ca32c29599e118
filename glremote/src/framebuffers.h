// framebuffers.h - a drawable as one context sees it: a framebuffer object whose
// renderbuffers have the drawable's config and size. To the application it is framebuffer
// 0, the window's: gl_default_framebuffer.cpp translates the names.
//
// Color attachment 0 is the back buffer of a double-buffered drawable, attachment 1 its
// front; a single-buffered drawable has only the front, at attachment 0. A swap exchanges
// the two renderbuffers, so the front holds what was shown.
#pragma once

#include <memory>

#include "fbconfigs.h"
#include "glr_enums.h"
#include "glr_types.h"
#include "readback.h"

namespace glr {
struct ShareGroup;
}

namespace glr {

class Framebuffer {
  public:
    // Made in the current context, of `group`; bound to nothing on return.
    Framebuffer(const FBConfig &config, int width, int height, const ShareGroup *group);
    ~Framebuffer();
    Framebuffer(const Framebuffer &) = delete;
    Framebuffer &operator=(const Framebuffer &) = delete;

    GLuint name() const { return fbo_; }
    int width() const { return width_; }
    int height() const { return height_; }
    bool double_buffered() const { return double_buffered_; }
    // The owning context, current nowhere, is about to go: its objects go with it, not
    // through GL. Returns once the frames read from our renderbuffers have been shown.
    void abandon();
    // Whether `name` is one of our renderbuffers, or of our pixel buffer objects.
    bool owns_renderbuffer(GLuint name) const {
        return name != 0 && (name == color_[0] || name == color_[1] || name == depth_stencil_);
    }
    bool owns_buffer(GLuint name) const { return name != 0 && pbos_ && pbos_->holds(name); }
    // The pixel buffer objects frames of this framebuffer are read into (made on first use).
    PboRing &pbos() {
        if (!pbos_) pbos_ = std::make_unique<PboRing>();
        return *pbos_;
    }
    // New storage of the new size (contents undefined, as a resized window's).
    void resize(int width, int height);
    // glXSwapBuffers: the back buffer becomes the front (what was shown), the front the back.
    void swap_buffers();

    // The attachments a buffer name of the default framebuffer stands for (GL_BACK, GL_FRONT,
    // GL_FRONT_AND_BACK, ...): 0, 1 or 2 of them (0: a name this framebuffer lacks). GL_NONE
    // stands for GL_NONE.
    int attachments(GLenum buffer, GLenum out[2]) const;
    GLenum back_attachment() const { return GL_COLOR_ATTACHMENT0; }
    // The renderbuffer of the back buffer: what a swap shows.
    GLuint back_renderbuffer() const { return color_[0]; }
    GLenum front_attachment() const { return double_buffered_ ? GL_COLOR_ATTACHMENT1 : GL_COLOR_ATTACHMENT0; }
    // Whether drawing with `buffer` as the draw buffer reaches the front (the window).
    bool draws_front(GLenum buffer) const;

    // What the application set and reads back: GL_BACK or GL_FRONT, say.
    GLenum draw_buffer = GL_BACK;
    GLenum read_buffer = GL_BACK;

  private:
    void allocate();
    void attach_colors() const;  // with this framebuffer bound to GL_FRAMEBUFFER

    GLuint fbo_ = 0, color_[2] = {0, 0}, depth_stencil_ = 0;  // color_[0]: the back (or only) buffer
    std::unique_ptr<PboRing> pbos_;  // declared last: freed first, once the frame thread let go
    int width_, height_;
    bool double_buffered_;
    int depth_, stencil_;
    const ShareGroup *group_;  // whose frame thread may be reading a renderbuffer of ours
};

// The application's framebuffer and renderbuffer bindings, put back when this goes.
class BindingGuard {
  public:
    BindingGuard();
    ~BindingGuard();
    BindingGuard(const BindingGuard &) = delete;
    BindingGuard &operator=(const BindingGuard &) = delete;

  private:
    GLint draw_ = 0, read_ = 0, renderbuffer_ = 0;
};

}  // namespace glr
