#include "framebuffers.h"

#include "gl_real.h"
#include "log.h"

namespace glr {

Framebuffer::Framebuffer(const FBConfig &config, int width, int height)
    : width_(width), height_(height), double_buffered_(config.double_buffer), depth_(config.depth),
      stencil_(config.stencil) {
    if (!double_buffered_) draw_buffer = read_buffer = GL_FRONT;
    gl().GenFramebuffers(1, &fbo_);
    gl().GenRenderbuffers(1, &color_);
    if (depth_ > 0 || stencil_ > 0) gl().GenRenderbuffers(1, &depth_stencil_);
    allocate();
}

Framebuffer::~Framebuffer() {
    if (fbo_ == 0) return;  // abandoned
    gl().DeleteFramebuffers(1, &fbo_);
    GLuint renderbuffers[] = {color_, depth_stencil_};
    gl().DeleteRenderbuffers(depth_stencil_ ? 2 : 1, renderbuffers);
}

void Framebuffer::resize(int width, int height) {
    if (width == width_ && height == height_) return;
    width_ = width;
    height_ = height;
    allocate();
}

void Framebuffer::allocate() {
    GLint renderbuffer = 0, draw = 0, read = 0;
    gl().GetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer);
    gl().GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
    gl().GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read);
    const GLenum depth_format = stencil_ > 0 ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24;
    const GLenum depth_attachment = stencil_ > 0 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    gl().BindRenderbuffer(GL_RENDERBUFFER, color_);
    gl().RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    if (depth_stencil_) {
        gl().BindRenderbuffer(GL_RENDERBUFFER, depth_stencil_);
        gl().RenderbufferStorage(GL_RENDERBUFFER, depth_format, width_, height_);
    }
    gl().BindFramebuffer(GL_FRAMEBUFFER, fbo_);  // draw and read: glReadBuffer is the read binding's
    gl().FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    if (depth_stencil_)
        gl().FramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, depth_attachment, GL_RENDERBUFFER, depth_stencil_);
    gl().DrawBuffer(attachment(draw_buffer));
    gl().ReadBuffer(attachment(read_buffer));
    gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw));
    gl().BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read));
    gl().BindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(renderbuffer));
}

GLenum Framebuffer::attachment(GLenum buffer) const {
    switch (buffer) {
    case GL_NONE: return GL_NONE;
    case GL_BACK:
    case GL_BACK_LEFT:
        return double_buffered_ ? GL_COLOR_ATTACHMENT0 : 0;
    case GL_FRONT:
    case GL_FRONT_LEFT:
    case GL_LEFT:
    case GL_FRONT_AND_BACK:
        // One color buffer for now: front-buffer drawing is the next step of glremote.
        return GL_COLOR_ATTACHMENT0;
    default: return 0;
    }
}

}  // namespace glr
