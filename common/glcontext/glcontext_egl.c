/*
 * glcontext_egl.c - glcontext's EGL platform: Mesa's surfaceless platform or the first device
 * of EGL_EXT_platform_device, with a pbuffer surface where a config has one, from libEGL.so.1
 * opened at run time. See glcontext_internal.h.
 */
#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include "glcontext_internal.h"

#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EGL_NO_PROTOTYPES 1
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

#ifndef EGL_NO_CONFIG_KHR
#define EGL_NO_CONFIG_KHR ((EGLConfig)0)
#endif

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
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceStringEXT;   /* optional */
} egl_api;

static int egl_load(egl_api *a, char *err, size_t n)
{
  static const char *const names[] = { "libEGL.so.1", "libEGL.so", NULL };
  static const glctx_required_sym req[] = {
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
  if (glctx_load_required(&a->lib, names, &a->libname, req, sizeof req / sizeof req[0], a, "EGL", err, n))
    return -1;
  LOADSYM(a->lib, a->GetPlatformDisplay, "eglGetPlatformDisplay");
  {
    __eglMustCastToProperFunctionPointerType p;
    p = a->GetProcAddress("eglGetPlatformDisplayEXT");
    memcpy(&a->GetPlatformDisplayEXT, &p, sizeof p);
    p = a->GetProcAddress("eglQueryDevicesEXT");
    memcpy(&a->QueryDevicesEXT, &p, sizeof p);
    p = a->GetProcAddress("eglQueryDeviceStringEXT");
    memcpy(&a->QueryDeviceStringEXT, &p, sizeof p);
  }
  return 0;
}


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

/* Gets and initializes the display of `platform` for `native` (a device or
 * EGL_DEFAULT_DISPLAY), `what` naming it in errors; counts it in egl_refs.
 * On success *tracked says whether egl_close_display must count it down. */
static int egl_platform_display(egl_api *a, const char *cext, EGLenum platform, void *native,
                                const char *what, EGLDisplay *out, int *egl_major, int *egl_minor,
                                int *tracked, char *err, size_t n)
{
  int i, slot = -1;
  EGLDisplay dpy = EGL_NO_DISPLAY;
  EGLint maj = 0, min = 0;

  if (a->GetPlatformDisplayEXT && glctx_has_ext(cext, "EGL_EXT_platform_base"))
    dpy = a->GetPlatformDisplayEXT(platform, native, NULL);
  else if (a->GetPlatformDisplay)
    dpy = a->GetPlatformDisplay(platform, native, NULL);
  else {
    glctx_set_err(err, n, "EGL: neither eglGetPlatformDisplay nor eglGetPlatformDisplayEXT is available");
    return -1;
  }
  if (dpy == EGL_NO_DISPLAY) {
    EGLint e = a->GetError();
    glctx_set_err(err, n, "EGL: eglGetPlatformDisplay failed for the %s (%s)", what, egl_error_name(e));
    return -1;
  }

  egl_lock_acquire();
  if (!a->Initialize(dpy, &maj, &min)) {
    EGLint e = a->GetError();
    egl_lock_release();
    glctx_set_err(err, n, "EGL: eglInitialize failed on the %s (%s)", what, egl_error_name(e));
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

/* The client extensions, or NULL with a sentence in err. */
static const char *egl_client_extensions(egl_api *a, char *err, size_t n)
{
  const char *cext = a->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!cext) {
    a->GetError();
    glctx_set_err(err, n, "EGL: %s has no client extensions (EGL_EXT_client_extensions)", a->libname);
  }
  return cext;
}

/* Get and initialize the EGL display named by name (NULL/"surfaceless" or
 * "device": the first device).  On success *tracked says whether
 * egl_close_display must count it down. */
static int egl_open_display(egl_api *a, const char *name, EGLDisplay *out,
                            int *egl_major, int *egl_minor, int *tracked,
                            char *err, size_t n)
{
  const char *cext;
  int device;
  EGLDeviceEXT dev = NULL;

  *out = EGL_NO_DISPLAY;
  *tracked = 0;
  if (!name || !*name || strcmp(name, "surfaceless") == 0) {
    device = 0;
  } else if (strcmp(name, "device") == 0) {
    device = 1;
  } else {
    glctx_set_err(err, n, "EGL: unknown display '%s' (expected \"surfaceless\" or \"device\")", name);
    return -1;
  }

  cext = egl_client_extensions(a, err, n);
  if (!cext) return -1;
  if (!device && !glctx_has_ext(cext, "EGL_MESA_platform_surfaceless")) {
    glctx_set_err(err, n, "EGL: the surfaceless platform (EGL_MESA_platform_surfaceless) is not supported");
    return -1;
  }
  if (device) {
    EGLint ndev = 0;
    if (!glctx_has_ext(cext, "EGL_EXT_platform_device") || !a->QueryDevicesEXT) {
      glctx_set_err(err, n, "EGL: the device platform (EGL_EXT_platform_device, eglQueryDevicesEXT) is not supported");
      return -1;
    }
    if (!a->QueryDevicesEXT(1, &dev, &ndev) || ndev < 1) {
      glctx_set_err(err, n, "EGL: eglQueryDevicesEXT found no EGL device");
      return -1;
    }
    return egl_platform_display(a, cext, EGL_PLATFORM_DEVICE_EXT, dev, "device platform", out, egl_major,
                                egl_minor, tracked, err, n);
  }
  return egl_platform_display(a, cext, EGL_PLATFORM_SURFACELESS_MESA, NULL,
                              "surfaceless platform", out, egl_major, egl_minor, tracked, err, n);
}

/* The first EGL device that is not Mesa's software one (a GPU) that initializes: its
 * index, or -1 where there is none. */
static int egl_open_gpu(egl_api *a, EGLDisplay *out, int *egl_major, int *egl_minor, int *tracked)
{
  EGLDeviceEXT devices[16];
  EGLint count = 0, i;
  const char *cext = a->QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!cext || !glctx_has_ext(cext, "EGL_EXT_platform_device") || !a->QueryDevicesEXT ||
      !a->QueryDeviceStringEXT || !a->QueryDevicesEXT(16, devices, &count)) {
    a->GetError();
    return -1;
  }
  for (i = 0; i < count; ++i) {
    const char *ext = a->QueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
    if (glctx_has_ext(ext, "EGL_MESA_device_software")) continue;
    if (egl_platform_display(a, cext, EGL_PLATFORM_DEVICE_EXT, devices[i], "device platform", out, egl_major,
                             egl_minor, tracked, NULL, 0) == 0)
      return i;
  }
  return -1;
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

/* A desktop OpenGL context for `request` on `d` (a config or EGL_NO_CONFIG_KHR), sharing
 * with `share`, on a display of EGL maj.min: the one place both kinds of context are made.
 * `what` describes the request as it was asked. EGL_NO_CONTEXT and a sentence in err where it cannot. */
static EGLContext egl_new_context(egl_api *a, EGLDisplay d, int maj, int min, EGLConfig cfg,
                                  const context_request *request, EGLContext share, const char *what,
                                  char *err, size_t n)
{
  EGLint ca[CONTEXT_ATTRIBUTES_MAX], e;
  EGLContext context;
  const int khr_cc = glctx_has_ext(a->QueryString(d, EGL_EXTENSIONS), "EGL_KHR_create_context");

  if (!a->BindAPI(EGL_OPENGL_API)) { /* per thread */
    e = a->GetError();
    glctx_set_err(err, n, "EGL: eglBindAPI(EGL_OPENGL_API) failed (%s); desktop OpenGL is not supported",
                  egl_error_name(e));
    return EGL_NO_CONTEXT;
  }
  if (!context_request_is_default(request) && !(maj > 1 || (maj == 1 && min >= 5)) && !khr_cc) {
    glctx_set_err(err, n, "EGL: EGL %d.%d without EGL_KHR_create_context cannot create %s", maj, min, what);
    return EGL_NO_CONTEXT;
  }
  context_request_egl_attributes(request, khr_cc, ca);
  context = a->CreateContext(d, cfg, share, ca);
  if (context == EGL_NO_CONTEXT) {
    e = a->GetError();
    glctx_set_err(err, n, "EGL: eglCreateContext failed for %s (%s)", what, egl_error_name(e));
  }
  return context;
}

typedef struct egl_glctx {
  glctx base;
  egl_api egl;
  EGLDisplay egl_dpy;
  EGLContext egl_ctx;
  EGLSurface egl_surf;
  int egl_tracked;
} egl_glctx;

static glctx *egl_create(const glctx_options *o, char *err, size_t n)
{
  egl_glctx *c = glctx_alloc(sizeof *c, &glctx_egl_ops, GLCTX_PLATFORM_EGL, o);
  char what[128];
  const char *dext;
  EGLConfig cfg = EGL_NO_CONFIG_KHR;
  EGLint emaj = 0, emin = 0, e;
  const context_request asked = glctx_asked(o), request = glctx_effective(o);

  if (!c) {
    glctx_set_err(err, n, "EGL: out of memory");
    return NULL;
  }
  c->egl_dpy = EGL_NO_DISPLAY;
  c->egl_ctx = EGL_NO_CONTEXT;
  c->egl_surf = EGL_NO_SURFACE;
  context_request_describe(&asked, what, sizeof what);
  if (egl_load(&c->egl, err, n)) {
    free(c);
    return NULL;
  }
  if (egl_open_display(&c->egl, o->display, &c->egl_dpy, &emaj, &emin,
                       &c->egl_tracked, err, n))
    goto fail;
  dext = c->egl.QueryString(c->egl_dpy, EGL_EXTENSIONS);

  if (egl_choose(&c->egl, c->egl_dpy, &cfg)) {
    if (!glctx_has_ext(dext, "EGL_KHR_no_config_context") &&
        !glctx_has_ext(dext, "EGL_MESA_configless_context")) {
      glctx_set_err(err, n, "EGL: no config with EGL_OPENGL_BIT and EGL_PBUFFER_BIT, and EGL_KHR_no_config_context is not supported");
      goto fail;
    }
    cfg = EGL_NO_CONFIG_KHR;
  }
  c->egl_ctx = egl_new_context(&c->egl, c->egl_dpy, emaj, emin, cfg, &request, EGL_NO_CONTEXT, what, err, n);
  if (c->egl_ctx == EGL_NO_CONTEXT) goto fail;

  if (cfg != EGL_NO_CONFIG_KHR) {
    const EGLint sa[] = { EGL_WIDTH, c->base.width, EGL_HEIGHT, c->base.height, EGL_NONE };
    c->egl_surf = c->egl.CreatePbufferSurface(c->egl_dpy, cfg, sa);
    if (c->egl_surf == EGL_NO_SURFACE) {
      e = c->egl.GetError();
      if (!glctx_has_ext(dext, "EGL_KHR_surfaceless_context")) {
        glctx_set_err(err, n, "EGL: eglCreatePbufferSurface %dx%d failed (%s)",
                c->base.width, c->base.height, egl_error_name(e));
        goto fail;
      }
    }
  }
  if (!c->egl.MakeCurrent(c->egl_dpy, c->egl_surf, c->egl_surf, c->egl_ctx)) {
    e = c->egl.GetError();
    glctx_set_err(err, n, "EGL: eglMakeCurrent failed%s (%s)",
            c->egl_surf == EGL_NO_SURFACE ? " without a surface" : "", egl_error_name(e));
    goto fail;
  }
  glctx_fetch_get_error(&c->base);
  if (!c->base.GetError) {
    glctx_set_err(err, n, "EGL: eglGetProcAddress does not return glGetError");
    goto fail;
  }
  return &c->base;
fail:
  glctx_destroy(&c->base);
  return NULL;
}

static void egl_release(glctx *base)
{
  egl_glctx *c = (egl_glctx *)base;
  if (c->egl_ctx != EGL_NO_CONTEXT && c->egl.GetCurrentContext() == c->egl_ctx)
    c->egl.MakeCurrent(c->egl_dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

static void egl_destroy(glctx *base)
{
  egl_glctx *c = (egl_glctx *)base;
  if (c->egl.lib) {
    egl_release(base);
    if (c->egl_surf != EGL_NO_SURFACE)
      c->egl.DestroySurface(c->egl_dpy, c->egl_surf);
    if (c->egl_ctx != EGL_NO_CONTEXT)
      c->egl.DestroyContext(c->egl_dpy, c->egl_ctx);
    egl_close_display(c->egl_dpy, c->egl_tracked);
  }
  glctx_unload(&c->egl.lib);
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
    glctx_unload(&a.lib);
    return -1;
  }
  if (!a.GetConfigs(d, NULL, 0, &num) || num < 0) {
    EGLint e = a.GetError();
    glctx_set_err(err, n, "EGL: eglGetConfigs failed (%s)", egl_error_name(e));
    num = -1;
    goto done;
  }
  if (num == 0) goto done;
  cfgs = malloc(sizeof *cfgs * (size_t)num);
  if (!cfgs) {
    glctx_set_err(err, n, "EGL: out of memory");
    num = -1;
    goto done;
  }
  if (!a.GetConfigs(d, cfgs, num, &num)) {
    EGLint e = a.GetError();
    glctx_set_err(err, n, "EGL: eglGetConfigs failed (%s)", egl_error_name(e));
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
  glctx_unload(&a.lib);
  return num;
}

/* A surfaceless display initializes (an EGL display name is not an X one: the default). */
static int egl_available(const char *display)
{
  egl_api a;
  EGLDisplay d;
  int tracked, ok;
  (void)display;
  if (egl_load(&a, NULL, 0) != 0) return 0;
  ok = egl_open_display(&a, NULL, &d, NULL, NULL, &tracked, NULL, 0) == 0;
  if (ok) egl_close_display(d, tracked);
  glctx_unload(&a.lib);
  return ok;
}

static int egl_make_current(glctx *base)
{
  egl_glctx *c = (egl_glctx *)base;
  return c->egl.MakeCurrent(c->egl_dpy, c->egl_surf, c->egl_surf, c->egl_ctx) ? 0 : -1;
}

static void *egl_function(const egl_api *a, const char *name)
{
  __eglMustCastToProperFunctionPointerType f = a->GetProcAddress(name);
  void *r;
  memcpy(&r, &f, sizeof r);
  return r;
}

static void *egl_proc_address(const glctx *base, const char *name)
{
  return egl_function(&((const egl_glctx *)base)->egl, name);
}

static void *egl_native_display(const glctx *base)
{
  return (void *)((const egl_glctx *)base)->egl_dpy;
}

static int egl_visual_id(const glctx *c)
{
  (void)c;
  return -1;
}

/* Bare contexts: no config, no surface (EGL_KHR_no_config_context and
 * EGL_KHR_surfaceless_context). */
typedef struct egl_bare_display {
  glctx_bare_display base;
  egl_api egl;
  EGLDisplay dpy;
  int major, minor, tracked;
} egl_bare_display;

static glctx_bare_display *egl_bare_open(const char *display, char *err, size_t n)
{
  static const char *const needed[] = { "EGL_KHR_surfaceless_context", "EGL_KHR_create_context" };
  egl_bare_display *d = calloc(1, sizeof *d);
  const char *dext;
  size_t i;
  int device = -1;
  if (!d) {
    glctx_set_err(err, n, "EGL: out of memory");
    return NULL;
  }
  if (egl_load(&d->egl, err, n)) {
    free(d);
    return NULL;
  }
  if (display && strcmp(display, "gpu") == 0) {
    device = egl_open_gpu(&d->egl, &d->dpy, &d->major, &d->minor, &d->tracked);
    display = NULL; /* none: the surfaceless platform */
  }
  if (device < 0 && egl_open_display(&d->egl, display, &d->dpy, &d->major, &d->minor, &d->tracked, err, n)) {
    glctx_unload(&d->egl.lib);
    free(d);
    return NULL;
  }
  if (device >= 0)
    snprintf(d->base.description, sizeof d->base.description, "EGL device %d", device);
  else
    snprintf(d->base.description, sizeof d->base.description, "EGL %s",
             display && strcmp(display, "device") == 0 ? "device 0" : "surfaceless");
  dext = d->egl.QueryString(d->dpy, EGL_EXTENSIONS);
  for (i = 0; i < sizeof needed / sizeof needed[0]; ++i) {
    if (!glctx_has_ext(dext, needed[i])) {
      glctx_set_err(err, n, "%s: no %s", d->base.description, needed[i]);
      goto fail;
    }
  }
  if (!glctx_has_ext(dext, "EGL_KHR_no_config_context") && !glctx_has_ext(dext, "EGL_MESA_configless_context")) {
    glctx_set_err(err, n, "%s: no EGL_KHR_no_config_context", d->base.description);
    goto fail;
  }
  return &d->base;
fail:
  egl_close_display(d->dpy, d->tracked);
  glctx_unload(&d->egl.lib);
  free(d);
  return NULL;
}

static void egl_bare_close(glctx_bare_display *base)
{
  egl_bare_display *d = (egl_bare_display *)base;
  egl_close_display(d->dpy, d->tracked);
  glctx_unload(&d->egl.lib);
  free(d);
}

static glctx_bare_context *egl_bare_create(glctx_bare_display *base, const context_request *request,
                                           const char *what, glctx_bare_context *share, char *err, size_t n)
{
  egl_bare_display *d = (egl_bare_display *)base;
  return (glctx_bare_context *)egl_new_context(&d->egl, d->dpy, d->major, d->minor, EGL_NO_CONFIG_KHR, request,
                                               (EGLContext)share, what, err, n);
}

static int egl_bare_make_current(glctx_bare_display *base, glctx_bare_context *c)
{
  egl_bare_display *d = (egl_bare_display *)base;
  d->egl.BindAPI(EGL_OPENGL_API); /* per thread */
  return d->egl.MakeCurrent(d->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, c ? (EGLContext)c : EGL_NO_CONTEXT) ? 0 : -1;
}

static void egl_bare_destroy(glctx_bare_display *base, glctx_bare_context *c)
{
  egl_bare_display *d = (egl_bare_display *)base;
  d->egl.DestroyContext(d->dpy, (EGLContext)c);
}

static void *egl_bare_proc_address(glctx_bare_display *base, const char *name)
{
  return egl_function(&((egl_bare_display *)base)->egl, name);
}

const glctx_platform_ops glctx_egl_ops = {
  egl_available, egl_create, egl_make_current, egl_release, egl_destroy,
  egl_proc_address, egl_native_display, egl_visual_id, egl_enumerate,
  egl_bare_open, egl_bare_close, egl_bare_create, egl_bare_make_current, egl_bare_destroy,
  egl_bare_proc_address,
};
