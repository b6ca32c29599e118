/*
 * glcontext_glx.c - glcontext's GLX platform: a context on an X display (Xvfb, say) with a
 * pbuffer or window of the chosen config, from libGL.so.1 and libX11.so.6 opened at run time.
 * See glcontext_internal.h.
 */
#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include "glcontext_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/glx.h>
#include <GL/glxext.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#ifndef GLX_SAMPLES
#define GLX_SAMPLES 100001
#endif

/* Xlib's hook for an error as it arrives on one connection (XESetWireToError, Xlibint.h);
 * the wire format's pointer is not looked at. False: not handed to the process's handler. */
typedef Bool (*x_wire_error_hook)(Display *, XErrorEvent *, void *);

typedef struct x11_api {
  void *lib;
  Display *(*OpenDisplay)(const char *);
  int (*CloseDisplay)(Display *);
  int (*Sync)(Display *, Bool);
  int (*Free)(void *);
  Colormap (*CreateColormap)(Display *, Window, Visual *, int);
  int (*FreeColormap)(Display *, Colormap);
  Window (*CreateWindow)(Display *, Window, int, int, unsigned int, unsigned int,
                         unsigned int, int, unsigned int, Visual *, unsigned long,
                         XSetWindowAttributes *);
  int (*DestroyWindow)(Display *, Window);
  x_wire_error_hook (*ESetWireToError)(Display *, int, x_wire_error_hook);
} x11_api;

typedef struct glx_api {
  void *lib;
  const char *libname;
  Bool (*QueryVersion)(Display *, int *, int *);
  const char *(*QueryExtensionsString)(Display *, int);
  GLXFBConfig *(*ChooseFBConfig)(Display *, int, const int *, int *);
  GLXFBConfig *(*GetFBConfigs)(Display *, int, int *);
  int (*GetFBConfigAttrib)(Display *, GLXFBConfig, int, int *);
  XVisualInfo *(*GetVisualFromFBConfig)(Display *, GLXFBConfig);
  GLXContext (*CreateNewContext)(Display *, GLXFBConfig, int, GLXContext, Bool);
  void (*DestroyContext)(Display *, GLXContext);
  GLXPbuffer (*CreatePbuffer)(Display *, GLXFBConfig, const int *);
  void (*DestroyPbuffer)(Display *, GLXPbuffer);
  GLXWindow (*CreateWindow)(Display *, GLXFBConfig, Window, const int *);
  void (*DestroyWindow)(Display *, GLXWindow);
  Bool (*MakeContextCurrent)(Display *, GLXDrawable, GLXDrawable, GLXContext);
  GLXContext (*GetCurrentContext)(void);
  glctx_voidfn (*GetProcAddressARB)(const GLubyte *);
} glx_api;

static int x11_load(x11_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libX11.so.6", "libX11.so", NULL };
  static const glctx_required_sym req[] = {
#define R(f, m) { f, offsetof(x11_api, m) }
    R("XOpenDisplay", OpenDisplay), R("XCloseDisplay", CloseDisplay),
    R("XSync", Sync), R("XFree", Free),
    R("XCreateColormap", CreateColormap), R("XFreeColormap", FreeColormap),
    R("XCreateWindow", CreateWindow), R("XDestroyWindow", DestroyWindow),
    R("XESetWireToError", ESetWireToError),
#undef R
  };
  const char *libname = NULL;
  memset(a, 0, sizeof *a);
  if (glctx_load_required(&a->lib, names, &libname, req, sizeof req / sizeof req[0], a, "GLX", err, n))
    return -1;
  return 0;
}

