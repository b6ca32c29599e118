/*
 * Finds which of GLX, EGL and OSMesa owns the current context, at run time.
 * libGLEW links none of them: it looks them up among the libraries the
 * application has already loaded, so one build serves all three.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <string.h>

#include "glew_internal.h"

static const char *const osmesa_libs[] = {"libOSMesa.so.8", "libOSMesa.so", NULL};
static const char *const egl_libs[] = {"libEGL.so.1", "libEGL.so", NULL};
static const char *const glx_libs[] = {"libGLX.so.0", "libGL.so.1", "libGL.so", NULL};

static const char *const *libs_of(int kind) {
  switch (kind) {
  case GLEW_PLATFORM_OSMESA: return osmesa_libs;
  case GLEW_PLATFORM_EGL: return egl_libs;
  case GLEW_PLATFORM_GLX: return glx_libs;
  default: return NULL;
  }
}

/*
 * A symbol of a platform library that the application loaded. The global
 * scope comes first, so that a preloaded tracer's getters are the ones used;
 * then the libraries themselves, which the application may have dlopen'ed
 * privately. Platform entry names (OSMesa*, egl*, glX*) are unique to their
 * library, so the global scope cannot mix platforms up.
 */
void *glew_platform_symbol(int kind, const char *name) {
  void *sym = dlsym(RTLD_DEFAULT, name);
  if (sym)
    return sym;
  for (const char *const *lib = libs_of(kind); lib && *lib; ++lib) {
    void *handle = dlopen(*lib, RTLD_LAZY | RTLD_NOLOAD);
    if (handle) {
      sym = dlsym(handle, name);
      dlclose(handle); /* only drops the reference NOLOAD took */
      if (sym)
        return sym;
    }
  }
  return NULL;
}

typedef void *(*current_context_fn)(void);

static int has_current_context(int kind, const char *getter) {
  current_context_fn current = (current_context_fn)glew_platform_symbol(kind, getter);
  return current && current() != NULL;
}

/*
 * GLX's getter costs about 2 us a name, dlsym about 0.1 us. When the
 * application links libGL (its GLX entry and its GL entry points come from one
 * object), the exported GL functions are the same context-independent
 * dispatch stubs the getter returns, so look them up with dlsym first. Going
 * through the global scope keeps an LD_PRELOAD tracer in the path.
 */
static glew_getproc_fn glx_getter;
static void *glx_scope; /* RTLD_DEFAULT, or libGL's handle when it is loaded privately */

static void *glx_fast_getproc(const char *name) {
  void *p = dlsym(glx_scope, name);
  return p ? p : glx_getter(name);
}

static int same_object(void *a, void *b) {
  Dl_info ia, ib;
  return a && b && dladdr(a, &ia) && dladdr(b, &ib) && ia.dli_fbase == ib.dli_fbase;
}

static int exports_gl_and_glx(void *scope) {
  return same_object(dlsym(scope, "glXGetProcAddressARB"), dlsym(scope, "glGetString"));
}

static glew_getproc_fn glx_getproc(glew_getproc_fn getter) {
  glx_getter = getter;
  glx_scope = RTLD_DEFAULT;
  if (exports_gl_and_glx(glx_scope))
    return glx_fast_getproc;
  /* The application dlopen'ed libGL privately. No tracer interposes the
     getter and GL together (it would have passed the test above), so asking
     libGL itself bypasses nobody. */
  void *libgl = dlopen("libGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
  if (libgl && exports_gl_and_glx(libgl)) {
    glx_scope = libgl; /* stays loaded: the application holds it */
    dlclose(libgl);
    return glx_fast_getproc;
  }
  if (libgl)
    dlclose(libgl);
  return getter;
}

int glew_platform_detect(struct glew_platform *out) {
  static const struct {
    int kind;
    const char *current, *getproc;
  } order[] = {
      {GLEW_PLATFORM_OSMESA, "OSMesaGetCurrentContext", "OSMesaGetProcAddress"},
      {GLEW_PLATFORM_EGL, "eglGetCurrentContext", "eglGetProcAddress"},
      {GLEW_PLATFORM_GLX, "glXGetCurrentContext", "glXGetProcAddressARB"},
  };
  for (size_t i = 0; i < sizeof order / sizeof order[0]; ++i) {
    if (!has_current_context(order[i].kind, order[i].current))
      continue;
    glew_getproc_fn getproc = (glew_getproc_fn)glew_platform_symbol(order[i].kind, order[i].getproc);
    if (!getproc)
      continue;
    out->kind = order[i].kind;
    out->getproc = order[i].kind == GLEW_PLATFORM_GLX ? glx_getproc(getproc) : getproc;
    return 1;
  }
  out->kind = GLEW_PLATFORM_NONE;
  out->getproc = NULL;
  return 0;
}

static struct glew_platform current_platform;

const struct glew_platform *glew_current_platform(void) { return &current_platform; }

void glew_set_current_platform(const struct glew_platform *p) { current_platform = *p; }
