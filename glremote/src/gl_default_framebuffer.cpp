// gl_default_framebuffer.cpp - framebuffer 0 as the application knows it.
//
// The drawable is a framebuffer object of glremote's, so the few GL calls that name the
// default framebuffer or its buffers are answered here: binding 0 binds glremote's object,
// GL_BACK and GL_FRONT name its attachments, deleting the bound framebuffer binds the
// drawable's again (and never deletes it), deleting renderbuffers or buffers never deletes
// glremote's own, and queries give back what the application set. Everything else goes
// straight to the back end's GL.
#include <algorithm>
#include <cstring>
#include <vector>

#include "contexts.h"
#include "displays.h"
#include "gl_overrides.h"
#include "gl_real.h"
#include "glr_enums.h"

namespace glr {
namespace {

// The framebuffer glremote draws for `target` while the application has 0 bound; else nullptr.
Framebuffer *default_framebuffer(GLenum target) {
    Current &now = current();
    if (!now.context) return nullptr;
    if (target == GL_READ_FRAMEBUFFER)
        return now.context->app_read_binding == 0 ? now.read_framebuffer : nullptr;
    return now.context->app_draw_binding == 0 ? now.draw_framebuffer : nullptr;
}

// An attachment name of the default framebuffer (GL_BACK_LEFT, GL_DEPTH, ...) as ours.
GLenum default_attachment(Framebuffer &framebuffer, GLenum attachment) {
    GLenum names[2];
    switch (attachment) {
    case GL_DEPTH: return GL_DEPTH_ATTACHMENT;
    case GL_STENCIL: return GL_STENCIL_ATTACHMENT;
    case GL_FRONT_LEFT:
    case GL_BACK_LEFT: return framebuffer.attachments(attachment, names) == 1 ? names[0] : 0;
    default: return 0;
    }
}

// The value glremote answers for `pname`, where it differs from the object's own.
bool default_framebuffer_value(GLenum pname, GLint64 &value) {
    Current &now = current();
    if (!now.context) return false;
    switch (pname) {
    case GL_DRAW_FRAMEBUFFER_BINDING: value = now.context->app_draw_binding; return true;
    case GL_READ_FRAMEBUFFER_BINDING: value = now.context->app_read_binding; return true;
    }
    if (Framebuffer *draw = default_framebuffer(GL_DRAW_FRAMEBUFFER)) {
        switch (pname) {
        case GL_DRAW_BUFFER:
        case GL_DRAW_BUFFER0: value = draw->draw_buffer; return true;
        case GL_DOUBLEBUFFER: value = draw->double_buffered(); return true;
        }
    }
    if (Framebuffer *read = default_framebuffer(GL_READ_FRAMEBUFFER); read && pname == GL_READ_BUFFER) {
        value = read->read_buffer;
        return true;
    }
    return false;
}

template <typename T, typename Real>
void get(GLenum pname, T *data, Real real) {
    real(pname, data);
    GLint64 value = 0;
    if (data && default_framebuffer_value(pname, value)) *data = static_cast<T>(value);
}

void bind_framebuffer(GLenum target, GLuint framebuffer) {
    Current &now = current();
    if (now.context) {
        if (target == GL_FRAMEBUFFER || target == GL_DRAW_FRAMEBUFFER) now.context->app_draw_binding = framebuffer;
        if (target == GL_FRAMEBUFFER || target == GL_READ_FRAMEBUFFER) now.context->app_read_binding = framebuffer;
    }
    if (framebuffer != 0 || !now.context) {
        gl().BindFramebuffer(target, framebuffer);
        return;
    }
    if (target == GL_FRAMEBUFFER || target == GL_DRAW_FRAMEBUFFER)
        gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, now.draw_framebuffer ? now.draw_framebuffer->name() : 0);
    if (target == GL_FRAMEBUFFER || target == GL_READ_FRAMEBUFFER)
        gl().BindFramebuffer(GL_READ_FRAMEBUFFER, now.read_framebuffer ? now.read_framebuffer->name() : 0);
    if (target != GL_FRAMEBUFFER && target != GL_DRAW_FRAMEBUFFER && target != GL_READ_FRAMEBUFFER)
        gl().BindFramebuffer(target, 0);  // GL's own error
}

// Whether `name` is one of glremote's framebuffer objects in the current context (a
// drawable's), which the program never made and must not delete.
bool is_drawable_framebuffer(const Context &context, GLuint name) {
    for (const auto &[drawable, framebuffer] : context.framebuffers)
        if (framebuffer->name() == name) return true;
    return false;
}

// Of `names`, those that are not objects of glremote's in the current context's share group
// (a drawable's renderbuffers, the pixel buffers frames are read into): a program that
// deletes names it never made (1 to 16, say) deletes nothing of the drawables'.
std::vector<GLuint> program_names(GLsizei n, const GLuint *names, bool (Framebuffer::*ours)(GLuint) const) {
    std::vector<GLuint> theirs;
    std::lock_guard lock(registry_lock());
    const ShareGroup *group = current().context->group.get();
    for (GLsizei i = 0; i < n; ++i) {
        const GLuint name = names[i];
        if (!group_has_framebuffer(group, [&](const Framebuffer &f) { return (f.*ours)(name); }))
            theirs.push_back(name);
    }
    return theirs;
}

template <typename Delete>
void delete_program_names(GLsizei n, const GLuint *names, bool (Framebuffer::*ours)(GLuint) const, Delete remove) {
    if (!current().context || n <= 0 || names == nullptr) {
        remove(n, names);  // GL's own error, or nothing to do
        return;
    }
    const std::vector<GLuint> theirs = program_names(n, names, ours);
    remove(static_cast<GLsizei>(theirs.size()), theirs.data());
}

// GL 4.6, 9.2: deleting the bound framebuffer binds 0 in its place, which here is the drawable's.
void delete_framebuffers(GLsizei n, const GLuint *names) {
    Current &now = current();
    if (!now.context || n <= 0 || names == nullptr) {
        gl().DeleteFramebuffers(n, names);  // GL's own error, or nothing to do
        return;
    }
    std::vector<GLuint> theirs;
    {
        std::lock_guard lock(registry_lock());
        for (GLsizei i = 0; i < n; ++i)
            if (!is_drawable_framebuffer(*now.context, names[i])) theirs.push_back(names[i]);
    }
    gl().DeleteFramebuffers(static_cast<GLsizei>(theirs.size()), theirs.data());
    auto deleted = [&](GLuint bound) {
        return bound != 0 && std::find(theirs.begin(), theirs.end(), bound) != theirs.end();
    };
    if (deleted(now.context->app_draw_binding)) bind_framebuffer(GL_DRAW_FRAMEBUFFER, 0);
    if (deleted(now.context->app_read_binding)) bind_framebuffer(GL_READ_FRAMEBUFFER, 0);
}

}  // namespace
}  // namespace glr