static int glx_load(glx_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libGL.so.1", "libGLX.so.0", NULL };
  static const glctx_required_sym req[] = {
#define R(f, m) { f, offsetof(glx_api, m) }
    R("glXQueryVersion", QueryVersion),
    R("glXQueryExtensionsString", QueryExtensionsString),
    R("glXChooseFBConfig", ChooseFBConfig), R("glXGetFBConfigs", GetFBConfigs),
    R("glXGetFBConfigAttrib", GetFBConfigAttrib),
    R("glXGetVisualFromFBConfig", GetVisualFromFBConfig),
    R("glXCreateNewContext", CreateNewContext), R("glXDestroyContext", DestroyContext),
    R("glXCreatePbuffer", CreatePbuffer), R("glXDestroyPbuffer", DestroyPbuffer),
    R("glXCreateWindow", CreateWindow), R("glXDestroyWindow", DestroyWindow),
    R("glXMakeContextCurrent", MakeContextCurrent),
    R("glXGetCurrentContext", GetCurrentContext),
#undef R
  };
  memset(a, 0, sizeof *a);
  if (glctx_load_required(&a->lib, names, &a->libname, req, sizeof req / sizeof req[0], a, "GLX", err, n))
    return -1;
  if (LOADSYM(a->lib, a->GetProcAddressARB, "glXGetProcAddressARB") &&
      LOADSYM(a->lib, a->GetProcAddressARB, "glXGetProcAddress")) {
    glctx_set_err(err, n, "GLX: %s does not export glXGetProcAddressARB", a->libname);
    glctx_unload(&a->lib);
    return -1;
  }
  return 0;
}

typedef struct glx_glctx {
  glctx base;
  x11_api x11;
  glx_api glx;
  Display *x_dpy;
  GLXContext glx_ctx;
  GLXDrawable glx_draw;
  int glx_visual_id; /* GLX_VISUAL_ID of the chosen config: 0 without an X visual */
  int glx_is_pbuffer;
  Window x_win;
  Colormap x_cmap;
} glx_glctx;

/* The X errors of glcontext's own connections, caught on each connection (not by swapping
 * the process-wide handler, which would steal another thread's errors): an error arrives in
 * the thread that waits for it (XSync), so its code is kept per thread. */
static _Thread_local int x_error_code;
static _Thread_local int x_recording; /* while a glctx is made: its errors are its own */

static void x_record(const XErrorEvent *e)
{
  if (!x_error_code) x_error_code = e->error_code ? e->error_code : -1;
}

/* A glctx's connection: errors while it is made are recorded; later ones go to the
 * process's handler, as on any connection. */
static Bool x_record_while_making(Display *d, XErrorEvent *e, void *wire)
{
  (void)d;
  (void)wire;
  if (!x_recording) return True;
  x_record(e);
  return False;
}

/* A bare display's connection: every error is glcontext's own, and dropped. */
static Bool x_record_always(Display *d, XErrorEvent *e, void *wire)
{
  (void)d;
  (void)wire;
  x_record(e);
  return False;
}

static void x_catch_errors(x11_api *x, Display *d, x_wire_error_hook hook)
{
  int code;
  for (code = 1; code < 256; ++code) x->ESetWireToError(d, code, hook);
}

static int x_open(x11_api *x, const char *name, Display **out, char *err, size_t n)
{
  const char *shown = (name && *name) ? name : getenv("DISPLAY");
  *out = NULL;
  if (!shown || !*shown) {
    glctx_set_err(err, n, "GLX: no X display given and $DISPLAY is not set");
    return -1;
  }
  *out = x->OpenDisplay(shown);
  if (!*out) {
    glctx_set_err(err, n, "GLX: cannot open display '%s'", shown);
    return -1;
  }
  x_catch_errors(x, *out, x_record_while_making);
  return 0;
}

static int glx_check_version(glx_api *g, Display *d, const char *name, char *err, size_t n)
{
  int maj = 0, min = 0;
  const char *shown = (name && *name) ? name : getenv("DISPLAY");
  if (!g->QueryVersion(d, &maj, &min)) {
    glctx_set_err(err, n, "GLX: display '%s' does not support the GLX extension", shown ? shown : "");
    return -1;
  }
  if (maj < 1 || (maj == 1 && min < 3)) {
    glctx_set_err(err, n, "GLX: GLX 1.3 or later is required, display '%s' has GLX %d.%d",
            shown ? shown : "", maj, min);
    return -1;
  }
  return 0;
}

static int glx_attr(glx_api *g, Display *d, GLXFBConfig cfg, int attr)
{
  int v = 0;
  if (g->GetFBConfigAttrib(d, cfg, attr, &v) != Success) return 0;
  return v;
}

