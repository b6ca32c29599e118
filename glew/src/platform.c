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

/* A symbol of a platform library, only if the application loaded that library. */
void *glew_platform_symbol(int kind, const char *name) {
  const char *const *lib = libs_of(kind);
  for (; lib && *lib; ++lib) {
    void *handle = dlopen(*lib, RTLD_LAZY | RTLD_NOLOAD);
    if (handle) {
      void *sym = dlsym(handle, name);
      dlclose(handle); /* only drops the reference NOLOAD took */
      if (sym)
        return sym;
    }
  }
  return dlsym(RTLD_DEFAULT, name);
}

typedef void *(*current_context_fn)(void);

static int has_current_context(int kind, const char *getter) {
  current_context_fn current = (current_context_fn)glew_platform_symbol(kind, getter);
  return current && current() != NULL;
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
    out->getproc = getproc;
    return 1;
  }
  out->kind = GLEW_PLATFORM_NONE;
  out->getproc = NULL;
  return 0;
}

static struct glew_platform current_platform;

const struct glew_platform *glew_current_platform(void) { return &current_platform; }

void glew_set_current_platform(const struct glew_platform *p) { current_platform = *p; }
