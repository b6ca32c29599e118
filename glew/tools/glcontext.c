/*
 * glcontext.c - run-time selectable OpenGL context creation (GLX, EGL,
 * OSMesa) for the tools, tests and benchmarks.  See glcontext.h.
 *
 * Nothing here links against libGL, libEGL, libOSMesa or libX11: every
 * entry point is looked up with dlsym in a library opened with
 * RTLD_NOW | RTLD_LOCAL (never RTLD_GLOBAL, since libOSMesa and libGL both
 * export gl* symbols and must not interpose each other).  The system
 * headers are included for types and constants only.
 */
#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include "glcontext.h"

#include <dlfcn.h>
#include <sched.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EGL_NO_PROTOTYPES 1
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <GL/glx.h>
#include <GL/glxext.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#ifndef EGL_NO_CONFIG_KHR
#define EGL_NO_CONFIG_KHR ((EGLConfig)0)
#endif
#ifndef GLX_SAMPLES
#define GLX_SAMPLES 100001
#endif

typedef void (*glctx_voidfn)(void);

/* ------------------------------------------------------------------------
 * Small helpers
 * --------------------------------------------------------------------- */

static void set_err(char *err, size_t len, const char *fmt, ...)
{
  va_list ap;
  if (!err || len == 0) return;
  va_start(ap, fmt);
  vsnprintf(err, len, fmt, ap);
  va_end(ap);
}

/* Word match of name in a space separated extension list. */
static int has_ext(const char *list, const char *name)
{
  size_t n = strlen(name);
  const char *p = list;
  if (!list || n == 0) return 0;
  while ((p = strstr(p, name)) != NULL) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
      return 1;
    p += n;
  }
  return 0;
}

/* dlopen the first library of names that loads; *why gets the first
 * dlerror() when none does. */
static void *open_first(const char *const *names, const char **opened,
                        char *why, size_t whylen)
{
  int i;
  if (why && whylen) why[0] = '\0';
  for (i = 0; names[i]; ++i) {
    void *h = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
    if (h) {
      if (opened) *opened = names[i];
      return h;
    }
    {
      const char *e = dlerror(); /* also clears the pending error */
      if (i == 0 && why && whylen) snprintf(why, whylen, "%s", e ? e : "unknown error");
    }
  }
  return NULL;
}

/* Store dlsym(lib, name) into the function pointer at dst (size sz). */
static int load_sym(void *lib, const char *name, void *dst, size_t sz)
{
  void *p = dlsym(lib, name);
  if (!p) return -1;
  memcpy(dst, &p, sz);
  return 0;
}
#define LOADSYM(lib, dst, name) load_sym((lib), (name), (void *)&(dst), sizeof(dst))

static int fix_size(int v) { return v > 0 ? v : 16; }

/* Effective version request: CORE without a version means 3.2 (the first
 * version with profiles; implementations return the newest compatible). */
static void effective_version(const glctx_options *o, int *major, int *minor)
{
  *major = o->major > 0 ? o->major : 0;
  *minor = o->major > 0 ? (o->minor > 0 ? o->minor : 0) : 0;
  if (*major == 0 && o->profile == GLCTX_PROFILE_CORE) {
    *major = 3;
    *minor = 2;
  }
}

static void describe(char *buf, size_t n, const glctx_options *o)
{
  const char *prof = o->profile == GLCTX_PROFILE_CORE ? " core profile"
                   : o->profile == GLCTX_PROFILE_COMPAT ? " compatibility profile"
                   : "";
  const char *fl = o->debug && o->forward_compatible ? " (debug, forward-compatible)"
                 : o->debug ? " (debug)"
                 : o->forward_compatible ? " (forward-compatible)" : "";
  if (o->major > 0)
    snprintf(buf, n, "OpenGL %d.%d%s%s", o->major, o->minor > 0 ? o->minor : 0, prof, fl);
  else if (o->profile != GLCTX_PROFILE_ANY)
    snprintf(buf, n, "an OpenGL%s context%s", prof, fl);
  else
    snprintf(buf, n, "the default OpenGL context%s", fl);
}

/* ------------------------------------------------------------------------
 * Library tables
 * --------------------------------------------------------------------- */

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

typedef struct egl_api {
  void *lib;
  const char *libname;
  PFNEGLGETPROCADDRESSPROC GetProcAddress;
  PFNEGLGETERRORPROC GetError;
  PFNEGLQUERYSTRINGPROC QueryString;
  PFNEGLINITIALIZEPROC Initialize;
  PFNEGLBINDAPIPROC BindAPI;
  PFNEGLCHOOSECONFIGPROC ChooseConfig;
  PFNEGLGETCONFIGSPROC GetConfigs;
  PFNEGLGETCONFIGATTRIBPROC GetConfigAttrib;
  PFNEGLCREATECONTEXTPROC CreateContext;
  PFNEGLDESTROYCONTEXTPROC DestroyContext;
  PFNEGLCREATEPBUFFERSURFACEPROC CreatePbufferSurface;
  PFNEGLDESTROYSURFACEPROC DestroySurface;
  PFNEGLMAKECURRENTPROC MakeCurrent;
  PFNEGLGETCURRENTCONTEXTPROC GetCurrentContext;
  PFNEGLGETPLATFORMDISPLAYPROC GetPlatformDisplay;       /* EGL 1.5, optional */
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT; /* optional */
  PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT;             /* optional */
} egl_api;

typedef struct x11_api {
  void *lib;
  Display *(*OpenDisplay)(const char *);
  int (*CloseDisplay)(Display *);
  XErrorHandler (*SetErrorHandler)(XErrorHandler);
  int (*Sync)(Display *, Bool);
  int (*Free)(void *);
  Colormap (*CreateColormap)(Display *, Window, Visual *, int);
  int (*FreeColormap)(Display *, Colormap);
  Window (*CreateWindow)(Display *, Window, int, int, unsigned int, unsigned int,
                         unsigned int, int, unsigned int, Visual *, unsigned long,
                         XSetWindowAttributes *);
  int (*DestroyWindow)(Display *, Window);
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

/* GL libraries stay loaded once opened: drivers keep global state and exit
 * handlers that do not expect to be unloaded, and leak checkers can only
 * name (and so suppress) a driver's own leaks while it is still mapped. */
static void unload(void **lib)
{
  *lib = NULL;
}

static int osm_load(osm_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libOSMesa.so.8", "libOSMesa.so", NULL };
  char why[256];
  memset(a, 0, sizeof *a);
  a->lib = open_first(names, &a->libname, why, sizeof why);
  if (!a->lib) {
    set_err(err, n, "OSMesa: libOSMesa.so.8 not found (nor libOSMesa.so): %s", why);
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
      set_err(err, n, "OSMesa: %s does not export %s", a->libname, missing);
      unload(&a->lib);
      return -1;
    }
  }
  return 0;
}