/* Select the config: by id (visual >= 0) or a default RGBA one. */
static int glx_pick_config(glx_glctx *c, int visual, GLXFBConfig *out, char *err, size_t n)
{
  Display *d = c->x_dpy;
  int scr = DefaultScreen(d), num = 0, i;
  GLXFBConfig *cfgs;
  if (visual >= 0) {
    int found = -1;
    cfgs = c->glx.GetFBConfigs(d, scr, &num);
    for (i = 0; cfgs && i < num && found < 0; ++i)
      if (glx_attr(&c->glx, d, cfgs[i], GLX_FBCONFIG_ID) == visual) found = i;
    for (i = 0; cfgs && i < num && found < 0; ++i)
      if (glx_attr(&c->glx, d, cfgs[i], GLX_VISUAL_ID) == visual) found = i;
    if (found < 0) {
      if (cfgs) c->x11.Free(cfgs);
      glctx_set_err(err, n, "GLX: no FBConfig or visual with id 0x%x", (unsigned)visual);
      return -1;
    }
    *out = cfgs[found];
    c->x11.Free(cfgs);
    if (!(glx_attr(&c->glx, d, *out, GLX_RENDER_TYPE) & GLX_RGBA_BIT)) {
      glctx_set_err(err, n, "GLX: FBConfig 0x%x is not an RGBA config", (unsigned)visual);
      return -1;
    }
    return 0;
  } else {
    static const int tries[4][2] = {
      { GLX_PBUFFER_BIT | GLX_WINDOW_BIT, 24 }, { GLX_PBUFFER_BIT, 24 },
      { GLX_PBUFFER_BIT, 0 }, { GLX_WINDOW_BIT, 0 }
    };
    int t;
    for (t = 0; t < 4; ++t) {
      int best = -1, best_score = -1;
      int attrs[] = {
        GLX_DRAWABLE_TYPE, tries[t][0],
        GLX_RENDER_TYPE, GLX_RGBA_BIT,
        GLX_RED_SIZE, 1, GLX_GREEN_SIZE, 1, GLX_BLUE_SIZE, 1,
        GLX_DEPTH_SIZE, tries[t][1],
        None
      };
      cfgs = c->glx.ChooseFBConfig(d, scr, attrs, &num);
      if (!cfgs) continue;
      for (i = 0; i < num; ++i) {
        int score = 0;
        if (glx_attr(&c->glx, d, cfgs[i], GLX_RED_SIZE) == 8 &&
            glx_attr(&c->glx, d, cfgs[i], GLX_GREEN_SIZE) == 8 &&
            glx_attr(&c->glx, d, cfgs[i], GLX_BLUE_SIZE) == 8)
          score += 8;
        if (glx_attr(&c->glx, d, cfgs[i], GLX_ALPHA_SIZE) == 8) score += 4;
        if (glx_attr(&c->glx, d, cfgs[i], GLX_STENCIL_SIZE) >= 8) score += 2;
        if (glx_attr(&c->glx, d, cfgs[i], GLX_SAMPLES) == 0) score += 1;
        if (score > best_score) { best_score = score; best = i; }
      }
      if (best >= 0) {
        *out = cfgs[best];
        c->x11.Free(cfgs);
        return 0;
      }
      c->x11.Free(cfgs);
    }
    glctx_set_err(err, n, "GLX: no RGBA FBConfig with a pbuffer or window drawable");
    return -1;
  }
}

static void glx_free_drawable(glx_glctx *c)
{
  if (c->glx_draw) {
    if (c->glx_is_pbuffer) c->glx.DestroyPbuffer(c->x_dpy, c->glx_draw);
    else c->glx.DestroyWindow(c->x_dpy, c->glx_draw);
    c->glx_draw = 0;
  }
  if (c->x_win) {
    c->x11.DestroyWindow(c->x_dpy, c->x_win);
    c->x_win = 0;
  }
  if (c->x_cmap) {
    c->x11.FreeColormap(c->x_dpy, c->x_cmap);
    c->x_cmap = 0;
  }
}

/* A context for `request` on the config `cfg` of `d`, sharing with `share`: the one place
 * both kinds of context are made. `what` describes the request as it was asked; the caller
 * catches the connection's errors. NULL and a sentence in err where it cannot. */
