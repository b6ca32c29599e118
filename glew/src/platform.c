/*
 * Finds which of GLX, EGL and OSMesa owns the current context, at run time.
 * libGLEW links none of them: it looks them up among the libraries the
 * application has already loaded, so one build serves all three.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <string.h>

#include "glew_internal.h"

/* The file names a platform's libraries start with: libOSMesa.so.8,
   libEGL.so.1, libGLX.so.0 or libGL.so.1 (or their development links). */
static const char *const osmesa_libs[] = {"libOSMesa.so", NULL};
static const char *const egl_libs[] = {"libEGL.so", NULL};
static const char *const glx_libs[] = {"libGLX.so", "libGL.so", NULL};

static const char *const *libs_of(int kind) {
  switch (kind) {
  case GLEW_PLATFORM_OSMESA: return osmesa_libs;
  case GLEW_PLATFORM_EGL: return egl_libs;
  case GLEW_PLATFORM_GLX: return glx_libs;
  default: return NULL;
  }
}

/* The mapped objects whose file name starts with one of a platform's. Only
   their names are taken in the callback: dlopen inside dl_iterate_phdr would
   take the loader's locks in the other order from a thread loading a library. */
enum { MAX_MATCHES = 4, MAX_PATH_LEN = 512 };
struct library_matches {
  const char *const *libs;
  int count;
  char paths[MAX_MATCHES][MAX_PATH_LEN];
};

static int match_object(struct dl_phdr_info *info, size_t size, void *data) {
  (void)size;
  struct library_matches *m = data;
  const char *slash = strrchr(info->dlpi_name, '/');
  const char *base = slash ? slash + 1 : info->dlpi_name;
  for (const char *const *lib = m->libs; *lib; ++lib)
    if (strncmp(base, *lib, strlen(*lib)) == 0 && strlen(info->dlpi_name) < MAX_PATH_LEN) {
      strcpy(m->paths[m->count++], info->dlpi_name);
      break;
    }
  return m->count == MAX_MATCHES;
}

/*
 * A symbol of a platform library that the application loaded. The global
 * scope comes first, so that a preloaded tracer's getters are the ones used;
 * then the libraries themselves, which the application may have dlopen'ed
 * privately. Platform entry names (OSMesa*, egl*, glX*) are unique to their
 * library, so the global scope cannot mix platforms up. The libraries are
 * looked for among the mapped objects: dlopen(RTLD_NOLOAD) by soname would
 * search the file system for each one that is not loaded (about 100 us each,
 * paid for every platform that is not the current one).
 */
void *glew_platform_symbol(int kind, const char *name) {
  void *sym = dlsym(RTLD_DEFAULT, name);
  if (sym || !libs_of(kind))
    return sym;
  struct library_matches m = {libs_of(kind), 0, {{0}}};
  dl_iterate_phdr(match_object, &m);
  for (int i = 0; i < m.count && !sym; ++i) {
    void *handle = dlopen(m.paths[i], RTLD_LAZY | RTLD_NOLOAD);
    if (handle) {
      sym = dlsym(handle, name);
      dlclose(handle); /* only drops the reference NOLOAD took */
    }
  }
  return sym;
}

typedef void *(*current_context_fn)(void);

static int has_current_context(int kind, const char *getter) {
  current_context_fn current = (current_context_fn)glew_platform_symbol(kind, getter);
  return current && current() != NULL;
}

/*
 * With glvnd and Mesa, GLX's getter costs about 0.4 us a name, EGL's 2-3 us
 * (Mesa searches its static function table), a dlsym that finds the name 0.1 us.
 * Where a library that exports the GL functions is at hand, its exports are
 * context-independent dispatch stubs, as good as what the getter returns, so
 * they are looked up with dlsym first and the getter asked only for the rest.
 * The global scope comes first, so that an LD_PRELOAD tracer stays in the path.
 */
struct fast_path {
  glew_getproc_fn getter;
  void *scope;    /* RTLD_DEFAULT, or a library's handle */
  int core_only;  /* the scope exports no name with a vendor suffix (libOpenGL) */
};
static struct fast_path glx_path, egl_path;

/* Whether a name ends in a vendor suffix (glBindBufferARB, glFooEXT,
   glTagSampleBufferSGIX): two capitals at least, which no core name ends in
   (glTexImage3D ends in one). glvnd's libOpenGL exports core names only
   (libGL exports extensions too), and a failed dlsym costs more than a found
   one (about 0.7 us: glibc formats an error), so in libOpenGL's scope such
   names go to the getter at once. It only picks the order: the getter
   answers either way. */
