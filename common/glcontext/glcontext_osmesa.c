/*
 * glcontext_osmesa.c - glcontext's OSMesa platform: a context rendering into a buffer of the
 * process's memory, from libOSMesa.so.8 opened at run time. See glcontext_internal.h.
 */
#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include "glcontext_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/osmesa.h>

typedef struct osm_api {
  void *lib;
  const char *libname;
  OSMesaContext (*CreateContextAttribs)(const int *, OSMesaContext);
  OSMesaContext (*CreateContextExt)(GLenum, GLint, GLint, GLint, OSMesaContext);
  GLboolean (*MakeCurrent)(OSMesaContext, void *, GLenum, GLsizei, GLsizei);
  void (*DestroyContext)(OSMesaContext);
  OSMesaContext (*GetCurrentContext)(void);
  OSMESAproc (*GetProcAddress)(const char *);
} osm_api;

static int osm_load(osm_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libOSMesa.so.8", "libOSMesa.so", NULL };
  char why[256];
  memset(a, 0, sizeof *a);
  a->lib = glctx_open_first(names, &a->libname, why, sizeof why);
  if (!a->lib) {
    glctx_set_err(err, n, "OSMesa: libOSMesa.so.8 not found (nor libOSMesa.so): %s", why);
    return -1;
  }
  LOADSYM(a->lib, a->CreateContextAttribs, "OSMesaCreateContextAttribs");
  LOADSYM(a->lib, a->CreateContextExt, "OSMesaCreateContextExt");
  {
    const char *missing = NULL;
    if (LOADSYM(a->lib, a->MakeCurrent, "OSMesaMakeCurrent")) missing = "OSMesaMakeCurrent";
    else if (LOADSYM(a->lib, a->DestroyContext, "OSMesaDestroyContext")) missing = "OSMesaDestroyContext";
    else if (LOADSYM(a->lib, a->GetCurrentContext, "OSMesaGetCurrentContext")) missing = "OSMesaGetCurrentContext";
    else if (LOADSYM(a->lib, a->GetProcAddress, "OSMesaGetProcAddress")) missing = "OSMesaGetProcAddress";
    else if (!a->CreateContextAttribs && !a->CreateContextExt) missing = "OSMesaCreateContextAttribs";
    if (missing) {
      glctx_set_err(err, n, "OSMesa: %s does not export %s", a->libname, missing);
      glctx_unload(&a->lib);
      return -1;
    }
  }
  return 0;
}

/* A context for `request` whose own framebuffer has `depth` and `stencil` bits, sharing
 * with `share`: the one place both kinds of context are made. `what` describes the request
 * as it was asked. NULL and a sentence in err where it cannot. OSMesa has no context flags:
 * debug and forward-compatible are not asked of it. */
static OSMesaContext osm_new_context(osm_api *a, const context_request *request, int depth, int stencil,
                                     OSMesaContext share, const char *what, char *err, size_t n)
{
  OSMesaContext context = NULL;
  if (a->CreateContextAttribs) {
    int attribs[CONTEXT_ATTRIBUTES_MAX];
    context_request_osmesa_attributes(request, depth, stencil, attribs);
    context = a->CreateContextAttribs(attribs, share);
  } else if (request->major == 0 && request->profile == CONTEXT_PROFILE_ANY) {
    context = a->CreateContextExt(OSMESA_RGBA, depth, stencil, 0, share);
  } else {
    glctx_set_err(err, n, "OSMesa: %s lacks OSMesaCreateContextAttribs, cannot create %s", a->libname, what);
    return NULL;
  }
  if (!context) glctx_set_err(err, n, "OSMesa: cannot create %s", what);
  return context;
}

typedef struct osm_glctx {
  glctx base;
  osm_api osm;
  OSMesaContext osm_ctx;
  unsigned char *osm_buf;
} osm_glctx;

static glctx *osm_create(const glctx_options *o, char *err, size_t n)
{
  osm_glctx *c = glctx_alloc(sizeof *c, &glctx_osmesa_ops, GLCTX_PLATFORM_OSMESA, o);
  char what[128];
  const context_request asked = glctx_asked(o), request = glctx_effective(o);
  if (!c) {
    glctx_set_err(err, n, "OSMesa: out of memory");
    return NULL;
  }
  context_request_describe(&asked, what, sizeof what);
  if (osm_load(&c->osm, err, n)) {
    free(c);
    return NULL;
  }
  c->osm_ctx = osm_new_context(&c->osm, &request, 24, 8, NULL, what, err, n);
  if (!c->osm_ctx) goto fail;
  c->osm_buf = malloc((size_t)c->base.width * (size_t)c->base.height * 4);
  if (!c->osm_buf) {
    glctx_set_err(err, n, "OSMesa: out of memory for a %dx%d buffer", c->base.width, c->base.height);
    goto fail;
  }
  if (!c->osm.MakeCurrent(c->osm_ctx, c->osm_buf, GL_UNSIGNED_BYTE, c->base.width, c->base.height)) {
    glctx_set_err(err, n, "OSMesa: OSMesaMakeCurrent failed for a %dx%d RGBA buffer",
            c->base.width, c->base.height);
    goto fail;
  }
  glctx_fetch_get_error(&c->base);
  if (!c->base.GetError) {
    glctx_set_err(err, n, "OSMesa: OSMesaGetProcAddress does not return glGetError");
    goto fail;
  }
  return &c->base;
fail:
  glctx_destroy(&c->base);
  return NULL;
}

