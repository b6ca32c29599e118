/*
 * egl_surfaceless: desktop GL through EGL on Mesa's surfaceless platform (no
 * X server, no GPU): a 32x32 pbuffer, two frames of clear and eglSwapBuffers,
 * and one GL function called through an eglGetProcAddress pointer. Every
 * EGL and GL call is recorded (spy_record.h).
 */
#include "spy_common.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>

static const char *egl_error(void) {
  static char text[16];
  snprintf(text, sizeof text, "0x%04x", (unsigned)RECORDED0(eglGetError));
  return text;
}

/* EGL 1.5 clients export eglGetPlatformDisplay; older ones may only offer
 * EGL_EXT_platform_base's EXT entry point. */
static EGLDisplay surfaceless_display(void) {
  const char *client_ext = RECORDED(eglQueryString, "pi", EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!client_ext || !strstr(client_ext, "EGL_MESA_platform_surfaceless"))
    spy_die("EGL client lacks EGL_MESA_platform_surfaceless");
  const char *version = RECORDED(eglQueryString, "pi", EGL_NO_DISPLAY, EGL_VERSION);
  int major = 0, minor = 0;
  if (version && sscanf(version, "%d.%d", &major, &minor) == 2 &&
      (major > 1 || (major == 1 && minor >= 5)))
    return RECORDED(eglGetPlatformDisplay, "upp", EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_display_ext =
    (PFNEGLGETPLATFORMDISPLAYEXTPROC)RECORDED(eglGetProcAddress, "s", "eglGetPlatformDisplayEXT");
  if (!get_display_ext)
    spy_die("neither eglGetPlatformDisplay nor eglGetPlatformDisplayEXT is available");
  return RECORDED_AS("eglGetPlatformDisplayEXT", get_display_ext, "upp", EGL_PLATFORM_SURFACELESS_MESA,
                     EGL_DEFAULT_DISPLAY, NULL);
}

int main(int argc, char **argv) {
  (void)argc;
  spy_set_progname(argv[0]);
  EGLDisplay dpy = surfaceless_display();
  EGLint major = 0, minor = 0;
  if (dpy == EGL_NO_DISPLAY || !RECORDED(eglInitialize, "ppp", dpy, &major, &minor))
    spy_die("cannot initialize the surfaceless EGL display (EGL error %s)", egl_error());
  if (!RECORDED(eglBindAPI, "u", EGL_OPENGL_API))
    spy_die("eglBindAPI(EGL_OPENGL_API) failed (EGL error %s)", egl_error());

  static const EGLint config_attribs[] = {
    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
    EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
    EGL_NONE
  };
  EGLConfig config;
  EGLint count = 0;
  if (!RECORDED(eglChooseConfig, "pppip", dpy, config_attribs, &config, 1, &count) || count < 1)
    spy_die("no pbuffer config renderable with desktop OpenGL");
  static const EGLint pbuffer_attribs[] = { EGL_WIDTH, 32, EGL_HEIGHT, 32, EGL_NONE };
  EGLSurface surface = RECORDED(eglCreatePbufferSurface, "ppp", dpy, config, pbuffer_attribs);
  if (surface == EGL_NO_SURFACE)
    spy_die("eglCreatePbufferSurface failed (EGL error %s)", egl_error());
  EGLContext ctx = RECORDED(eglCreateContext, "pppp", dpy, config, EGL_NO_CONTEXT, NULL);
  if (ctx == EGL_NO_CONTEXT)
    spy_die("eglCreateContext failed (EGL error %s)", egl_error());
  if (!RECORDED(eglMakeCurrent, "pppp", dpy, surface, surface, ctx))
    spy_die("eglMakeCurrent failed (EGL error %s)", egl_error());

  PFNGLGENBUFFERSPROC gen_buffers = (PFNGLGENBUFFERSPROC)RECORDED(eglGetProcAddress, "s", "glGenBuffers");
  if (!gen_buffers)
    spy_die("eglGetProcAddress(\"glGenBuffers\") returned NULL");
  GLuint buffer = 0;
  RECORDED_AS("glGenBuffers", gen_buffers, "ip", 1, &buffer);
  printf("glGenBuffers: %u\n", buffer);

  int swapped = 0;
  for (int frame = 0; frame < 2; frame++) {
    RECORDED(glClearColor, "ffff", (float)frame / 10.0f, 0.0f, 0.0f, 1.0f);
    RECORDED(glClear, "u", GL_COLOR_BUFFER_BIT);
    swapped += RECORDED(eglSwapBuffers, "pp", dpy, surface) == EGL_TRUE;
  }
  GLenum err = RECORDED0(glGetError);
  printf("frames=2 swapped=%d glGetError=0x%04x\n", swapped, (unsigned)err);

  RECORDED(eglMakeCurrent, "pppp", dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  RECORDED(eglDestroyContext, "pp", dpy, ctx);
  RECORDED(eglDestroySurface, "pp", dpy, surface);
  RECORDED(eglTerminate, "p", dpy);
  RECORDED0(eglReleaseThread);
  if (err != GL_NO_ERROR)
    spy_die("glGetError after the frames: 0x%04x", (unsigned)err);
  return 0;
}
