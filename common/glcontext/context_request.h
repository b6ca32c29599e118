/*
 * context_request.h - one OpenGL context request (version, profile, flags) and the
 * attribute lists GLX, EGL and OSMesa take for it: written once for the project's context
 * makers, the loader's tools (glcontext.h) and glremote's back ends.
 *
 * Includes no GL, EGL or X11 header: the lists are plain ints, which is what
 * glXCreateContextAttribsARB, eglCreateContext (EGLint) and OSMesaCreateContextAttribs take.
 */
#ifndef COMMON_CONTEXT_REQUEST_H
#define COMMON_CONTEXT_REQUEST_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  CONTEXT_PROFILE_ANY = 0, /* the platform's choice; below 3.2 there are no profiles */
  CONTEXT_PROFILE_COMPAT,
  CONTEXT_PROFILE_CORE
} context_profile;

typedef struct context_request {
  int major, minor; /* 0.0: the platform's default context */
  context_profile profile;
  int debug, forward_compatible; /* context flags, 0/1 */
} context_request;

/* Room for any of the lists below, terminator included. */
#define CONTEXT_ATTRIBUTES_MAX 16

/* Whether nothing is asked beyond a default context: the platform's plain create call
 * (glXCreateNewContext, OSMesaCreateContextExt) will do. */
int context_request_is_default(const context_request *r);

/* "OpenGL 4.5 core profile (debug)", "the default OpenGL context", ... for messages. */
void context_request_describe(const context_request *r, char *buf, unsigned long size);

/* The attribute list for r, ended by its terminator (None, EGL_NONE, 0); each returns the
 * number of ints written, terminator included. EGL: `khr_flags` says whether to ask for the
 * flags as EGL_KHR_create_context does (EGL_CONTEXT_FLAGS_KHR) or as EGL 1.5 does.
 * OSMesa: the RGBA format and the default framebuffer's depth and stencil bits come first. */
int context_request_glx_attributes(const context_request *r, int *out);
int context_request_egl_attributes(const context_request *r, int khr_flags, int *out);
int context_request_osmesa_attributes(const context_request *r, int depth_bits, int stencil_bits, int *out);

#ifdef __cplusplus
}
#endif

#endif /* COMMON_CONTEXT_REQUEST_H */