static GLXContext glx_new_context(glx_api *g, x11_api *x, Display *d, GLXFBConfig cfg,
                                  const context_request *request, GLXContext share, const char *what,
                                  char *err, size_t n)
{
  GLXContext context = NULL;
  x_error_code = 0;
  if (!context_request_is_default(request)) {
    const char *ext = g->QueryExtensionsString(d, DefaultScreen(d));
    PFNGLXCREATECONTEXTATTRIBSARBPROC create = NULL;
    int ca[CONTEXT_ATTRIBUTES_MAX];
    glctx_voidfn p;
    if (!glctx_has_ext(ext, "GLX_ARB_create_context")) {
      glctx_set_err(err, n, "GLX: GLX_ARB_create_context is not supported, cannot create %s", what);
      return NULL;
    }
    if (request->profile != CONTEXT_PROFILE_ANY && !glctx_has_ext(ext, "GLX_ARB_create_context_profile")) {
      glctx_set_err(err, n, "GLX: GLX_ARB_create_context_profile is not supported, cannot create %s", what);
      return NULL;
    }
    p = g->GetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
    memcpy(&create, &p, sizeof p);
    if (!create) {
      glctx_set_err(err, n, "GLX: glXGetProcAddressARB does not return glXCreateContextAttribsARB");
      return NULL;
    }
    context_request_glx_attributes(request, ca);
    context = create(d, cfg, share, True, ca);
    x->Sync(d, False);
    if (!context || x_error_code) {
      glctx_set_err(err, n, "GLX: glXCreateContextAttribsARB failed for %s (X error %d)", what, x_error_code);
      goto fail;
    }
  } else {
    context = g->CreateNewContext(d, cfg, GLX_RGBA_TYPE, share, True);
    x->Sync(d, False);
    if (!context || x_error_code) {
      glctx_set_err(err, n, "GLX: glXCreateNewContext failed (X error %d)", x_error_code);
      goto fail;
    }
  }
  return context;
fail:
  if (context) g->DestroyContext(d, context); /* made, but with an error on the way */
  return NULL;
}

