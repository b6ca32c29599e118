/*
 * The loader oracle's probe: it asks a live context what it supports, and
 * then asks libGLEW what it concluded, without including any generated header.
 *
 *   context_probe PLATFORM PROFILE MAJOR MINOR context < requests
 *   context_probe PLATFORM PROFILE MAJOR MINOR glew EXPERIMENTAL LIBGLEW < requests
 *
 * PLATFORM: glx|egl|osmesa; PROFILE: compat|core; MAJOR MINOR: 0 0 for the
 * platform's default context; EXPERIMENTAL: 0|1 (glewExperimental).
 * The two modes run in separate processes: what the getter answers can depend
 * on what it was asked before (Mesa's dynamic stubs run out), so the context
 * is asked with no loader in the process, and the loader with no probe.
 *
 * context: first what the context reports, "<api>_version M m", "gl_profile
 * core|compat" and "<api>_extension NAME" for GL and the platform's window
 * system API (GLX, or EGL with its client extensions); then per request line
 *   exported NAME -> "exported NAME 0|1": a platform library exports it
 *   getter NAME   -> "getter NAME 0|1": the platform's getter returns non-NULL
 * glew: "glew_init STATUS", then per request line
 *   unit NAME     -> "unit NAME DEFINED FLAG SUPPORTED": libGLEW defines the
 *                    flag variable, its value, gl(x|egl)ewIsSupported(NAME)
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <EGL/egl.h>
#include <GL/gl.h>
#include <GL/glx.h>

#include "glcontext.h"

#ifndef GL_NUM_EXTENSIONS
#define GL_NUM_EXTENSIONS 0x821D
#endif
#ifndef GL_CONTEXT_PROFILE_MASK
#define GL_CONTEXT_PROFILE_MASK 0x9126
#define GL_CONTEXT_CORE_PROFILE_BIT 0x00000001
#endif

typedef void *(*getter_fn)(const char *);

struct platform_libs {
  const char *getter;
  const char *libraries[4]; /* where exported entry points live */
};

static const struct platform_libs *libs_of(glctx_platform p) {
  static const struct platform_libs osmesa = {"OSMesaGetProcAddress", {"libOSMesa.so.8", NULL}};
  static const struct platform_libs egl = {"eglGetProcAddress",
                                           {"libEGL.so.1", "libOpenGL.so.0", "libGL.so.1", NULL}};
  static const struct platform_libs glx = {"glXGetProcAddressARB", {"libGL.so.1", "libGLX.so.0", NULL}};
  return p == GLCTX_PLATFORM_OSMESA ? &osmesa : p == GLCTX_PLATFORM_EGL ? &egl : &glx;
}

/* A symbol of one of the platform's libraries that the context already loaded. */
static void *platform_export(glctx_platform p, const char *name) {
  for (const char *const *lib = libs_of(p)->libraries; *lib; ++lib) {
    void *handle = dlopen(*lib, RTLD_LAZY | RTLD_NOLOAD);
    if (!handle)
      continue;
    void *sym = dlsym(handle, name);
    dlclose(handle);
    if (sym)
      return sym;
  }
  return NULL;
}

static void die(const char *what) {
  fprintf(stderr, "context_probe: error: %s\n", what);
  exit(2);
}

static void print_list(const char *prefix, const char *list) {
  char *copy = strdup(list ? list : "");
  for (char *save = NULL, *word = strtok_r(copy, " ", &save); word; word = strtok_r(NULL, " ", &save))
    printf("%s %s\n", prefix, word);
  free(copy);
}

static void report_gl(getter_fn get) {
  typedef const GLubyte *(*get_string_fn)(GLenum);
  typedef const GLubyte *(*get_stringi_fn)(GLenum, GLuint);
  typedef void (*get_integerv_fn)(GLenum, GLint *);
  get_string_fn get_string = (get_string_fn)get("glGetString");
  get_stringi_fn get_stringi = (get_stringi_fn)get("glGetStringi");
  get_integerv_fn get_integerv = (get_integerv_fn)get("glGetIntegerv");
  if (!get_string || !get_integerv)
    die("the getter has no glGetString or glGetIntegerv");
  const char *version = (const char *)get_string(GL_VERSION);
  int major = 0, minor = 0;
  if (!version || sscanf(version, "%d.%d", &major, &minor) != 2)
    die("no GL version");
  printf("gl_version %d %d\n", major, minor);
  GLint mask = 0;
  if (major > 3 || (major == 3 && minor >= 2))
    get_integerv(GL_CONTEXT_PROFILE_MASK, &mask);
  printf("gl_profile %s\n", (mask & GL_CONTEXT_CORE_PROFILE_BIT) ? "core" : "compat");
  if (major >= 3 && get_stringi) {
    GLint count = 0;
    get_integerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i)
      printf("gl_extension %s\n", (const char *)get_stringi(GL_EXTENSIONS, (GLuint)i));
  } else {
    print_list("gl_extension", (const char *)get_string(GL_EXTENSIONS));
  }
}

