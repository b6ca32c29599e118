/*
 * state_scene [osmesa|egl|glx] [compat|core]: sets GL state to known values on an OSMesa
 * context, an EGL surfaceless one or a GLX pbuffer's on $DISPLAY, leaves an error for
 * itself to read, changes one state
 * (the viewport) and draws. The state a --dump-state-at stop reports is checked against
 * these calls' own arguments, the call numbers against the program's record (SPY_RECORD),
 * and what the program reads back (the error, a pixel) against a run without the tracer.
 *
 *   glViewport(1, 2, 30, 40), blending with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA,
 *   clear colour (0.25, 0.5, 0.75, 1), glEnable(0xBAD) (GL_INVALID_ENUM, left pending),
 *   glViewport(5, 6, 50, 60), glClear, then glGetError and one pixel, printed.
 *
 * Linked against libOSMesa first: its gl* exports reach EGL's and GLX's contexts too
 * (Mesa's shared dispatch), so one program serves all three platforms.
 */
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/glxext.h>

#define SIZE 64

static void osmesa_context(int core) {
  static unsigned char pixels[SIZE * SIZE * 4];
  const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
    OSMESA_PROFILE, core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION, core ? 4 : 2, OSMESA_CONTEXT_MINOR_VERSION, core ? 5 : 1,
    0
  };
  OSMesaContext ctx = RECORDED(OSMesaCreateContextAttribs, "pp", attribs, NULL);
  if (!ctx)
    spy_die("cannot create a %s OSMesa context", core ? "core 4.5" : "compatibility 2.1");
  if (!RECORDED(OSMesaMakeCurrent, "ppuii", ctx, pixels, GL_UNSIGNED_BYTE, SIZE, SIZE))
    spy_die("OSMesaMakeCurrent failed");
}

static void egl_context(int core) {
  EGLDisplay dpy = RECORDED(eglGetPlatformDisplay, "upp", EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (dpy == EGL_NO_DISPLAY || !RECORDED(eglInitialize, "ppp", dpy, NULL, NULL))
    spy_die("cannot initialize the surfaceless EGL display");
  if (!RECORDED(eglBindAPI, "u", EGL_OPENGL_API))
    spy_die("eglBindAPI(EGL_OPENGL_API) failed");
  static const EGLint config_attribs[] = {
    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
    EGL_NONE
  };
  EGLConfig config;
  EGLint count = 0;
  if (!RECORDED(eglChooseConfig, "pppip", dpy, config_attribs, &config, 1, &count) || count < 1)
    spy_die("no pbuffer config renderable with desktop OpenGL");
  static const EGLint pbuffer_attribs[] = { EGL_WIDTH, SIZE, EGL_HEIGHT, SIZE, EGL_NONE };
  EGLSurface surface = RECORDED(eglCreatePbufferSurface, "ppp", dpy, config, pbuffer_attribs);
  const EGLint context_attribs[] = {
    EGL_CONTEXT_MAJOR_VERSION, core ? 4 : 2, EGL_CONTEXT_MINOR_VERSION, core ? 5 : 1,
    EGL_CONTEXT_OPENGL_PROFILE_MASK,
    core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
    EGL_NONE
  };
  EGLContext ctx = RECORDED(eglCreateContext, "pppp", dpy, config, EGL_NO_CONTEXT, context_attribs);
  if (surface == EGL_NO_SURFACE || ctx == EGL_NO_CONTEXT || !RECORDED(eglMakeCurrent, "pppp", dpy, surface, surface, ctx))
    spy_die("cannot make a %s EGL context current", core ? "core 4.5" : "compatibility 2.1");
}

static void glx_context(int core) {
  Display *display = XOpenDisplay(NULL);
  if (!display)
    spy_die("cannot open the X display");
  static const int config_attribs[] = {
    GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
    GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24, None
  };
  int count = 0;
  GLXFBConfig *configs = RECORDED(glXChooseFBConfig, "pipp", display, DefaultScreen(display), config_attribs, &count);
  if (!configs || count < 1)
    spy_die("no GLX pbuffer config");
  PFNGLXCREATECONTEXTATTRIBSARBPROC create = (PFNGLXCREATECONTEXTATTRIBSARBPROC)RECORDED(
    glXGetProcAddressARB, "s", (const GLubyte *)"glXCreateContextAttribsARB");
  const int context_attribs[] = {
    GLX_CONTEXT_MAJOR_VERSION_ARB, core ? 4 : 2, GLX_CONTEXT_MINOR_VERSION_ARB, core ? 5 : 1,
    GLX_CONTEXT_PROFILE_MASK_ARB, core ? GLX_CONTEXT_CORE_PROFILE_BIT_ARB : GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB,
    None
  };
  static const int pbuffer_attribs[] = { GLX_PBUFFER_WIDTH, SIZE, GLX_PBUFFER_HEIGHT, SIZE, None };
  GLXContext ctx = create ? RECORDED_AS("glXCreateContextAttribsARB", create, "pppip", display, configs[0], NULL,
                                        True, context_attribs) : NULL;
  GLXPbuffer pbuffer = RECORDED(glXCreatePbuffer, "ppp", display, configs[0], pbuffer_attribs);
  if (!ctx || !pbuffer || !RECORDED(glXMakeContextCurrent, "pppp", display, pbuffer, pbuffer, ctx))
    spy_die("cannot make a %s GLX context current", core ? "core 4.5" : "compatibility 2.1");
  XFree(configs);
}

int main(int argc, char **argv) {
  const int egl = argc > 1 && strcmp(argv[1], "egl") == 0;
  const int glx = argc > 1 && strcmp(argv[1], "glx") == 0;
  const int core = argc > 2 && strcmp(argv[2], "core") == 0;
  spy_set_progname(argv[0]);
  if (egl)
    egl_context(core);
  else if (glx)
    glx_context(core);
  else
    osmesa_context(core);

  RECORDED(glViewport, "iiii", 1, 2, 30, 40);
  RECORDED(glEnable, "u", GL_BLEND);
  RECORDED(glBlendFunc, "uu", GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  RECORDED(glClearColor, "ffff", 0.25f, 0.5f, 0.75f, 1.0f);
  RECORDED(glEnable, "u", 0xBAD); /* GL_INVALID_ENUM, which only the program reads */
  RECORDED(glViewport, "iiii", 5, 6, 50, 60);
  RECORDED(glClear, "u", GL_COLOR_BUFFER_BIT);
  GLenum error = RECORDED0(glGetError);
  unsigned char pixel[4] = {0, 0, 0, 0};
  RECORDED(glReadPixels, "iiiiuup", 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  printf("first error: 0x%04x\n", (unsigned)error);
  printf("pixel: %u %u %u %u\n", pixel[0], pixel[1], pixel[2], pixel[3]);
  return 0;
}