static glctx *glx_create(const glctx_options *o, char *err, size_t n)
{
  glx_glctx *c = glctx_alloc(sizeof *c, &glctx_glx_ops, GLCTX_PLATFORM_GLX, o);
  char what[128];
  GLXFBConfig cfg;
  int drawable_type;
  const context_request asked = glctx_asked(o), request = glctx_effective(o);

  if (!c) {
    glctx_set_err(err, n, "GLX: out of memory");
    return NULL;
  }
  context_request_describe(&asked, what, sizeof what);
  if (x11_load(&c->x11, err, n) || glx_load(&c->glx, err, n)) goto fail;
  if (x_open(&c->x11, o->display, &c->x_dpy, err, n)) goto fail;
  if (glx_check_version(&c->glx, c->x_dpy, o->display, err, n)) goto fail;

  x_error_code = 0;
  x_recording = 1;

  if (glx_pick_config(c, o->visual, &cfg, err, n)) goto fail;
  c->glx_visual_id = glx_attr(&c->glx, c->x_dpy, cfg, GLX_VISUAL_ID);

  c->glx_ctx = glx_new_context(&c->glx, &c->x11, c->x_dpy, cfg, &request, NULL, what, err, n);
  if (!c->glx_ctx) goto fail;

  drawable_type = glx_attr(&c->glx, c->x_dpy, cfg, GLX_DRAWABLE_TYPE);
  if (drawable_type & GLX_PBUFFER_BIT) {
    const int pa[] = { GLX_PBUFFER_WIDTH, c->base.width, GLX_PBUFFER_HEIGHT, c->base.height, None };
    c->glx_is_pbuffer = 1;
    c->glx_draw = c->glx.CreatePbuffer(c->x_dpy, cfg, pa);
    c->x11.Sync(c->x_dpy, False);
    if (!c->glx_draw || x_error_code) {
      glctx_set_err(err, n, "GLX: glXCreatePbuffer %dx%d failed (X error %d)",
              c->base.width, c->base.height, x_error_code);
      goto fail;
    }
  } else if (drawable_type & GLX_WINDOW_BIT) {
    XVisualInfo *vi = c->glx.GetVisualFromFBConfig(c->x_dpy, cfg);
    XSetWindowAttributes swa;
    Window root;
    if (!vi) {
      glctx_set_err(err, n, "GLX: the chosen FBConfig has no X visual for a window");
      goto fail;
    }
    root = RootWindow(c->x_dpy, vi->screen);
    c->x_cmap = c->x11.CreateColormap(c->x_dpy, root, vi->visual, AllocNone);
    memset(&swa, 0, sizeof swa);
    swa.colormap = c->x_cmap;
    swa.border_pixel = 0;
    c->x_win = c->x11.CreateWindow(c->x_dpy, root, 0, 0, (unsigned)c->base.width,
                                   (unsigned)c->base.height, 0, vi->depth, InputOutput,
                                   vi->visual, CWBorderPixel | CWColormap, &swa);
    c->x11.Free(vi);
    c->glx_is_pbuffer = 0;
    if (c->x_win) c->glx_draw = c->glx.CreateWindow(c->x_dpy, cfg, c->x_win, NULL);
    c->x11.Sync(c->x_dpy, False);
    if (!c->x_win || !c->glx_draw || x_error_code) {
      glctx_set_err(err, n, "GLX: cannot create a %dx%d window for the chosen FBConfig (X error %d)",
              c->base.width, c->base.height, x_error_code);
      goto fail;
    }
  } else {
    glctx_set_err(err, n, "GLX: the chosen FBConfig supports neither pbuffers nor windows");
    goto fail;
  }

  if (!c->glx.MakeContextCurrent(c->x_dpy, c->glx_draw, c->glx_draw, c->glx_ctx)) {
    c->x11.Sync(c->x_dpy, False);
    glctx_set_err(err, n, "GLX: glXMakeContextCurrent failed (X error %d)", x_error_code);
    goto fail;
  }
  c->x11.Sync(c->x_dpy, False);
  if (x_error_code) {
    glctx_set_err(err, n, "GLX: glXMakeContextCurrent failed (X error %d)", x_error_code);
    goto fail;
  }
  x_recording = 0;

  glctx_fetch_get_error(&c->base);
  if (!c->base.GetError) {
    glctx_set_err(err, n, "GLX: glXGetProcAddressARB does not return glGetError");
    goto fail;
  }
  return &c->base;
fail:
  x_recording = 0;
  glctx_destroy(&c->base);
  return NULL;
}

static void glx_release(glctx *base)
{
  glx_glctx *c = (glx_glctx *)base;
  if (c->glx_ctx && c->glx.GetCurrentContext() == c->glx_ctx)
    c->glx.MakeContextCurrent(c->x_dpy, None, None, NULL);
}

static void glx_destroy(glctx *base)
{
  glx_glctx *c = (glx_glctx *)base;
  if (c->x_dpy) {
    const int recording = x_recording;
    x_recording = 1; /* the errors of taking it down are its own */
    if (c->glx_ctx) glx_release(base);
    glx_free_drawable(c);
    if (c->glx_ctx) c->glx.DestroyContext(c->x_dpy, c->glx_ctx);
    c->x11.Sync(c->x_dpy, False);
    c->x11.CloseDisplay(c->x_dpy);
    c->x_dpy = NULL;
    x_recording = recording;
  }
  /* libGL before libX11: its display-close hooks live in libGL. */
  glctx_unload(&c->glx.lib);
  glctx_unload(&c->x11.lib);
}

static const char *glx_visual_kind(int vt, int drawable_type)
{
  switch (vt) {
  case GLX_TRUE_COLOR: return "TrueColor";
  case GLX_DIRECT_COLOR: return "DirectColor";
  case GLX_PSEUDO_COLOR: return "PseudoColor";
  case GLX_STATIC_COLOR: return "StaticColor";
  case GLX_GRAY_SCALE: return "GrayScale";
  case GLX_STATIC_GRAY: return "StaticGray";
  default: break;
  }
  if (drawable_type & GLX_PBUFFER_BIT) return "pbuffer";
  if (drawable_type & GLX_PIXMAP_BIT) return "pixmap";
  return NULL;
}