static void report_glx(void) {
  typedef Display *(*current_display_fn)(void);
  typedef Bool (*query_version_fn)(Display *, int *, int *);
  typedef const char *(*query_extensions_fn)(Display *, int);
  current_display_fn current = (current_display_fn)platform_export(GLCTX_PLATFORM_GLX, "glXGetCurrentDisplay");
  query_version_fn version = (query_version_fn)platform_export(GLCTX_PLATFORM_GLX, "glXQueryVersion");
  query_extensions_fn extensions =
      (query_extensions_fn)platform_export(GLCTX_PLATFORM_GLX, "glXQueryExtensionsString");
  Display *display = current ? current() : NULL;
  int major = 0, minor = 0;
  if (!display || !version || !extensions || !version(display, &major, &minor))
    die("no GLX display");
  printf("glx_version %d %d\n", major, minor);
  print_list("glx_extension", extensions(display, DefaultScreen(display)));
}

static void report_egl(void) {
  typedef EGLDisplay (*current_display_fn)(void);
  typedef const char *(*query_string_fn)(EGLDisplay, EGLint);
  current_display_fn current = (current_display_fn)platform_export(GLCTX_PLATFORM_EGL, "eglGetCurrentDisplay");
  query_string_fn query = (query_string_fn)platform_export(GLCTX_PLATFORM_EGL, "eglQueryString");
  EGLDisplay display = current ? current() : EGL_NO_DISPLAY;
  int major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !query || sscanf(query(display, EGL_VERSION), "%d.%d", &major, &minor) != 2)
    die("no EGL display");
  printf("egl_version %d %d\n", major, minor);
  print_list("egl_extension", query(EGL_NO_DISPLAY, EGL_EXTENSIONS)); /* client extensions */
  print_list("egl_extension", query(display, EGL_EXTENSIONS));
}

/* libGLEW's flag variable for a unit: __GLEW_x, __GLXEW_x, __EGLEW_x. */
static void answer_unit(void *glew, const char *name) {
  static const struct {
    const char *unit_prefix, *var_prefix, *is_supported;
  } apis[] = {{"GL_", "__GLEW_", "glewIsSupported"},
              {"GLX_", "__GLXEW_", "glxewIsSupported"},
              {"EGL_", "__EGLEW_", "eglewIsSupported"}};
  for (size_t i = 0; i < sizeof apis / sizeof apis[0]; ++i) {
    size_t n = strlen(apis[i].unit_prefix);
    if (strncmp(name, apis[i].unit_prefix, n) != 0)
      continue;
    char var[256];
    snprintf(var, sizeof var, "%s%s", apis[i].var_prefix, name + n);
    const GLboolean *flag = (const GLboolean *)dlsym(glew, var);
    GLboolean (*is_supported)(const char *) = (GLboolean(*)(const char *))dlsym(glew, apis[i].is_supported);
    if (!is_supported)
      die("libGLEW has no *ewIsSupported");
    printf("unit %s %d %d %d\n", name, flag != NULL, flag ? *flag != 0 : 0, is_supported(name) != 0);
    return;
  }
  printf("unit %s 0 0 0\n", name);
}

static void ask_context(glctx_platform platform, getter_fn get) {
  report_gl(get);
  if (platform == GLCTX_PLATFORM_GLX)
    report_glx();
  if (platform == GLCTX_PLATFORM_EGL)
    report_egl();
  char line[512], name[256];
  while (fgets(line, sizeof line, stdin)) {
    if (sscanf(line, "exported %255s", name) == 1)
      printf("exported %s %d\n", name, platform_export(platform, name) != NULL);
    else if (sscanf(line, "getter %255s", name) == 1)
      printf("getter %s %d\n", name, get(name) != NULL);
  }
}

static void ask_glew(const char *path, int experimental) {
  void *glew = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  if (!glew)
    die(dlerror());
  GLboolean *glew_experimental = (GLboolean *)dlsym(glew, "glewExperimental");
  GLenum (*glew_init)(void) = (GLenum(*)(void))dlsym(glew, "glewInit");
  if (!glew_experimental || !glew_init)
    die("libGLEW has no glewExperimental or glewInit");
  *glew_experimental = experimental ? GL_TRUE : GL_FALSE;
  printf("glew_init %u\n", glew_init());
  char line[512], name[256];
  while (fgets(line, sizeof line, stdin))
    if (sscanf(line, "unit %255s", name) == 1)
      answer_unit(glew, name);
}

int main(int argc, char **argv) {
  int glew_mode = argc == 8 && strcmp(argv[5], "glew") == 0;
  if (!glew_mode && !(argc == 6 && strcmp(argv[5], "context") == 0))
    die("usage: context_probe glx|egl|osmesa compat|core MAJOR MINOR context|glew EXPERIMENTAL LIBGLEW");
  glctx_options options;
  glctx_default_options(&options);
  if (glctx_parse_platform(argv[1], &options.platform) != 0)
    die("unknown platform");
  options.profile = strcmp(argv[2], "core") == 0 ? GLCTX_PROFILE_CORE : GLCTX_PROFILE_COMPAT;
  options.major = atoi(argv[3]);
  options.minor = atoi(argv[4]);

  char why[512];
  glctx *context = glctx_create(&options, why, sizeof why);
  if (!context)
    die(why);
  if (glew_mode) {
    ask_glew(argv[7], atoi(argv[6]));
  } else {
    getter_fn get = (getter_fn)platform_export(options.platform, libs_of(options.platform)->getter);
    if (!get)
      die("no getter");
    ask_context(options.platform, get);
  }
  fflush(stdout);
  glctx_destroy(context);
  return 0;
}