/* A required entry point of a library: its name and where it goes in the api struct. */
typedef struct { const char *name; size_t off; } required_sym;

/* Opens the first of `names` and fills every required symbol of `api`, or
   fails with "<platform>: <library> ..." and leaves nothing open. */
static int load_required(void **lib, const char *const *names, const char **libname,
                         const required_sym *req, size_t count, void *api,
                         const char *platform, char *err, size_t n)
{
  char why[256];
  size_t i;
  *lib = open_first(names, libname, why, sizeof why);
  if (!*lib) {
    set_err(err, n, "%s: %s not found: %s", platform, names[0], why);
    return -1;
  }
  for (i = 0; i < count; ++i) {
    if (load_sym(*lib, req[i].name, (char *)api + req[i].off, sizeof(void (*)(void)))) {
      set_err(err, n, "%s: %s does not export %s", platform, *libname, req[i].name);
      unload(lib);
      return -1;
    }
  }
  return 0;
}

static int egl_load(egl_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libEGL.so.1", "libEGL.so", NULL };
  static const required_sym req[] = {
#define R(f, m) { f, offsetof(egl_api, m) }
    R("eglGetProcAddress", GetProcAddress), R("eglGetError", GetError),
    R("eglQueryString", QueryString), R("eglInitialize", Initialize),
    R("eglBindAPI", BindAPI),
    R("eglChooseConfig", ChooseConfig), R("eglGetConfigs", GetConfigs),
    R("eglGetConfigAttrib", GetConfigAttrib), R("eglCreateContext", CreateContext),
    R("eglDestroyContext", DestroyContext),
    R("eglCreatePbufferSurface", CreatePbufferSurface),
    R("eglDestroySurface", DestroySurface), R("eglMakeCurrent", MakeCurrent),
    R("eglGetCurrentContext", GetCurrentContext),
#undef R
  };
  memset(a, 0, sizeof *a);
  if (load_required(&a->lib, names, &a->libname, req, sizeof req / sizeof req[0], a, "EGL", err, n))
    return -1;
  LOADSYM(a->lib, a->GetPlatformDisplay, "eglGetPlatformDisplay");
  {
    __eglMustCastToProperFunctionPointerType p;
    p = a->GetProcAddress("eglGetPlatformDisplayEXT");
    memcpy(&a->GetPlatformDisplayEXT, &p, sizeof p);
    p = a->GetProcAddress("eglQueryDevicesEXT");
    memcpy(&a->QueryDevicesEXT, &p, sizeof p);
  }
  return 0;
}

static int x11_load(x11_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libX11.so.6", "libX11.so", NULL };
  static const required_sym req[] = {
#define R(f, m) { f, offsetof(x11_api, m) }
    R("XOpenDisplay", OpenDisplay), R("XCloseDisplay", CloseDisplay),
    R("XSetErrorHandler", SetErrorHandler), R("XSync", Sync), R("XFree", Free),
    R("XCreateColormap", CreateColormap), R("XFreeColormap", FreeColormap),
    R("XCreateWindow", CreateWindow), R("XDestroyWindow", DestroyWindow),
#undef R
  };
  const char *libname = NULL;
  memset(a, 0, sizeof *a);
  if (load_required(&a->lib, names, &libname, req, sizeof req / sizeof req[0], a, "GLX", err, n))
    return -1;
  return 0;
}