static int glx_enumerate(const char *display, void (*cb)(const glctx_config_info *, void *),
                         void *user, char *err, size_t n)
{
  glx_glctx tmp; /* only the GLX/X11 members are used */
  GLXFBConfig *cfgs;
  int num = 0, i;
  memset(&tmp, 0, sizeof tmp);
  if (x11_load(&tmp.x11, err, n) || glx_load(&tmp.glx, err, n) ||
      x_open(&tmp.x11, display, &tmp.x_dpy, err, n) ||
      glx_check_version(&tmp.glx, tmp.x_dpy, display, err, n)) {
    glx_destroy(&tmp.base);
    return -1;
  }
  cfgs = tmp.glx.GetFBConfigs(tmp.x_dpy, DefaultScreen(tmp.x_dpy), &num);
  if (!cfgs) num = 0;
  for (i = 0; i < num; ++i) {
    glctx_config_info ci;
    GLXFBConfig f = cfgs[i];
    glx_api *g = &tmp.glx;
    Display *d = tmp.x_dpy;
    memset(&ci, 0, sizeof ci);
    ci.id = glx_attr(g, d, f, GLX_FBCONFIG_ID);
    ci.red = glx_attr(g, d, f, GLX_RED_SIZE);
    ci.green = glx_attr(g, d, f, GLX_GREEN_SIZE);
    ci.blue = glx_attr(g, d, f, GLX_BLUE_SIZE);
    ci.alpha = glx_attr(g, d, f, GLX_ALPHA_SIZE);
    ci.depth = glx_attr(g, d, f, GLX_DEPTH_SIZE);
    ci.stencil = glx_attr(g, d, f, GLX_STENCIL_SIZE);
    ci.accum_red = glx_attr(g, d, f, GLX_ACCUM_RED_SIZE);
    ci.accum_green = glx_attr(g, d, f, GLX_ACCUM_GREEN_SIZE);
    ci.accum_blue = glx_attr(g, d, f, GLX_ACCUM_BLUE_SIZE);
    ci.accum_alpha = glx_attr(g, d, f, GLX_ACCUM_ALPHA_SIZE);
    ci.samples = glx_attr(g, d, f, GLX_SAMPLES);
    ci.double_buffer = glx_attr(g, d, f, GLX_DOUBLEBUFFER);
    ci.stereo = glx_attr(g, d, f, GLX_STEREO);
    ci.aux_buffers = glx_attr(g, d, f, GLX_AUX_BUFFERS);
    ci.level = glx_attr(g, d, f, GLX_LEVEL);
    ci.kind = glx_visual_kind(glx_attr(g, d, f, GLX_X_VISUAL_TYPE),
                              glx_attr(g, d, f, GLX_DRAWABLE_TYPE));
    if (cb) cb(&ci, user);
  }
  if (cfgs) tmp.x11.Free(cfgs);
  glx_destroy(&tmp.base);
  return num;
}

/* An X display opens (display, else $DISPLAY). */
static int glx_available(const char *display)
{
  x11_api x;
  Display *d;
  if (x11_load(&x, NULL, 0) != 0) return 0;
  d = x.OpenDisplay(display && *display ? display : NULL);
  if (d) x.CloseDisplay(d);
  glctx_unload(&x.lib);
  return d != NULL;
}

static int glx_make_current(glctx *base)
{
  glx_glctx *c = (glx_glctx *)base;
  return c->glx.MakeContextCurrent(c->x_dpy, c->glx_draw, c->glx_draw, c->glx_ctx) ? 0 : -1;
}

static void *glx_function(const glx_api *g, const char *name)
{
  glctx_voidfn f = g->GetProcAddressARB((const GLubyte *)name);
  void *r;
  memcpy(&r, &f, sizeof r);
  return r;
}

static void *glx_proc_address(const glctx *base, const char *name)
{
  return glx_function(&((const glx_glctx *)base)->glx, name);
}

static void *glx_native_display(const glctx *base)
{
  return (void *)((const glx_glctx *)base)->x_dpy;
}

static int glx_visual_id(const glctx *base)
{
  return ((const glx_glctx *)base)->glx_visual_id;
}

