/*
 * context_request.c - the context attribute lists of GLX_ARB_create_context(_profile),
 * EGL_KHR_create_context / EGL 1.5 and OSMesa. See context_request.h.
 */
#include "context_request.h"

#include <stdio.h>

#define EGL_NO_PROTOTYPES 1
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <GL/glx.h>
#include <GL/glxext.h>

int context_request_is_default(const context_request *r)
{
  return r->major == 0 && r->profile == CONTEXT_PROFILE_ANY && !r->debug && !r->forward_compatible;
}

void context_request_describe(const context_request *r, char *buf, unsigned long size)
{
  const char *prof = r->profile == CONTEXT_PROFILE_CORE ? " core profile"
                   : r->profile == CONTEXT_PROFILE_COMPAT ? " compatibility profile"
                   : "";
  const char *fl = r->debug && r->forward_compatible ? " (debug, forward-compatible)"
                 : r->debug ? " (debug)"
                 : r->forward_compatible ? " (forward-compatible)" : "";
  if (r->major > 0)
    snprintf(buf, size, "OpenGL %d.%d%s%s", r->major, r->minor > 0 ? r->minor : 0, prof, fl);
  else if (r->profile != CONTEXT_PROFILE_ANY)
    snprintf(buf, size, "an OpenGL%s context%s", prof, fl);
  else
    snprintf(buf, size, "the default OpenGL context%s", fl);
}

/* The version, profile and flags in one platform's tokens, then its terminator. */
typedef struct tokens {
  int major, minor, profile_mask, core_bit, compat_bit;
  int flags, debug_bit, forward_bit; /* flags 0: separate boolean attributes instead */
  int debug, forward, yes;           /* those booleans (EGL 1.5) */
  int terminator;
} tokens;

static int add(int *out, int k, int name, int value)
{
  out[k] = name;
  out[k + 1] = value;
  return k + 2;
}

static int attributes(const context_request *r, const tokens *t, int *out, int k)
{
  if (r->major > 0) {
    k = add(out, k, t->major, r->major);
    k = add(out, k, t->minor, r->minor > 0 ? r->minor : 0);
  }
  if (r->profile != CONTEXT_PROFILE_ANY)
    k = add(out, k, t->profile_mask, r->profile == CONTEXT_PROFILE_CORE ? t->core_bit : t->compat_bit);
  if (t->flags && (r->debug || r->forward_compatible))
    k = add(out, k, t->flags, (r->debug ? t->debug_bit : 0) | (r->forward_compatible ? t->forward_bit : 0));
  if (!t->flags && r->debug) k = add(out, k, t->debug, t->yes);
  if (!t->flags && r->forward_compatible) k = add(out, k, t->forward, t->yes);
  out[k++] = t->terminator;
  return k;
}

int context_request_glx_attributes(const context_request *r, int *out)
{
  static const tokens glx = {
    GLX_CONTEXT_MAJOR_VERSION_ARB, GLX_CONTEXT_MINOR_VERSION_ARB, GLX_CONTEXT_PROFILE_MASK_ARB,
    GLX_CONTEXT_CORE_PROFILE_BIT_ARB, GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB,
    GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_DEBUG_BIT_ARB, GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB,
    0, 0, 0, None
  };
  return attributes(r, &glx, out, 0);
}

int context_request_egl_attributes(const context_request *r, int khr_flags, int *out)
{
  static const tokens khr = {
    EGL_CONTEXT_MAJOR_VERSION_KHR, EGL_CONTEXT_MINOR_VERSION_KHR, EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR,
    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT_KHR,
    EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR, EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR,
    0, 0, 0, EGL_NONE
  };
  static const tokens egl15 = {
    EGL_CONTEXT_MAJOR_VERSION, EGL_CONTEXT_MINOR_VERSION, EGL_CONTEXT_OPENGL_PROFILE_MASK,
    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
    0, 0, 0,
    EGL_CONTEXT_OPENGL_DEBUG, EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE, EGL_TRUE, EGL_NONE
  };
  return attributes(r, khr_flags ? &khr : &egl15, out, 0);
}

int context_request_osmesa_attributes(const context_request *r, int depth_bits, int stencil_bits, int *out)
{
  /* OSMesa has no context flags: debug and forward-compatible are not asked for. */
  static const tokens osmesa = {
    OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION, OSMESA_PROFILE,
    OSMESA_CORE_PROFILE, OSMESA_COMPAT_PROFILE, 0, 0, 0, 0, 0, 0, 0
  };
  context_request plain = *r;
  int k = 0;
  plain.debug = plain.forward_compatible = 0;
  k = add(out, k, OSMESA_FORMAT, OSMESA_RGBA);
  k = add(out, k, OSMESA_DEPTH_BITS, depth_bits);
  k = add(out, k, OSMESA_STENCIL_BITS, stencil_bits);
  return attributes(&plain, &osmesa, out, k);
}