static int glx_load(glx_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libGL.so.1", "libGLX.so.0", NULL };
  static const required_sym req[] = {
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
  if (load_required(&a->lib, names, &a->libname, req, sizeof req / sizeof req[0], a, "GLX", err, n))
    return -1;
  if (LOADSYM(a->lib, a->GetProcAddressARB, "glXGetProcAddressARB") &&
      LOADSYM(a->lib, a->GetProcAddressARB, "glXGetProcAddress")) {
    set_err(err, n, "GLX: %s does not export glXGetProcAddressARB", a->libname);
    unload(&a->lib);
    return -1;
  }
  return 0;
}

/* ------------------------------------------------------------------------
 * The context
 * --------------------------------------------------------------------- */

struct glctx {
  glctx_platform platform;
  int width, height;
  GLenum (*GetError)(void);

  /* OSMesa */
  osm_api osm;
  OSMesaContext osm_ctx;
  unsigned char *osm_buf;

  /* EGL */
  egl_api egl;
  EGLDisplay egl_dpy;
  EGLContext egl_ctx;
  EGLSurface egl_surf;
  int egl_tracked;

  /* GLX */
  x11_api x11;
  glx_api glx;
  Display *x_dpy;
  GLXContext glx_ctx;
  GLXDrawable glx_draw;
  int glx_visual_id; /* GLX_VISUAL_ID of the chosen config: 0 without an X visual */
  int glx_is_pbuffer;
  Window x_win;
  Colormap x_cmap;
};

/* Drain any error left by context setup so the caller starts clean. */
static void clear_gl_errors(glctx *c)
{
  int i;
  if (!c->GetError) return;
  for (i = 0; i < 64 && c->GetError() != GL_NO_ERROR; ++i)
    ;
}

static void fetch_get_error(glctx *c)
{
  void *p = glctx_get_proc_address(c, "glGetError");
  memcpy(&c->GetError, &p, sizeof p);
  clear_gl_errors(c);
}

/* ------------------------------------------------------------------------
 * OSMesa
 * --------------------------------------------------------------------- */

static glctx *osm_create(const glctx_options *o, char *err, size_t n)
{
  glctx *c = calloc(1, sizeof *c);
  char what[128];
  int attribs[20], k = 0, major, minor;
  if (!c) {
    set_err(err, n, "OSMesa: out of memory");
    return NULL;
  }
  c->platform = GLCTX_PLATFORM_OSMESA;
  c->width = fix_size(o->width);
  c->height = fix_size(o->height);
  describe(what, sizeof what, o);
  if (osm_load(&c->osm, err, n)) {
    free(c);
    return NULL;
  }
  effective_version(o, &major, &minor);
  if (c->osm.CreateContextAttribs) {
    attribs[k++] = OSMESA_FORMAT;        attribs[k++] = OSMESA_RGBA;
    attribs[k++] = OSMESA_DEPTH_BITS;    attribs[k++] = 24;
    attribs[k++] = OSMESA_STENCIL_BITS;  attribs[k++] = 8;
    if (o->profile == GLCTX_PROFILE_CORE) {
      attribs[k++] = OSMESA_PROFILE;     attribs[k++] = OSMESA_CORE_PROFILE;
    } else if (o->profile == GLCTX_PROFILE_COMPAT) {
      attribs[k++] = OSMESA_PROFILE;     attribs[k++] = OSMESA_COMPAT_PROFILE;
    }
    if (major > 0) {
      attribs[k++] = OSMESA_CONTEXT_MAJOR_VERSION; attribs[k++] = major;
      attribs[k++] = OSMESA_CONTEXT_MINOR_VERSION; attribs[k++] = minor;
    }
    attribs[k++] = 0;
    c->osm_ctx = c->osm.CreateContextAttribs(attribs, NULL);
  } else if (major == 0 && o->profile == GLCTX_PROFILE_ANY) {
    c->osm_ctx = c->osm.CreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
  } else {
    set_err(err, n, "OSMesa: %s lacks OSMesaCreateContextAttribs, cannot create %s",
            c->osm.libname, what);
    goto fail;
  }
  if (!c->osm_ctx) {
    set_err(err, n, "OSMesa: cannot create %s", what);
    goto fail;
  }
  c->osm_buf = malloc((size_t)c->width * (size_t)c->height * 4);
  if (!c->osm_buf) {
    set_err(err, n, "OSMesa: out of memory for a %dx%d buffer", c->width, c->height);
    goto fail;
  }
  if (!c->osm.MakeCurrent(c->osm_ctx, c->osm_buf, GL_UNSIGNED_BYTE, c->width, c->height)) {
    set_err(err, n, "OSMesa: OSMesaMakeCurrent failed for a %dx%d RGBA buffer",
            c->width, c->height);
    goto fail;
  }
  fetch_get_error(c);
  if (!c->GetError) {
    set_err(err, n, "OSMesa: OSMesaGetProcAddress does not return glGetError");
    goto fail;
  }
  return c;
fail:
  glctx_destroy(c);
  return NULL;
}

static void osm_release(glctx *c)
{
  if (c->osm_ctx && c->osm.GetCurrentContext() == c->osm_ctx)
    c->osm.MakeCurrent(NULL, NULL, 0, 0, 0);
}

static void osm_destroy(glctx *c)
{
  if (c->osm_ctx) {
    osm_release(c);
    c->osm.DestroyContext(c->osm_ctx);
  }
  free(c->osm_buf);
  unload(&c->osm.lib);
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

static int osm_enumerate(void (*cb)(const glctx_config_info *, void *), void *user,
                         char *err, size_t n)
{
  osm_api a;
  size_t i;
  if (osm_load(&a, err, n)) return -1;
  unload(&a.lib);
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

/* ------------------------------------------------------------------------
 * EGL
 * --------------------------------------------------------------------- */

/* EGL displays are per process and not reference counted: the last user of
 * a display terminates it.  A tiny spin-locked table does the counting. */
static atomic_flag egl_lock = ATOMIC_FLAG_INIT;
static struct { EGLDisplay dpy; int refs; } egl_refs[32];

static void egl_lock_acquire(void)
{
  while (atomic_flag_test_and_set_explicit(&egl_lock, memory_order_acquire))
    sched_yield();
}

static void egl_lock_release(void)
{
  atomic_flag_clear_explicit(&egl_lock, memory_order_release);
}

static const char *egl_error_name(EGLint e)
{
  switch (e) {
  case EGL_SUCCESS: return "EGL_SUCCESS";
  case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
  case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
  case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
  case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
  case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
  case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
  case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
  case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
  case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
  case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
  case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
  case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
  case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
  case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
  default: return "unknown EGL error";
  }
}

/* Get and initialize the EGL display named by name (NULL/"surfaceless" or
 * "device").  On success *tracked says whether egl_close_display must
 * terminate it. */
static int egl_open_display(egl_api *a, const char *name, EGLDisplay *out,
                            int *egl_major, int *egl_minor, int *tracked,
                            char *err, size_t n)
{
  const char *cext;
  int device, i, slot = -1;
  EGLenum platform;
  void *native = NULL;
  EGLDeviceEXT dev = NULL;
  EGLDisplay dpy = EGL_NO_DISPLAY;
  EGLint maj = 0, min = 0;

  *out = EGL_NO_DISPLAY;
  *tracked = 0;
  if (!name || !*name || strcmp(name, "surfaceless") == 0) {
    device = 0;
    platform = EGL_PLATFORM_SURFACELESS_MESA;
  } else if (strcmp(name, "device") == 0) {
    device = 1;
    platform = EGL_PLATFORM_DEVICE_EXT;
  } else {
    set_err(err, n, "EGL: unknown display '%s' (expected \"surfaceless\" or \"device\")", name);
    return -1;
  }

  cext = a->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!cext) {
    a->GetError();
    set_err(err, n, "EGL: %s has no client extensions (EGL_EXT_client_extensions)", a->libname);
    return -1;
  }
  if (!device && !has_ext(cext, "EGL_MESA_platform_surfaceless")) {
    set_err(err, n, "EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is not supported");
    return -1;
  }
  if (device) {
    EGLint ndev = 0;
    if (!has_ext(cext, "EGL_EXT_platform_device") || !a->QueryDevicesEXT) {
      set_err(err, n, "EGL: the device platform (EGL_EXT_platform_device, eglQueryDevicesEXT) is not supported");
      return -1;
    }
    if (!a->QueryDevicesEXT(1, &dev, &ndev) || ndev < 1) {
      set_err(err, n, "EGL: eglQueryDevicesEXT found no EGL device");
      return -1;
    }
    native = dev;
  }

  if (a->GetPlatformDisplayEXT && has_ext(cext, "EGL_EXT_platform_base"))
    dpy = a->GetPlatformDisplayEXT(platform, native, NULL);
  else if (a->GetPlatformDisplay)
    dpy = a->GetPlatformDisplay(platform, native, NULL);
  else {
    set_err(err, n, "EGL: neither eglGetPlatformDisplay nor eglGetPlatformDisplayEXT is available");
    return -1;
  }
  if (dpy == EGL_NO_DISPLAY) {
    EGLint e = a->GetError();
    set_err(err, n, "EGL: eglGetPlatformDisplay failed for the %s platform (%s)",
            device ? "device" : "surfaceless", egl_error_name(e));
    return -1;
  }

  egl_lock_acquire();
  if (!a->Initialize(dpy, &maj, &min)) {
    EGLint e = a->GetError();
    egl_lock_release();
    set_err(err, n, "EGL: eglInitialize failed on the %s platform (%s)",
            device ? "device" : "surfaceless", egl_error_name(e));
    return -1;
  }
  for (i = 0; i < (int)(sizeof egl_refs / sizeof egl_refs[0]); ++i) {
    if (egl_refs[i].refs > 0 && egl_refs[i].dpy == dpy) { slot = i; break; }
    if (egl_refs[i].refs == 0 && slot < 0) slot = i;
  }
  if (slot >= 0) {
    if (egl_refs[slot].refs == 0) egl_refs[slot].dpy = dpy;
    egl_refs[slot].refs++;
    *tracked = 1;
  } /* else: table full, never terminate this display */
  egl_lock_release();

  *out = dpy;
  if (egl_major) *egl_major = maj;
  if (egl_minor) *egl_minor = min;
  return 0;
}

static void egl_close_display(EGLDisplay dpy, int tracked)
{
  int i;
  if (!tracked || dpy == EGL_NO_DISPLAY) return;
  egl_lock_acquire();
  for (i = 0; i < (int)(sizeof egl_refs / sizeof egl_refs[0]); ++i) {
    if (egl_refs[i].refs > 0 && egl_refs[i].dpy == dpy) {
      /* The last user leaves the display initialized, as the libraries stay
       * loaded: eglTerminate would unload Mesa's driver under its own
       * allocations, and a later eglInitialize of it is cheap. */
      if (--egl_refs[i].refs == 0)
        egl_refs[i].dpy = EGL_NO_DISPLAY;
      break;
    }
  }
  egl_lock_release();
}

static EGLint egl_attr(egl_api *a, EGLDisplay d, EGLConfig cfg, EGLint attr)
{
  EGLint v = 0;
  if (!a->GetConfigAttrib(d, cfg, attr, &v)) {
    a->GetError();
    return 0;
  }
  return v;
}

/* Choose an OpenGL pbuffer config, preferring 8-bit RGB(A) with depth. */
static int egl_choose(egl_api *a, EGLDisplay d, EGLConfig *out)
{
  EGLint attrs[] = {
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
    EGL_RED_SIZE, 1, EGL_GREEN_SIZE, 1, EGL_BLUE_SIZE, 1,
    EGL_DEPTH_SIZE, 24,
    EGL_NONE
  };
  EGLConfig cfgs[64];
  int pass;
  for (pass = 0; pass < 2; ++pass) {
    EGLint num = 0, i, best = -1, best_score = -1;
    if (pass == 1) attrs[10] = EGL_NONE; /* drop the depth requirement */
    if (!a->ChooseConfig(d, attrs, cfgs, 64, &num)) {
      a->GetError();
      continue;
    }
    for (i = 0; i < num; ++i) {
      int score = 0;
      if (egl_attr(a, d, cfgs[i], EGL_RED_SIZE) == 8 &&
          egl_attr(a, d, cfgs[i], EGL_GREEN_SIZE) == 8 &&
          egl_attr(a, d, cfgs[i], EGL_BLUE_SIZE) == 8)
        score += 4;
      if (egl_attr(a, d, cfgs[i], EGL_ALPHA_SIZE) == 8) score += 2;
      if (egl_attr(a, d, cfgs[i], EGL_STENCIL_SIZE) >= 8) score += 1;
      if (score > best_score) { best_score = score; best = i; }
    }
    if (best >= 0) {
      *out = cfgs[best];
      return 0;
    }
  }
  return -1;
}

static glctx *egl_create(const glctx_options *o, char *err, size_t n)
{
  glctx *c = calloc(1, sizeof *c);
  char what[128];
  const char *dext;
  EGLConfig cfg = EGL_NO_CONFIG_KHR;
  EGLint ca[16], k = 0, emaj = 0, emin = 0, e;
  int major, minor, egl15, khr_cc;

  if (!c) {
    set_err(err, n, "EGL: out of memory");
    return NULL;
  }
  c->platform = GLCTX_PLATFORM_EGL;
  c->width = fix_size(o->width);
  c->height = fix_size(o->height);
  c->egl_dpy = EGL_NO_DISPLAY;
  c->egl_ctx = EGL_NO_CONTEXT;
  c->egl_surf = EGL_NO_SURFACE;
  describe(what, sizeof what, o);
  if (egl_load(&c->egl, err, n)) {
    free(c);
    return NULL;
  }
  if (egl_open_display(&c->egl, o->display, &c->egl_dpy, &emaj, &emin,
                       &c->egl_tracked, err, n))
    goto fail;
  dext = c->egl.QueryString(c->egl_dpy, EGL_EXTENSIONS);
  egl15 = emaj > 1 || (emaj == 1 && emin >= 5);
  khr_cc = has_ext(dext, "EGL_KHR_create_context");

  if (!c->egl.BindAPI(EGL_OPENGL_API)) {
    e = c->egl.GetError();
    set_err(err, n, "EGL: eglBindAPI(EGL_OPENGL_API) failed (%s); desktop OpenGL is not supported",
            egl_error_name(e));
    goto fail;
  }

  if (egl_choose(&c->egl, c->egl_dpy, &cfg)) {
    if (!has_ext(dext, "EGL_KHR_no_config_context") &&
        !has_ext(dext, "EGL_MESA_configless_context")) {
      set_err(err, n, "EGL: no config with EGL_OPENGL_BIT and EGL_PBUFFER_BIT, and EGL_KHR_no_config_context is not supported");
      goto fail;
    }
    cfg = EGL_NO_CONFIG_KHR;
  }

  effective_version(o, &major, &minor);
  if ((major > 0 || o->profile != GLCTX_PROFILE_ANY || o->debug || o->forward_compatible) &&
      !egl15 && !khr_cc) {
    set_err(err, n, "EGL: EGL %d.%d without EGL_KHR_create_context cannot create %s",
            emaj, emin, what);
    goto fail;
  }
  if (major > 0) {
    ca[k++] = EGL_CONTEXT_MAJOR_VERSION; ca[k++] = major;
    ca[k++] = EGL_CONTEXT_MINOR_VERSION; ca[k++] = minor;
  }
  if (o->profile != GLCTX_PROFILE_ANY) {
    ca[k++] = EGL_CONTEXT_OPENGL_PROFILE_MASK;
    ca[k++] = o->profile == GLCTX_PROFILE_CORE ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                               : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
  }
  if (o->debug || o->forward_compatible) {
    if (khr_cc) {
      ca[k++] = EGL_CONTEXT_FLAGS_KHR;
      ca[k++] = (o->debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0) |
                (o->forward_compatible ? EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE_BIT_KHR : 0);
    } else {
      if (o->debug) { ca[k++] = EGL_CONTEXT_OPENGL_DEBUG; ca[k++] = EGL_TRUE; }
      if (o->forward_compatible) { ca[k++] = EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE; ca[k++] = EGL_TRUE; }
    }
  }
  ca[k++] = EGL_NONE;

  c->egl_ctx = c->egl.CreateContext(c->egl_dpy, cfg, EGL_NO_CONTEXT, ca);
  if (c->egl_ctx == EGL_NO_CONTEXT) {
    e = c->egl.GetError();
    set_err(err, n, "EGL: eglCreateContext failed for %s (%s)", what, egl_error_name(e));
    goto fail;
  }

  if (cfg != EGL_NO_CONFIG_KHR) {
    const EGLint sa[] = { EGL_WIDTH, c->width, EGL_HEIGHT, c->height, EGL_NONE };
    c->egl_surf = c->egl.CreatePbufferSurface(c->egl_dpy, cfg, sa);
    if (c->egl_surf == EGL_NO_SURFACE) {
      e = c->egl.GetError();
      if (!has_ext(dext, "EGL_KHR_surfaceless_context")) {
        set_err(err, n, "EGL: eglCreatePbufferSurface %dx%d failed (%s)",
                c->width, c->height, egl_error_name(e));
        goto fail;
      }
    }
  }
  if (!c->egl.MakeCurrent(c->egl_dpy, c->egl_surf, c->egl_surf, c->egl_ctx)) {
    e = c->egl.GetError();
    set_err(err, n, "EGL: eglMakeCurrent failed%s (%s)",
            c->egl_surf == EGL_NO_SURFACE ? " without a surface" : "", egl_error_name(e));
    goto fail;
  }
  fetch_get_error(c);
  if (!c->GetError) {
    set_err(err, n, "EGL: eglGetProcAddress does not return glGetError");
    goto fail;
  }
  return c;
fail:
  glctx_destroy(c);
  return NULL;
}

static void egl_release(glctx *c)
{
  if (c->egl_ctx != EGL_NO_CONTEXT && c->egl.GetCurrentContext() == c->egl_ctx)
    c->egl.MakeCurrent(c->egl_dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

static void egl_destroy(glctx *c)
{
  if (c->egl.lib) {
    egl_release(c);
    if (c->egl_surf != EGL_NO_SURFACE)
      c->egl.DestroySurface(c->egl_dpy, c->egl_surf);
    if (c->egl_ctx != EGL_NO_CONTEXT)
      c->egl.DestroyContext(c->egl_dpy, c->egl_ctx);
    egl_close_display(c->egl_dpy, c->egl_tracked);
  }
  unload(&c->egl.lib);
}

static const char *egl_surface_kind(EGLint st)
{
  static const char *const kinds[8] = {
    NULL, "pixmap", "pbuffer", "pbuffer,pixmap",
    "window", "window,pixmap", "window,pbuffer", "window,pbuffer,pixmap"
  };
  int i = ((st & EGL_WINDOW_BIT) ? 4 : 0) | ((st & EGL_PBUFFER_BIT) ? 2 : 0) |
          ((st & EGL_PIXMAP_BIT) ? 1 : 0);
  return kinds[i];
}

static int egl_enumerate(const char *display, void (*cb)(const glctx_config_info *, void *),
                         void *user, char *err, size_t n)
{
  egl_api a;
  EGLDisplay d;
  EGLConfig *cfgs;
  EGLint num = 0, i;
  int tracked;
  if (egl_load(&a, err, n)) return -1;
  if (egl_open_display(&a, display, &d, NULL, NULL, &tracked, err, n)) {
    unload(&a.lib);
    return -1;
  }
  if (!a.GetConfigs(d, NULL, 0, &num) || num < 0) {
    EGLint e = a.GetError();
    set_err(err, n, "EGL: eglGetConfigs failed (%s)", egl_error_name(e));
    num = -1;
    goto done;
  }
  if (num == 0) goto done;
  cfgs = malloc(sizeof *cfgs * (size_t)num);
  if (!cfgs) {
    set_err(err, n, "EGL: out of memory");
    num = -1;
    goto done;
  }
  if (!a.GetConfigs(d, cfgs, num, &num)) {
    EGLint e = a.GetError();
    set_err(err, n, "EGL: eglGetConfigs failed (%s)", egl_error_name(e));
    free(cfgs);
    num = -1;
    goto done;
  }
  for (i = 0; i < num; ++i) {
    glctx_config_info ci;
    EGLint st = egl_attr(&a, d, cfgs[i], EGL_SURFACE_TYPE);
    memset(&ci, 0, sizeof ci);
    ci.id = egl_attr(&a, d, cfgs[i], EGL_CONFIG_ID);
    ci.red = egl_attr(&a, d, cfgs[i], EGL_RED_SIZE);
    ci.green = egl_attr(&a, d, cfgs[i], EGL_GREEN_SIZE);
    ci.blue = egl_attr(&a, d, cfgs[i], EGL_BLUE_SIZE);
    ci.alpha = egl_attr(&a, d, cfgs[i], EGL_ALPHA_SIZE);
    ci.depth = egl_attr(&a, d, cfgs[i], EGL_DEPTH_SIZE);
    ci.stencil = egl_attr(&a, d, cfgs[i], EGL_STENCIL_SIZE);
    ci.samples = egl_attr(&a, d, cfgs[i], EGL_SAMPLES);
    ci.level = egl_attr(&a, d, cfgs[i], EGL_LEVEL);
    /* EGL configs carry no double-buffer bit; window surfaces have a back
     * buffer, pbuffers do not. */
    ci.double_buffer = (st & EGL_WINDOW_BIT) ? 1 : 0;
    ci.kind = egl_surface_kind(st);
    if (cb) cb(&ci, user);
  }
  free(cfgs);
done:
  egl_close_display(d, tracked);
  unload(&a.lib);
  return num;
}

/* ------------------------------------------------------------------------
 * GLX
 * --------------------------------------------------------------------- */

/* Xlib error handlers are process wide; this one only records the code. */
static volatile int x_error_code;

static int x_error_handler(Display *d, XErrorEvent *e)
{
  (void)d;
  if (!x_error_code) x_error_code = e->error_code ? e->error_code : -1;
  return 0;
}

static int x_open(x11_api *x, const char *name, Display **out, char *err, size_t n)
{
  const char *shown = (name && *name) ? name : getenv("DISPLAY");
  *out = NULL;
  if (!shown || !*shown) {
    set_err(err, n, "GLX: no X display given and $DISPLAY is not set");
    return -1;
  }
  *out = x->OpenDisplay(shown);
  if (!*out) {
    set_err(err, n, "GLX: cannot open display '%s'", shown);
    return -1;
  }
  return 0;
}

static int glx_check_version(glx_api *g, Display *d, const char *name, char *err, size_t n)
{
  int maj = 0, min = 0;
  const char *shown = (name && *name) ? name : getenv("DISPLAY");
  if (!g->QueryVersion(d, &maj, &min)) {
    set_err(err, n, "GLX: display '%s' does not support the GLX extension", shown ? shown : "");
    return -1;
  }
  if (maj < 1 || (maj == 1 && min < 3)) {
    set_err(err, n, "GLX: GLX 1.3 or later is required, display '%s' has GLX %d.%d",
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
static int glx_pick_config(glctx *c, int visual, GLXFBConfig *out, char *err, size_t n)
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
      set_err(err, n, "GLX: no FBConfig or visual with id 0x%x", (unsigned)visual);
      return -1;
    }
    *out = cfgs[found];
    c->x11.Free(cfgs);
    if (!(glx_attr(&c->glx, d, *out, GLX_RENDER_TYPE) & GLX_RGBA_BIT)) {
      set_err(err, n, "GLX: FBConfig 0x%x is not an RGBA config", (unsigned)visual);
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
    set_err(err, n, "GLX: no RGBA FBConfig with a pbuffer or window drawable");
    return -1;
  }
}

static void glx_free_drawable(glctx *c)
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

static glctx *glx_create(const glctx_options *o, char *err, size_t n)
{
  glctx *c = calloc(1, sizeof *c);
  char what[128];
  GLXFBConfig cfg;
  XErrorHandler old = NULL;
  int installed = 0, major, minor, scr, drawable_type;

  if (!c) {
    set_err(err, n, "GLX: out of memory");
    return NULL;
  }
  c->platform = GLCTX_PLATFORM_GLX;
  c->width = fix_size(o->width);
  c->height = fix_size(o->height);
  describe(what, sizeof what, o);
  if (x11_load(&c->x11, err, n) || glx_load(&c->glx, err, n)) goto fail;
  if (x_open(&c->x11, o->display, &c->x_dpy, err, n)) goto fail;
  if (glx_check_version(&c->glx, c->x_dpy, o->display, err, n)) goto fail;
  scr = DefaultScreen(c->x_dpy);

  x_error_code = 0;
  old = c->x11.SetErrorHandler(x_error_handler);
  installed = 1;

  if (glx_pick_config(c, o->visual, &cfg, err, n)) goto fail;
  c->glx_visual_id = glx_attr(&c->glx, c->x_dpy, cfg, GLX_VISUAL_ID);

  effective_version(o, &major, &minor);
  if (major > 0 || o->profile != GLCTX_PROFILE_ANY || o->debug || o->forward_compatible) {
    const char *ext = c->glx.QueryExtensionsString(c->x_dpy, scr);
    PFNGLXCREATECONTEXTATTRIBSARBPROC create = NULL;
    int ca[16], k = 0;
    glctx_voidfn p;
    if (!has_ext(ext, "GLX_ARB_create_context")) {
      set_err(err, n, "GLX: GLX_ARB_create_context is not supported, cannot create %s", what);
      goto fail;
    }
    if (o->profile != GLCTX_PROFILE_ANY && !has_ext(ext, "GLX_ARB_create_context_profile")) {
      set_err(err, n, "GLX: GLX_ARB_create_context_profile is not supported, cannot create %s", what);
      goto fail;
    }
    p = c->glx.GetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
    memcpy(&create, &p, sizeof p);
    if (!create) {
      set_err(err, n, "GLX: glXGetProcAddressARB does not return glXCreateContextAttribsARB");
      goto fail;
    }
    if (major > 0) {
      ca[k++] = GLX_CONTEXT_MAJOR_VERSION_ARB; ca[k++] = major;
      ca[k++] = GLX_CONTEXT_MINOR_VERSION_ARB; ca[k++] = minor;
    }
    if (o->profile != GLCTX_PROFILE_ANY) {
      ca[k++] = GLX_CONTEXT_PROFILE_MASK_ARB;
      ca[k++] = o->profile == GLCTX_PROFILE_CORE ? GLX_CONTEXT_CORE_PROFILE_BIT_ARB
                                                 : GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB;
    }
    if (o->debug || o->forward_compatible) {
      ca[k++] = GLX_CONTEXT_FLAGS_ARB;
      ca[k++] = (o->debug ? GLX_CONTEXT_DEBUG_BIT_ARB : 0) |
                (o->forward_compatible ? GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB : 0);
    }
    ca[k++] = None;
    c->glx_ctx = create(c->x_dpy, cfg, NULL, True, ca);
    c->x11.Sync(c->x_dpy, False);
    if (!c->glx_ctx || x_error_code) {
      set_err(err, n, "GLX: glXCreateContextAttribsARB failed for %s (X error %d)",
              what, x_error_code);
      goto fail;
    }
  } else {
    c->glx_ctx = c->glx.CreateNewContext(c->x_dpy, cfg, GLX_RGBA_TYPE, NULL, True);
    c->x11.Sync(c->x_dpy, False);
    if (!c->glx_ctx || x_error_code) {
      set_err(err, n, "GLX: glXCreateNewContext failed (X error %d)", x_error_code);
      goto fail;
    }
  }

  drawable_type = glx_attr(&c->glx, c->x_dpy, cfg, GLX_DRAWABLE_TYPE);
  if (drawable_type & GLX_PBUFFER_BIT) {
    const int pa[] = { GLX_PBUFFER_WIDTH, c->width, GLX_PBUFFER_HEIGHT, c->height, None };
    c->glx_is_pbuffer = 1;
    c->glx_draw = c->glx.CreatePbuffer(c->x_dpy, cfg, pa);
    c->x11.Sync(c->x_dpy, False);
    if (!c->glx_draw || x_error_code) {
      set_err(err, n, "GLX: glXCreatePbuffer %dx%d failed (X error %d)",
              c->width, c->height, x_error_code);
      goto fail;
    }
  } else if (drawable_type & GLX_WINDOW_BIT) {
    XVisualInfo *vi = c->glx.GetVisualFromFBConfig(c->x_dpy, cfg);
    XSetWindowAttributes swa;
    Window root;
    if (!vi) {
      set_err(err, n, "GLX: the chosen FBConfig has no X visual for a window");
      goto fail;
    }
    root = RootWindow(c->x_dpy, vi->screen);
    c->x_cmap = c->x11.CreateColormap(c->x_dpy, root, vi->visual, AllocNone);
    memset(&swa, 0, sizeof swa);
    swa.colormap = c->x_cmap;
    swa.border_pixel = 0;
    c->x_win = c->x11.CreateWindow(c->x_dpy, root, 0, 0, (unsigned)c->width,
                                   (unsigned)c->height, 0, vi->depth, InputOutput,
                                   vi->visual, CWBorderPixel | CWColormap, &swa);
    c->x11.Free(vi);
    c->glx_is_pbuffer = 0;
    if (c->x_win) c->glx_draw = c->glx.CreateWindow(c->x_dpy, cfg, c->x_win, NULL);
    c->x11.Sync(c->x_dpy, False);
    if (!c->x_win || !c->glx_draw || x_error_code) {
      set_err(err, n, "GLX: cannot create a %dx%d window for the chosen FBConfig (X error %d)",
              c->width, c->height, x_error_code);
      goto fail;
    }
  } else {
    set_err(err, n, "GLX: the chosen FBConfig supports neither pbuffers nor windows");
    goto fail;
  }

  if (!c->glx.MakeContextCurrent(c->x_dpy, c->glx_draw, c->glx_draw, c->glx_ctx)) {
    c->x11.Sync(c->x_dpy, False);
    set_err(err, n, "GLX: glXMakeContextCurrent failed (X error %d)", x_error_code);
    goto fail;
  }
  c->x11.Sync(c->x_dpy, False);
  if (x_error_code) {
    set_err(err, n, "GLX: glXMakeContextCurrent failed (X error %d)", x_error_code);
    goto fail;
  }
  c->x11.SetErrorHandler(old);
  installed = 0;

  fetch_get_error(c);
  if (!c->GetError) {
    set_err(err, n, "GLX: glXGetProcAddressARB does not return glGetError");
    goto fail;
  }
  return c;
fail:
  if (installed) c->x11.SetErrorHandler(old);
  glctx_destroy(c);
  return NULL;
}

static void glx_release(glctx *c)
{
  if (c->glx_ctx && c->glx.GetCurrentContext() == c->glx_ctx)
    c->glx.MakeContextCurrent(c->x_dpy, None, None, NULL);
}

static void glx_destroy(glctx *c)
{
  if (c->x_dpy) {
    XErrorHandler old = c->x11.SetErrorHandler(x_error_handler);
    if (c->glx_ctx) glx_release(c);
    glx_free_drawable(c);
    if (c->glx_ctx) c->glx.DestroyContext(c->x_dpy, c->glx_ctx);
    c->x11.Sync(c->x_dpy, False);
    c->x11.CloseDisplay(c->x_dpy);
    c->x11.SetErrorHandler(old);
    c->x_dpy = NULL;
  }
  /* libGL before libX11: its display-close hooks live in libGL. */
  unload(&c->glx.lib);
  unload(&c->x11.lib);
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
  glctx tmp; /* only the GLX/X11 members are used */
  GLXFBConfig *cfgs;
  int num = 0, i;
  memset(&tmp, 0, sizeof tmp);
  if (x11_load(&tmp.x11, err, n) || glx_load(&tmp.glx, err, n) ||
      x_open(&tmp.x11, display, &tmp.x_dpy, err, n) ||
      glx_check_version(&tmp.glx, tmp.x_dpy, display, err, n)) {
    glx_destroy(&tmp);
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
  glx_destroy(&tmp);
  return num;
}

/* ------------------------------------------------------------------------
 * Public API
 * --------------------------------------------------------------------- */

void glctx_default_options(glctx_options *o)
{
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->platform = GLCTX_PLATFORM_AUTO;
  o->profile = GLCTX_PROFILE_ANY;
  o->display = NULL;
  o->visual = -1;
}

const char *glctx_platform_name(glctx_platform p)
{
  switch (p) {
  case GLCTX_PLATFORM_AUTO: return "auto";
  case GLCTX_PLATFORM_GLX: return "glx";
  case GLCTX_PLATFORM_EGL: return "egl";
  case GLCTX_PLATFORM_OSMESA: return "osmesa";
  default: return "unknown";
  }
}

static int ieq(const char *a, const char *b)
{
  for (; *a && *b; ++a, ++b) {
    char x = *a, y = *b;
    if (x >= 'A' && x <= 'Z') x = (char)(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = (char)(y - 'A' + 'a');
    if (x != y) return 0;
  }
  return *a == *b;
}

int glctx_parse_platform(const char *s, glctx_platform *out)
{
  static const glctx_platform all[] = {
    GLCTX_PLATFORM_AUTO, GLCTX_PLATFORM_GLX, GLCTX_PLATFORM_EGL, GLCTX_PLATFORM_OSMESA
  };
  size_t i;
  if (!s) return -1;
  for (i = 0; i < sizeof all / sizeof all[0]; ++i) {
    if (ieq(s, glctx_platform_name(all[i]))) {
      if (out) *out = all[i];
      return 0;
    }
  }
  return -1;
}

glctx_platform glctx_default_platform(const char *display)
{
  {
    x11_api x;
    if (x11_load(&x, NULL, 0) == 0) {
      Display *d = x.OpenDisplay(display && *display ? display : NULL);
      if (d) x.CloseDisplay(d);
      unload(&x.lib);
      if (d) return GLCTX_PLATFORM_GLX;
    }
  }
  {
    egl_api a;
    if (egl_load(&a, NULL, 0) == 0) {
      EGLDisplay d;
      int tracked, ok;
      ok = egl_open_display(&a, NULL, &d, NULL, NULL, &tracked, NULL, 0) == 0;
      if (ok) egl_close_display(d, tracked);
      unload(&a.lib);
      if (ok) return GLCTX_PLATFORM_EGL;
    }
  }
  return GLCTX_PLATFORM_OSMESA;
}

/* AUTO resolution; an X display name is no EGL display name, so EGL chosen
 * automatically uses its default (surfaceless) unless "device" was given. */
static glctx_platform resolve(glctx_platform p, const char *display, const char **egl_display)
{
  *egl_display = display;
  if (p != GLCTX_PLATFORM_AUTO) return p;
  p = glctx_default_platform(display);
  if (p == GLCTX_PLATFORM_EGL && !(display && strcmp(display, "device") == 0))
    *egl_display = NULL;
  return p;
}

glctx *glctx_create(const glctx_options *o, char *err, size_t errlen)
{
  glctx_options def;
  const char *egl_display;
  if (err && errlen) err[0] = '\0';
  if (!o) {
    glctx_default_options(&def);
    o = &def;
  }
  switch (resolve(o->platform, o->display, &egl_display)) {
  case GLCTX_PLATFORM_GLX:
    return glx_create(o, err, errlen);
  case GLCTX_PLATFORM_EGL:
    if (egl_display != o->display) {
      def = *o;
      def.display = egl_display;
      o = &def;
    }
    return egl_create(o, err, errlen);
  case GLCTX_PLATFORM_OSMESA:
    return osm_create(o, err, errlen);
  default:
    set_err(err, errlen, "glcontext: unknown platform %d", (int)o->platform);
    return NULL;
  }
}

void glctx_destroy(glctx *c)
{
  if (!c) return;
  switch (c->platform) {
  case GLCTX_PLATFORM_GLX: glx_destroy(c); break;
  case GLCTX_PLATFORM_EGL: egl_destroy(c); break;
  case GLCTX_PLATFORM_OSMESA: osm_destroy(c); break;
  default: break;
  }
  free(c);
}

glctx_platform glctx_get_platform(const glctx *c)
{
  return c ? c->platform : GLCTX_PLATFORM_AUTO;
}

int glctx_visual_id(const glctx *c)
{
  return c && c->platform == GLCTX_PLATFORM_GLX ? c->glx_visual_id : -1;
}

void *glctx_get_proc_address(const glctx *c, const char *name)
{
  void *r = NULL;
  if (!c || !name) return NULL;
  switch (c->platform) {
  case GLCTX_PLATFORM_GLX: {
    glctx_voidfn f = c->glx.GetProcAddressARB((const GLubyte *)name);
    memcpy(&r, &f, sizeof r);
    break;
  }
  case GLCTX_PLATFORM_EGL: {
    __eglMustCastToProperFunctionPointerType f = c->egl.GetProcAddress(name);
    memcpy(&r, &f, sizeof r);
    break;
  }
  case GLCTX_PLATFORM_OSMESA: {
    OSMESAproc f = c->osm.GetProcAddress(name);
    memcpy(&r, &f, sizeof r);
    break;
  }
  default: break;
  }
  return r;
}

void *glctx_native_display(const glctx *c)
{
  if (!c) return NULL;
  switch (c->platform) {
  case GLCTX_PLATFORM_GLX: return (void *)c->x_dpy;
  case GLCTX_PLATFORM_EGL: return (void *)c->egl_dpy;
  default: return NULL;
  }
}

int glctx_make_current(glctx *c)
{
  if (!c) return -1;
  switch (c->platform) {
  case GLCTX_PLATFORM_GLX:
    return c->glx.MakeContextCurrent(c->x_dpy, c->glx_draw, c->glx_draw, c->glx_ctx) ? 0 : -1;
  case GLCTX_PLATFORM_EGL:
    return c->egl.MakeCurrent(c->egl_dpy, c->egl_surf, c->egl_surf, c->egl_ctx) ? 0 : -1;
  case GLCTX_PLATFORM_OSMESA:
    return c->osm.MakeCurrent(c->osm_ctx, c->osm_buf, GL_UNSIGNED_BYTE, c->width, c->height) ? 0 : -1;
  default:
    return -1;
  }
}

void glctx_release_current(glctx *c)
{
  if (!c) return;
  switch (c->platform) {
  case GLCTX_PLATFORM_GLX: glx_release(c); break;
  case GLCTX_PLATFORM_EGL: egl_release(c); break;
  case GLCTX_PLATFORM_OSMESA: osm_release(c); break;
  default: break;
  }
}

int glctx_enumerate_configs(glctx_platform p, const char *display,
                            void (*cb)(const glctx_config_info *, void *),
                            void *user, char *err, size_t errlen)
{
  const char *egl_display;
  if (err && errlen) err[0] = '\0';
  switch (resolve(p, display, &egl_display)) {
  case GLCTX_PLATFORM_GLX: return glx_enumerate(display, cb, user, err, errlen);
  case GLCTX_PLATFORM_EGL: return egl_enumerate(egl_display, cb, user, err, errlen);
  case GLCTX_PLATFORM_OSMESA: return osm_enumerate(cb, user, err, errlen);
  default:
    set_err(err, errlen, "glcontext: unknown platform %d", (int)p);
    return -1;
  }
}
