/* Questions an application asks after glewInit: flags by name, strings. */
#include <string.h>

#include "glew_internal.h"

/* All names in a space-separated list must be supported versions or extensions. */
static GLboolean all_supported(const char *list, int api) {
  if (!list)
    return GL_FALSE;
  GLboolean ok = GL_TRUE;
  const char *p = list;
  while (*p) {
    while (*p == ' ' || *p == '\t' || *p == '\n')
      ++p;
    const char *start = p;
    while (*p && *p != ' ' && *p != '\t' && *p != '\n')
      ++p;
    if (p == start)
      break;
    const struct glew_unit *u = glew_find_unit(start, (size_t)(p - start));
    if (!u || (api >= 0 && u->api != api) || !*u->flag)
      ok = GL_FALSE;
  }
  return ok;
}

/* As in GLEW, glewGetExtension answers what the driver's extension string
   says, entry points aside (the flag and glewIsSupported say whether the
   extension is usable); a version is never in the string. */
static GLboolean one_reported(const char *name, int api) {
  const struct glew_unit *u = name ? glew_find_unit(name, strlen(name)) : NULL;
  const unsigned char *reported = glew_reported_units();
  return u && u->api == api && reported && reported[u - glew_units] ? GL_TRUE : GL_FALSE;
}

/* glewIsSupported takes names of any API, so one call can ask for GL and GLX. */
GLboolean GLEWAPIENTRY glewIsSupported(const char *name) { return all_supported(name, -1); }
GLboolean GLEWAPIENTRY glxewIsSupported(const char *name) { return all_supported(name, GLEW_API_GLX); }
GLboolean GLEWAPIENTRY eglewIsSupported(const char *name) { return all_supported(name, GLEW_API_EGL); }

GLboolean GLEWAPIENTRY glewGetExtension(const char *name) { return one_reported(name, GLEW_API_GL); }
GLboolean GLEWAPIENTRY glxewGetExtension(const char *name) { return one_reported(name, GLEW_API_GLX); }
GLboolean GLEWAPIENTRY eglewGetExtension(const char *name) { return one_reported(name, GLEW_API_EGL); }

const GLubyte *GLEWAPIENTRY glewGetErrorString(GLenum error) {
  static const char *const messages[] = {
      [GLEW_NO_ERROR] = "No error",
      [GLEW_ERROR_NO_GL_VERSION] = "Missing GL version",
      [GLEW_ERROR_GL_VERSION_10_ONLY] = "GL 1.1 and up are not supported",
      [GLEW_ERROR_GLX_VERSION_11_ONLY] = "GLX 1.2 and up are not supported",
      [GLEW_ERROR_NO_GLX_DISPLAY] = "No GLX display",
      [GLEW_ERROR_NO_CONTEXT] = "No current GLX, EGL or OSMesa context",
      [GLEW_ERROR_NO_EGL_DISPLAY] = "No EGL display",
  };
  if (error < sizeof messages / sizeof messages[0] && messages[error])
    return (const GLubyte *)messages[error];
  return (const GLubyte *)"Unknown error";
}

const GLubyte *GLEWAPIENTRY glewGetString(GLenum name) {
  static const char *const strings[] = {NULL, "2.2.0", "2", "2", "0"};
  return (const GLubyte *)(name < sizeof strings / sizeof strings[0] ? strings[name] : NULL);
}

int GLEWAPIENTRY glewGetPlatform(void) { return glew_current_platform()->kind; }

void *GLEWAPIENTRY glewGetProcAddress(const char *name) {
  const struct glew_platform *p = glew_current_platform();
  struct glew_platform found;
  if (!p->getproc) {
    if (!glew_platform_detect(&found))
      return NULL;
    p = &found;
  }
  return name ? p->getproc(name) : NULL;
}