static void osm_release(glctx *base)
{
  osm_glctx *c = (osm_glctx *)base;
  if (c->osm_ctx && c->osm.GetCurrentContext() == c->osm_ctx)
    c->osm.MakeCurrent(NULL, NULL, 0, 0, 0);
}

static void osm_destroy(glctx *base)
{
  osm_glctx *c = (osm_glctx *)base;
  if (c->osm_ctx) {
    osm_release(base);
    c->osm.DestroyContext(c->osm_ctx);
  }
  free(c->osm_buf);
  glctx_unload(&c->osm.lib);
}

static const struct {
  int format;
  const char *name;
  int r, g, b, a;
} osm_formats[] = {
  { OSMESA_RGBA, "RGBA", 8, 8, 8, 8 },
  { OSMESA_BGRA, "BGRA", 8, 8, 8, 8 },
  { OSMESA_ARGB, "ARGB", 8, 8, 8, 8 },
  { OSMESA_RGB, "RGB", 8, 8, 8, 0 },
  { OSMESA_BGR, "BGR", 8, 8, 8, 0 },
  { OSMESA_RGB_565, "RGB_565", 5, 6, 5, 0 },
};

static int osm_enumerate(const char *display, void (*cb)(const glctx_config_info *, void *), void *user,
                         char *err, size_t n)
{
  (void)display;
  osm_api a;
  size_t i;
  if (osm_load(&a, err, n)) return -1;
  glctx_unload(&a.lib);
  for (i = 0; i < sizeof osm_formats / sizeof osm_formats[0]; ++i) {
    glctx_config_info ci;
    memset(&ci, 0, sizeof ci);
    ci.id = osm_formats[i].format;
    ci.red = osm_formats[i].r;
    ci.green = osm_formats[i].g;
    ci.blue = osm_formats[i].b;
    ci.alpha = osm_formats[i].a;
    ci.depth = 24;   /* what glctx_create requests; OSMesa offers 0/16/24/32 */
    ci.stencil = 8;
    ci.kind = osm_formats[i].name;
    if (cb) cb(&ci, user);
  }
  return (int)i;
}

static int osm_available(const char *display)
{
  (void)display;
  return 1; /* the last resort: glctx_create says what is missing */
}

static int osm_make_current(glctx *base)
{
  osm_glctx *c = (osm_glctx *)base;
  return c->osm.MakeCurrent(c->osm_ctx, c->osm_buf, GL_UNSIGNED_BYTE, c->base.width, c->base.height) ? 0 : -1;
}

static void *osm_function(const osm_api *a, const char *name)
{
  OSMESAproc f = a->GetProcAddress(name);
  void *r;
  memcpy(&r, &f, sizeof r);
  return r;
}

static void *osm_proc_address(const glctx *base, const char *name)
{
  return osm_function(&((const osm_glctx *)base)->osm, name);
}

static void *osm_native_display(const glctx *c)
{
  (void)c;
  return NULL;
}

static int osm_visual_id(const glctx *c)
{
  (void)c;
  return -1;
}

/* Bare contexts: no depth or stencil buffer of their own, each current on one 1x1 buffer
 * that the context may overwrite at a flush, from any thread, and nobody reads. */
typedef struct osm_bare_display {
  glctx_bare_display base;
  osm_api osm;
  unsigned char unused_pixel[4];
} osm_bare_display;

static glctx_bare_display *osm_bare_open(const char *display, char *err, size_t n)
{
  osm_bare_display *d = calloc(1, sizeof *d);
  (void)display;
  if (!d) {
    glctx_set_err(err, n, "OSMesa: out of memory");
    return NULL;
  }
  if (osm_load(&d->osm, err, n)) {
    free(d);
    return NULL;
  }
  snprintf(d->base.description, sizeof d->base.description, "OSMesa");
  return &d->base;
}

static void osm_bare_close(glctx_bare_display *base)
{
  osm_bare_display *d = (osm_bare_display *)base;
  glctx_unload(&d->osm.lib);
  free(d);
}

static glctx_bare_context *osm_bare_create(glctx_bare_display *base, const context_request *request,
                                           const char *what, glctx_bare_context *share, char *err, size_t n)
{
  osm_bare_display *d = (osm_bare_display *)base;
  return (glctx_bare_context *)osm_new_context(&d->osm, request, 0, 0, (OSMesaContext)share, what, err, n);
}

static int osm_bare_make_current(glctx_bare_display *base, glctx_bare_context *c)
{
  osm_bare_display *d = (osm_bare_display *)base;
  if (!c) return d->osm.MakeCurrent(NULL, NULL, 0, 0, 0) ? 0 : -1;
  return d->osm.MakeCurrent((OSMesaContext)c, d->unused_pixel, GL_UNSIGNED_BYTE, 1, 1) ? 0 : -1;
}

static void osm_bare_destroy(glctx_bare_display *base, glctx_bare_context *c)
{
  ((osm_bare_display *)base)->osm.DestroyContext((OSMesaContext)c);
}

static void *osm_bare_proc_address(glctx_bare_display *base, const char *name)
{
  return osm_function(&((osm_bare_display *)base)->osm, name);
}

const glctx_platform_ops glctx_osmesa_ops = {
  osm_available, osm_create, osm_make_current, osm_release, osm_destroy,
  osm_proc_address, osm_native_display, osm_visual_id, osm_enumerate,
  osm_bare_open, osm_bare_close, osm_bare_create, osm_bare_make_current, osm_bare_destroy,
  osm_bare_proc_address,
};
