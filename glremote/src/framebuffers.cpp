#include "framebuffers.h"

#include <utility>

#include "frame_pipeline.h"
#include "gl_real.h"

namespace glr {

BindingGuard::BindingGuard() {
    gl().GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_);
    gl().GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_);
    gl().GetIntegerv(GL_RENDERBUFFER_BINDING, &renderbuffer_);
}

BindingGuard::~BindingGuard() {
    gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(draw_));
    gl().BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_));
    gl().BindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(renderbuffer_));
}

Framebuffer::Framebuffer(const FBConfig &config, int width, int height, const ShareGroup *group)
    : width_(width), height_(height), double_buffered_(config.double_buffer), depth_(config.depth),
      stencil_(config.stencil), group_(group) {
    if (!double_buffered_) draw_buffer = read_buffer = GL_FRONT;
    gl().GenFramebuffers(1, &fbo_);
    gl().GenRenderbuffers(double_buffered_ ? 2 : 1, color_);
    if (depth_ > 0 || stencil_ > 0) gl().GenRenderbuffers(1, &depth_stencil_);
    allocate();
}

Framebuffer::~Framebuffer() {
    if (fbo_ == 0) return;  // abandoned
    pipeline().release_renderbuffers(group_, color_, 2);
    gl().DeleteFramebuffers(1, &fbo_);
    const GLuint renderbuffers[] = {color_[0], color_[1], depth_stencil_};
    gl().DeleteRenderbuffers(3, renderbuffers);  // the zeros are ignored
}

void Framebuffer::abandon() {
    // A frame read after the context is gone can reach the context's freed driver state:
    // llvmpipe's glReadPixels did, now and then, at the exit of programs that destroy their
    // context after their last swap.
    pipeline().finish_renderbuffers(group_, color_, 2);
    fbo_ = color_[0] = color_[1] = depth_stencil_ = 0;
    if (pbos_) pbos_->abandon();
}

void Framebuffer::resize(int width, int height) {
    if (width == width_ && height == height_) return;
    width_ = width;
    height_ = height;
    allocate();
}

void Framebuffer::allocate() {
    pipeline().release_renderbuffers(group_, color_, 2);  // new storage: no frame may read the old
    BindingGuard guard;
    for (GLuint color : color_) {
        if (color == 0) continue;
        gl().BindRenderbuffer(GL_RENDERBUFFER, color);
        gl().RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
    }
    if (depth_stencil_) {
        gl().BindRenderbuffer(GL_RENDERBUFFER, depth_stencil_);
        gl().RenderbufferStorage(GL_RENDERBUFFER, stencil_ > 0 ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24,
                                 width_, height_);
    }
    gl().BindFramebuffer(GL_FRAMEBUFFER, fbo_);  // draw and read: glReadBuffer is the read binding's
    attach_colors();
    if (depth_stencil_) {
        gl().FramebufferRenderbuffer(GL_FRAMEBUFFER, stencil_ > 0 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                     GL_RENDERBUFFER, depth_stencil_);
    }
    GLenum draw[2], read[2];
    gl().DrawBuffers(attachments(draw_buffer, draw), draw);
    if (attachments(read_buffer, read) > 0) gl().ReadBuffer(read[0]);
}

void Framebuffer::attach_colors() const {
    gl().FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_[0]);
    if (double_buffered_)
        gl().FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, color_[1]);
}

void Framebuffer::swap_buffers() {
    if (!double_buffered_) return;
    // The front becomes the back, which the program draws into next: no frame may read it.
    pipeline().release_renderbuffers(group_, &color_[1], 1);
    std::swap(color_[0], color_[1]);
    BindingGuard guard;
    gl().BindFramebuffer(GL_FRAMEBUFFER, fbo_);
    attach_colors();
}

int Framebuffer::attachments(GLenum buffer, GLenum out[2]) const {
    switch (buffer) {
    case GL_NONE: out[0] = GL_NONE; return 1;
    case GL_BACK:
    case GL_BACK_LEFT:
        if (!double_buffered_) return 0;
        out[0] = back_attachment();
        return 1;
    case GL_FRONT:
    case GL_FRONT_LEFT:
        out[0] = front_attachment();
        return 1;
    case GL_LEFT:
    case GL_FRONT_AND_BACK:
        out[0] = front_attachment();
        if (!double_buffered_) return 1;
        out[1] = back_attachment();
        return 2;
    default: return 0;
    }
}

bool Framebuffer::draws_front(GLenum buffer) const {
    GLenum names[2];
    const int n = attachments(buffer, names);
    for (int i = 0; i < n; ++i)
        if (names[i] == front_attachment()) return true;
    return false;
}

}  // namespace glr
