/* glewInit and its per-platform parts: what the context reports, then load. */
#include <stdio.h>
#include <stdlib.h>

#include "glew_internal.h"

GLboolean glewExperimental = GL_FALSE;

/* What the driver reported, per unit: glewGetExtension's answer, and how
   glewinfo tells "reported but an entry point is missing" from "not reported". */
static unsigned char *reported_units;

const unsigned char *glew_reported_units(void) { return reported_units; }

/* The reported marks of one API, cleared; NULL when out of memory. */
static unsigned char *begin_reports(int api) {
  if (!reported_units)
    reported_units = calloc(glew_unit_count ? glew_unit_count : 1, 1);
  if (reported_units)
    for (unsigned i = 0; i < glew_unit_count; ++i)
      if (glew_units[i].api == api)
        reported_units[i] = 0;
  return reported_units;
}

typedef const GLubyte *(GLAPIENTRY *get_string_fn)(GLenum);
typedef const GLubyte *(GLAPIENTRY *get_stringi_fn)(GLenum, GLuint);
typedef void(GLAPIENTRY *get_integerv_fn)(GLenum, GLint *);

/* "4.5 (Core Profile) Mesa 22.3.6", "OpenGL ES 3.2 Mesa", "1.5" */
static int parse_version(const char *text, int *major, int *minor) {
  if (!text)
    return 0;
  while (*text && (*text < '0' || *text > '9'))
    ++text;
  return sscanf(text, "%d.%d", major, minor) == 2;
}

GLenum GLEWAPIENTRY glewContextInit(void) {
  struct glew_platform p;
  if (!glew_platform_detect(&p))
    return GLEW_ERROR_NO_CONTEXT;
  glew_set_current_platform(&p);

  get_string_fn get_string = (get_string_fn)p.getproc("glGetString");
  get_integerv_fn get_integerv = (get_integerv_fn)p.getproc("glGetIntegerv");
  int major = 0, minor = 0;
  if (!get_string || !get_integerv || !parse_version((const char *)get_string(GL_VERSION), &major, &minor))
    return GLEW_ERROR_NO_GL_VERSION;
  if (major == 1 && minor == 0)
    return GLEW_ERROR_GL_VERSION_10_ONLY;

  int core_profile = 0;
  if (major > 3 || (major == 3 && minor >= 2)) {
    GLint mask = 0;
    get_integerv(GL_CONTEXT_PROFILE_MASK, &mask);
    core_profile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  }

  unsigned char *reported = begin_reports(GLEW_API_GL);
  if (!reported)
    return GLEW_ERROR_NO_GL_VERSION;
  get_stringi_fn get_stringi = (get_stringi_fn)p.getproc("glGetStringi");
  if (major >= 3 && get_stringi) {
    /* Core profiles have no GL_EXTENSIONS string; asking would leave an error. */
    GLint count = 0;
    get_integerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
      const char *name = (const char *)get_stringi(GL_EXTENSIONS, (GLuint)i);
      if (name)
        glew_mark_reported(reported, GLEW_API_GL, name);
    }
  } else {
    glew_mark_reported(reported, GLEW_API_GL, (const char *)get_string(GL_EXTENSIONS));
  }
  glew_load_api(GLEW_API_GL, p.getproc, reported, major, minor, core_profile);
  return GLEW_OK;
}

GLenum GLEWAPIENTRY glewInit(void) {
  GLenum status = glewContextInit();
  if (status != GLEW_OK)
    return status;
  switch (glew_current_platform()->kind) {
  case GLEW_PLATFORM_GLX:
    return glxewInit();
  case GLEW_PLATFORM_EGL: {
    typedef EGLDisplay (*current_display_fn)(void);
    current_display_fn current =
        (current_display_fn)glew_platform_symbol(GLEW_PLATFORM_EGL, "eglGetCurrentDisplay");
    return current ? eglewInit(current()) : GLEW_ERROR_NO_EGL_DISPLAY;
  }
  default:
    return GLEW_OK;
  }
}

/* ---- GLX --------------------------------------------------------------- */

GLenum GLEWAPIENTRY glxewInit(void) {
  typedef Display *(*current_display_fn)(void);
  typedef Bool (*query_version_fn)(Display *, int *, int *);
  typedef const char *(*query_extensions_fn)(Display *, int);
  current_display_fn current_display =
      (current_display_fn)glew_platform_symbol(GLEW_PLATFORM_GLX, "glXGetCurrentDisplay");
  query_version_fn query_version =
      (query_version_fn)glew_platform_symbol(GLEW_PLATFORM_GLX, "glXQueryVersion");
  query_extensions_fn query_extensions =
      (query_extensions_fn)glew_platform_symbol(GLEW_PLATFORM_GLX, "glXQueryExtensionsString");
  glew_getproc_fn getproc =
      (glew_getproc_fn)glew_platform_symbol(GLEW_PLATFORM_GLX, "glXGetProcAddressARB");
  Display *display = current_display ? current_display() : NULL;
  if (!display || !query_version || !query_extensions || !getproc)
    return GLEW_ERROR_NO_GLX_DISPLAY;

  int major = 0, minor = 0;
  if (!query_version(display, &major, &minor))
    return GLEW_ERROR_NO_GLX_DISPLAY;
  if (major == 1 && minor < 2)
    return GLEW_ERROR_GLX_VERSION_11_ONLY;

  unsigned char *reported = begin_reports(GLEW_API_GLX);
  if (!reported)
    return GLEW_ERROR_NO_GLX_DISPLAY;
  glew_mark_reported(reported, GLEW_API_GLX, query_extensions(display, DefaultScreen(display)));
  glew_load_api(GLEW_API_GLX, getproc, reported, major, minor, 0);
  return GLEW_OK;
}

/* ---- EGL --------------------------------------------------------------- */

GLenum GLEWAPIENTRY eglewInit(EGLDisplay display) {
  typedef const char *(*query_string_fn)(EGLDisplay, EGLint);
  query_string_fn query_string =
      (query_string_fn)glew_platform_symbol(GLEW_PLATFORM_EGL, "eglQueryString");
  glew_getproc_fn getproc =
      (glew_getproc_fn)glew_platform_symbol(GLEW_PLATFORM_EGL, "eglGetProcAddress");
  if (display == EGL_NO_DISPLAY || !query_string || !getproc)
    return GLEW_ERROR_NO_EGL_DISPLAY;
  int major = 0, minor = 0;
  if (!parse_version(query_string(display, EGL_VERSION), &major, &minor))
    return GLEW_ERROR_NO_EGL_DISPLAY;

  unsigned char *reported = begin_reports(GLEW_API_EGL);
  if (!reported)
    return GLEW_ERROR_NO_EGL_DISPLAY;
  /* Client extensions (platforms, devices) are reported without a display. */
  glew_mark_reported(reported, GLEW_API_EGL, query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS));
  glew_mark_reported(reported, GLEW_API_EGL, query_string(display, EGL_EXTENSIONS));
  glew_load_api(GLEW_API_EGL, getproc, reported, major, minor, 0);
  return GLEW_OK;
}
