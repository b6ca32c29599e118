/*
 * egl_surfaceless: desktop GL through EGL on Mesa's surfaceless platform (no
 * X server, no GPU): a 32x32 pbuffer, two frames of clear and eglSwapBuffers,
 * and one GL function called through an eglGetProcAddress pointer.
 */
#include "spy_common.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

static const char *egl_error(void) {
  static char text[16];
  snprintf(text, sizeof text, "0x%04x", (unsigned)eglGetError());
  return text;
}

/* EGL 1.5 clients export eglGetPlatformDisplay; older ones may only offer
 * EGL_EXT_platform_base's EXT entry point. */
static EGLDisplay surfaceless_display(void) {
  const char *client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_ext || !strstr(client_ext, "EGL_MESA_platform_surfaceless"))
    spy_die("EGL client lacks EGL_MESA_platform_surfaceless");
  const char *version = eglQueryString(EGL_NO_DISPLAY, EGL_VERSION);
  int major = 0, minor = 0;
  if (version && sscanf(version, "%d.%d", &major, &minor) == 2 &&
      (major > 1 || (major == 1 && minor >= 5)))
    return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_display_ext =
    (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  if (!get_display_ext)
    spy_die("neither eglGetPlatformDisplay nor eglGetPlatformDisplayEXT is available");
  return get_display_ext(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
}

int main(int argc, char **argv) {
  (void)argc;
  spy_set_progname(argv[0]);
  EGLDisplay dpy = surfaceless_display();
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor))
    spy_die("cannot initialize the surfaceless EGL display (EGL error %s)", egl_error());
  if (!eglBindAPI(EGL_OPENGL_API))
    spy_die("eglBindAPI(EGL_OPENGL_API) failed (EGL error %s)", egl_error());

  static const EGLint config_attribs[] = {
    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
    EGL_NONE
  };
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(dpy, config_attribs, &config, 1, &count) || count < 1)
    spy_die("no pbuffer config renderable with desktop OpenGL");
  static const EGLint pbuffer_attribs[] = { EGL_WIDTH, 32, EGL_HEIGHT, 32, EGL_NONE };
  EGLSurface surface = eglCreatePbufferSurface(dpy, config, pbuffer_attribs);
  if (surface == EGL_NO_SURFACE)
    spy_die("eglCreatePbufferSurface failed (EGL error %s)", egl_error());
  EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
  if (ctx == EGL_NO_CONTEXT)
    spy_die("eglCreateContext failed (EGL error %s)", egl_error());
  if (!eglMakeCurrent(dpy, surface, surface, ctx))
    spy_die("eglMakeCurrent failed (EGL error %s)", egl_error());

  PFNGLGENBUFFERSPROC gen_buffers = (PFNGLGENBUFFERSPROC)eglGetProcAddress("glGenBuffers");
  if (!gen_buffers)
    spy_die("eglGetProcAddress(\"glGenBuffers\") returned NULL");
  GLuint buffer = 0;
  gen_buffers(1, &buffer);
  printf("glGenBuffers: %u\n", buffer);

  int swapped = 0;
  for (int frame = 0; frame < 2; frame++) {
    glClearColor((float)frame / 10.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    swapped += eglSwapBuffers(dpy, surface) == EGL_TRUE;
  }
  GLenum err = glGetError();
  printf("frames=2 swapped=%d glGetError=0x%04x\n", swapped, (unsigned)err);

  eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(dpy, ctx);
  eglDestroySurface(dpy, surface);
  eglTerminate(dpy);
  eglReleaseThread();
  if (err != GL_NO_ERROR)
    spy_die("glGetError after the frames: 0x%04x", (unsigned)err);
  return 0;
}