using namespace glr;

#define GLR_GL_EXPORT extern "C" __attribute__((visibility("default")))

GLR_GL_EXPORT void glBindFramebuffer(GLenum target, GLuint framebuffer) { bind_framebuffer(target, framebuffer); }
GLR_GL_EXPORT void glBindFramebufferEXT(GLenum target, GLuint framebuffer) { bind_framebuffer(target, framebuffer); }

GLR_GL_EXPORT void glDeleteFramebuffers(GLsizei n, const GLuint *framebuffers) {
    delete_framebuffers(n, framebuffers);
}
GLR_GL_EXPORT void glDeleteFramebuffersEXT(GLsizei n, const GLuint *framebuffers) {
    delete_framebuffers(n, framebuffers);
}

GLR_GL_EXPORT void glDeleteRenderbuffers(GLsizei n, const GLuint *renderbuffers) {
    delete_program_names(n, renderbuffers, &Framebuffer::owns_renderbuffer, gl().DeleteRenderbuffers);
}
GLR_GL_EXPORT void glDeleteRenderbuffersEXT(GLsizei n, const GLuint *renderbuffers) {
    delete_program_names(n, renderbuffers, &Framebuffer::owns_renderbuffer, gl().DeleteRenderbuffers);
}
GLR_GL_EXPORT void glDeleteBuffers(GLsizei n, const GLuint *buffers) {
    delete_program_names(n, buffers, &Framebuffer::owns_buffer, gl().DeleteBuffers);
}
GLR_GL_EXPORT void glDeleteBuffersARB(GLsizei n, const GLuint *buffers) {
    delete_program_names(n, buffers, &Framebuffer::owns_buffer, gl().DeleteBuffers);
}

GLR_GL_EXPORT void glDrawBuffer(GLenum buf) {
    Framebuffer *framebuffer = default_framebuffer(GL_DRAW_FRAMEBUFFER);
    GLenum names[2];
    const int n = framebuffer ? framebuffer->attachments(buf, names) : 0;
    if (n == 0) {
        gl().DrawBuffer(buf);  // an application object's, or a name the drawable lacks: GL's error
        return;
    }
    gl().DrawBuffers(n, names);
    framebuffer->draw_buffer = buf;
}

GLR_GL_EXPORT void glDrawBuffers(GLsizei n, const GLenum *bufs) {
    Framebuffer *framebuffer = default_framebuffer(GL_DRAW_FRAMEBUFFER);
    // The default framebuffer takes one buffer name, of its own (GL 4.6, 17.4.1).
    GLenum names[2];
    const int count = framebuffer && n == 1 ? framebuffer->attachments(bufs[0], names) : 0;
    if (count == 0) {
        gl().DrawBuffers(n, bufs);
        return;
    }
    gl().DrawBuffers(count, names);
    framebuffer->draw_buffer = bufs[0];
}

GLR_GL_EXPORT void glReadBuffer(GLenum src) {
    Framebuffer *framebuffer = default_framebuffer(GL_READ_FRAMEBUFFER);
    GLenum names[2];
    const int n = framebuffer && src != GL_FRONT_AND_BACK ? framebuffer->attachments(src, names) : 0;
    if (n == 0) {
        gl().ReadBuffer(src);
        return;
    }
    gl().ReadBuffer(names[0]);
    framebuffer->read_buffer = src;
}