static int has_vendor_suffix(const char *name) {
  size_t n = strlen(name);
  return n >= 2 && name[n - 1] >= 'A' && name[n - 1] <= 'Z' && name[n - 2] >= 'A' && name[n - 2] <= 'Z';
}

static void *fast_lookup(const struct fast_path *path, const char *name) {
  void *p = path->core_only && has_vendor_suffix(name) ? NULL : dlsym(path->scope, name);
  return p ? p : path->getter(name);
}
static void *glx_fast_getproc(const char *name) { return fast_lookup(&glx_path, name); }
static void *egl_fast_getproc(const char *name) { return fast_lookup(&egl_path, name); }

static int same_object(void *a, void *b) {
  Dl_info ia, ib;
  return a && b && dladdr(a, &ia) && dladdr(b, &ib) && ia.dli_fbase == ib.dli_fbase;
}

static int exports_gl_and_glx(void *scope) {
  return same_object(dlsym(scope, "glXGetProcAddressARB"), dlsym(scope, "glGetString"));
}

/* GLX: when the application links libGL, its GLX entry and its GL entry points
   come from one object. */
static glew_getproc_fn glx_getproc(glew_getproc_fn getter) {
  glx_path.getter = getter;
  glx_path.scope = RTLD_DEFAULT;
  if (exports_gl_and_glx(glx_path.scope))
    return glx_fast_getproc;
  /* The application dlopen'ed libGL privately. No tracer interposes the
     getter and GL together (it would have passed the test above), so asking
     libGL itself bypasses nobody. */
  void *libgl = dlopen("libGL.so.1", RTLD_LAZY | RTLD_NOLOAD);
  if (libgl && exports_gl_and_glx(libgl)) {
    glx_path.scope = libgl; /* stays loaded: the application holds it */
    dlclose(libgl);
    return glx_fast_getproc;
  }
  if (libgl)
    dlclose(libgl);
  return getter;
}

/* Whether p lies in a mapped object whose file name starts with `lib`. */
static int in_library(void *p, const char *lib) {
  Dl_info info;
  if (!p || !dladdr(p, &info) || !info.dli_fname)
    return 0;
  const char *slash = strrchr(info.dli_fname, '/');
  return strncmp(slash ? slash + 1 : info.dli_fname, lib, strlen(lib)) == 0;
}

/* EGL. A tracer that exports both eglGetProcAddress and the GL functions
   (as apitrace's and spyglass's do) comes first: its GL wrappers. Else, when
   the getter's GL functions are glvnd's dispatch stubs (libGLdispatch),
   libOpenGL.so.0, glvnd's vendor-neutral GL library, exports stubs of the
   same current-context table. Any other EGL (a bundled ANGLE, a non-glvnd
   Mesa) keeps its getter alone. libOpenGL is opened once and kept, since the
   pointers taken from it must stay valid. */
static glew_getproc_fn egl_getproc(glew_getproc_fn getter) {
  egl_path.getter = getter;
  egl_path.scope = RTLD_DEFAULT;
  egl_path.core_only = 0;
  if (same_object(dlsym(RTLD_DEFAULT, "eglGetProcAddress"), dlsym(RTLD_DEFAULT, "glGetString")))
    return egl_fast_getproc;
  static void *libopengl;
  static int tried;
  if (!tried) {
    tried = 1;
    if (in_library(getter("glGetString"), "libGLdispatch.so"))
      libopengl = dlopen("libOpenGL.so.0", RTLD_LAZY | RTLD_LOCAL);
  }
  if (!libopengl)
    return getter;
  egl_path.scope = libopengl;
  egl_path.core_only = 1;
  return egl_fast_getproc;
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
    out->getproc = order[i].kind == GLEW_PLATFORM_GLX   ? glx_getproc(getproc)
                   : order[i].kind == GLEW_PLATFORM_EGL ? egl_getproc(getproc)
                                                        : getproc;
    return 1;
  }
  out->kind = GLEW_PLATFORM_NONE;
  out->getproc = NULL;
  return 0;
}

static struct glew_platform current_platform;

const struct glew_platform *glew_current_platform(void) { return &current_platform; }

void glew_set_current_platform(const struct glew_platform *p) { current_platform = *p; }