/* Bare contexts: all on one RGBA pbuffer config, each current on one 1x1 pbuffer. */
typedef struct glx_bare_display {
  glctx_bare_display base;
  x11_api x11;
  glx_api glx;
  Display *x_dpy;
  GLXFBConfig config;
  GLXPbuffer pbuffer;
} glx_bare_display;

static void glx_bare_close(glctx_bare_display *base)
{
  glx_bare_display *d = (glx_bare_display *)base;
  if (d->x_dpy) {
    if (d->pbuffer) d->glx.DestroyPbuffer(d->x_dpy, d->pbuffer);
    d->x11.CloseDisplay(d->x_dpy);
  }
  glctx_unload(&d->glx.lib);
  glctx_unload(&d->x11.lib);
  free(d);
}

static glctx_bare_display *glx_bare_open(const char *display, char *err, size_t n)
{
  static const int attributes[] = { GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, None };
  static const int size[] = { GLX_PBUFFER_WIDTH, 1, GLX_PBUFFER_HEIGHT, 1, None };
  glx_bare_display *d = calloc(1, sizeof *d);
  const char *shown = (display && *display) ? display : getenv("DISPLAY");
  GLXFBConfig *configs;
  int count = 0;
  if (!d) {
    glctx_set_err(err, n, "GLX: out of memory");
    return NULL;
  }
  if (x11_load(&d->x11, err, n) || glx_load(&d->glx, err, n) || x_open(&d->x11, display, &d->x_dpy, err, n))
    goto fail;
  x_catch_errors(&d->x11, d->x_dpy, x_record_always);
  if (glx_check_version(&d->glx, d->x_dpy, display, err, n)) goto fail;
  snprintf(d->base.description, sizeof d->base.description, "GLX on %s", shown);
  configs = d->glx.ChooseFBConfig(d->x_dpy, DefaultScreen(d->x_dpy), attributes, &count);
  if (!configs || count == 0) {
    if (configs) d->x11.Free(configs);
    glctx_set_err(err, n, "GLX: '%s' has no RGBA pbuffer config", shown);
    goto fail;
  }
  d->config = configs[0];
  d->x11.Free(configs);
  x_error_code = 0;
  d->pbuffer = d->glx.CreatePbuffer(d->x_dpy, d->config, size);
  d->x11.Sync(d->x_dpy, False);
  if (!d->pbuffer || x_error_code) {
    glctx_set_err(err, n, "GLX: glXCreatePbuffer 1x1 failed on '%s' (X error %d)", shown, x_error_code);
    goto fail;
  }
  return &d->base;
fail:
  glx_bare_close(&d->base);
  return NULL;
}

static glctx_bare_context *glx_bare_create(glctx_bare_display *base, const context_request *request,
                                           const char *what, glctx_bare_context *share, char *err, size_t n)
{
  glx_bare_display *d = (glx_bare_display *)base;
  return (glctx_bare_context *)glx_new_context(&d->glx, &d->x11, d->x_dpy, d->config, request, (GLXContext)share,
                                               what, err, n);
}

static int glx_bare_make_current(glctx_bare_display *base, glctx_bare_context *c)
{
  glx_bare_display *d = (glx_bare_display *)base;
  if (!c) return d->glx.MakeContextCurrent(d->x_dpy, None, None, NULL) ? 0 : -1;
  return d->glx.MakeContextCurrent(d->x_dpy, d->pbuffer, d->pbuffer, (GLXContext)c) ? 0 : -1;
}

static void glx_bare_destroy(glctx_bare_display *base, glctx_bare_context *c)
{
  glx_bare_display *d = (glx_bare_display *)base;
  d->glx.DestroyContext(d->x_dpy, (GLXContext)c);
}

static void *glx_bare_proc_address(glctx_bare_display *base, const char *name)
{
  return glx_function(&((glx_bare_display *)base)->glx, name);
}

const glctx_platform_ops glctx_glx_ops = {
  glx_available, glx_create, glx_make_current, glx_release, glx_destroy,
  glx_proc_address, glx_native_display, glx_visual_id, glx_enumerate,
  glx_bare_open, glx_bare_close, glx_bare_create, glx_bare_make_current, glx_bare_destroy,
  glx_bare_proc_address,
};