// glFlush and glFinish show the front buffer where the program draws into it: a
// single-buffered window, or glDrawBuffer(GL_FRONT) (GLX 1.4, 2.2: drawing to the front
// appears on the screen by the next flush).
GLR_GL_EXPORT void glFlush(void) {
    gl().Flush();
    show_front_buffer();
}

// glFinish: also every frame shown so far is on the X server when it returns.
GLR_GL_EXPORT void glFinish(void) {
    gl().Finish();
    show_front_buffer();
    finish_frames();
}

// A program sets its viewport after its window changed size, so that is when the
// framebuffer follows the window (as VirtualGL does); the swap checks again.
GLR_GL_EXPORT void glViewport(GLint x, GLint y, GLsizei width, GLsizei height) {
    follow_window_size();
    gl().Viewport(x, y, width, height);
}

GLR_GL_EXPORT void glGetFramebufferAttachmentParameteriv(GLenum target, GLenum attachment, GLenum pname,
                                                         GLint *params) {
    Framebuffer *framebuffer = default_framebuffer(target == GL_FRAMEBUFFER ? GL_DRAW_FRAMEBUFFER : target);
    const GLenum mapped = framebuffer ? default_attachment(*framebuffer, attachment) : 0;
    if (mapped == 0) {
        gl().GetFramebufferAttachmentParameteriv(target, attachment, pname, params);
        return;
    }
    gl().GetFramebufferAttachmentParameteriv(target, mapped, pname, params);
    if (pname == GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE && *params == GL_RENDERBUFFER) *params = GL_FRAMEBUFFER_DEFAULT;
}

GLR_GL_EXPORT void glGetIntegerv(GLenum pname, GLint *data) { get(pname, data, gl().GetIntegerv); }
GLR_GL_EXPORT void glGetInteger64v(GLenum pname, GLint64 *data) { get(pname, data, gl().GetInteger64v); }
GLR_GL_EXPORT void glGetFloatv(GLenum pname, GLfloat *data) { get(pname, data, gl().GetFloatv); }
GLR_GL_EXPORT void glGetDoublev(GLenum pname, GLdouble *data) { get(pname, data, gl().GetDoublev); }
GLR_GL_EXPORT void glGetBooleanv(GLenum pname, GLboolean *data) {
    gl().GetBooleanv(pname, data);
    GLint64 value = 0;
    if (data && default_framebuffer_value(pname, value)) *data = value != 0 ? GL_TRUE : GL_FALSE;
}

namespace glr {

glr_proc gl_override(const char *name) {
    static const struct {
        const char *name;
        glr_proc function;
    } kOverrides[] = {
        {"glBindFramebuffer", reinterpret_cast<glr_proc>(glBindFramebuffer)},
        {"glBindFramebufferEXT", reinterpret_cast<glr_proc>(glBindFramebufferEXT)},
        {"glDeleteFramebuffers", reinterpret_cast<glr_proc>(glDeleteFramebuffers)},
        {"glDeleteFramebuffersEXT", reinterpret_cast<glr_proc>(glDeleteFramebuffersEXT)},
        {"glDeleteRenderbuffers", reinterpret_cast<glr_proc>(glDeleteRenderbuffers)},
        {"glDeleteRenderbuffersEXT", reinterpret_cast<glr_proc>(glDeleteRenderbuffersEXT)},
        {"glDeleteBuffers", reinterpret_cast<glr_proc>(glDeleteBuffers)},
        {"glDeleteBuffersARB", reinterpret_cast<glr_proc>(glDeleteBuffersARB)},
        {"glDrawBuffer", reinterpret_cast<glr_proc>(glDrawBuffer)},
        {"glDrawBuffers", reinterpret_cast<glr_proc>(glDrawBuffers)},
        {"glDrawBuffersARB", reinterpret_cast<glr_proc>(glDrawBuffers)},
        {"glReadBuffer", reinterpret_cast<glr_proc>(glReadBuffer)},
        {"glGetFramebufferAttachmentParameteriv", reinterpret_cast<glr_proc>(glGetFramebufferAttachmentParameteriv)},
        {"glGetIntegerv", reinterpret_cast<glr_proc>(glGetIntegerv)},
        {"glGetInteger64v", reinterpret_cast<glr_proc>(glGetInteger64v)},
        {"glGetFloatv", reinterpret_cast<glr_proc>(glGetFloatv)},
        {"glGetDoublev", reinterpret_cast<glr_proc>(glGetDoublev)},
        {"glGetBooleanv", reinterpret_cast<glr_proc>(glGetBooleanv)},
        {"glFlush", reinterpret_cast<glr_proc>(glFlush)},
        {"glViewport", reinterpret_cast<glr_proc>(glViewport)},
        {"glFinish", reinterpret_cast<glr_proc>(glFinish)},
    };
    for (const auto &entry : kOverrides)
        if (std::strcmp(entry.name, name) == 0) return entry.function;
    return nullptr;
}

}  // namespace glr
