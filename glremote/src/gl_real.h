// gl_real.h - the GL functions glremote itself calls, from the back end's library.
//
// They come from the back end's proc-address call, never from a symbol lookup, so neither
// glremote's own GL entry points (gl_default_framebuffer.cpp) nor a tracer's see them.
#pragma once

#include "glr_types.h"

namespace glr {

#define GLR_REAL_GL_FUNCTIONS(X)                                                                   \
    X(void, BindFramebuffer, GLenum, GLuint)                                                       \
    X(void, GenFramebuffers, GLsizei, GLuint *)                                                    \
    X(void, DeleteFramebuffers, GLsizei, const GLuint *)                                           \
    X(void, FramebufferRenderbuffer, GLenum, GLenum, GLenum, GLuint)                               \
    X(void, GenRenderbuffers, GLsizei, GLuint *)                                                   \
    X(void, DeleteRenderbuffers, GLsizei, const GLuint *)                                          \
    X(void, BindRenderbuffer, GLenum, GLuint)                                                      \
    X(void, RenderbufferStorage, GLenum, GLenum, GLsizei, GLsizei)                                 \
    X(void, GetFramebufferAttachmentParameteriv, GLenum, GLenum, GLenum, GLint *)                 \
    X(void, DrawBuffer, GLenum)                                                                    \
    X(void, DrawBuffers, GLsizei, const GLenum *)                                                  \
    X(void, ReadBuffer, GLenum)                                                                    \
    X(void, ReadPixels, GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void *)                    \
    X(void, GetIntegerv, GLenum, GLint *)                                                          \
    X(void, GetBooleanv, GLenum, GLboolean *)                                                      \
    X(void, GetFloatv, GLenum, GLfloat *)                                                          \
    X(void, GetDoublev, GLenum, GLdouble *)                                                        \
    X(void, GetInteger64v, GLenum, GLint64 *)                                                      \
    X(void, PixelStorei, GLenum, GLint)                                                            \
    X(void, BindBuffer, GLenum, GLuint)                                                            \
    X(void, Viewport, GLint, GLint, GLsizei, GLsizei)                                              \
    X(void, Scissor, GLint, GLint, GLsizei, GLsizei)                                               \
    X(void, Finish, void)                                                                          \
    X(void, Flush, void)                                                                           \
    X(GLenum, GetError, void)                                                                      \
    X(void, GenBuffers, GLsizei, GLuint *)                                                         \
    X(void, DeleteBuffers, GLsizei, const GLuint *)                                                \
    X(void, BufferData, GLenum, GLsizeiptr, const void *, GLenum)                                  \
    X(void *, MapBufferRange, GLenum, GLintptr, GLsizeiptr, GLbitfield)                            \
    X(GLboolean, UnmapBuffer, GLenum)                                                              \
    X(GLsync, FenceSync, GLenum, GLbitfield)                                                       \
    X(GLenum, ClientWaitSync, GLsync, GLbitfield, GLuint64)                                        \
    X(void, DeleteSync, GLsync)

struct RealGL {
#define GLR_DECLARE(ret, name, ...) ret (*name)(__VA_ARGS__) = nullptr;
    GLR_REAL_GL_FUNCTIONS(GLR_DECLARE)
#undef GLR_DECLARE
};

// Loaded from backend() on first use; a missing function is fatal.
const RealGL &gl();

}  // namespace glr
