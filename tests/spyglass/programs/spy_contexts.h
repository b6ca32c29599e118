/*
 * spy_contexts.h: a compatibility 2.1 or core 4.5 context, current on the calling thread, on
 * OSMesa (into `pixels`), an EGL surfaceless display's pbuffer or a GLX pbuffer on $DISPLAY,
 * each SIZE x SIZE. Every call is recorded (spy_record.h). The including program defines
 * SIZE, SPY_WITH_OSMESA, and links libOSMesa first (its gl* exports reach all three).
 */
#ifndef SPY_CONTEXTS_H
#define SPY_CONTEXTS_H

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/glxext.h>

/* What a frame's end calls for each platform: glFinish, eglSwapBuffers, glXSwapBuffers. */
static struct {
  EGLDisplay egl_display;
  EGLSurface egl_surface;
  Display *x_display;
  GLXPbuffer glx_pbuffer;
} spy_surface;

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
  spy_surface.egl_display = dpy;
  spy_surface.egl_surface = surface;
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
  spy_surface.x_display = display;
  spy_surface.glx_pbuffer = pbuffer;
}

/* "osmesa", "egl" or "glx". */
static void spy_make_context(const char *platform, int core) {
  if (strcmp(platform, "egl") == 0)
    egl_context(core);
  else if (strcmp(platform, "glx") == 0)
    glx_context(core);
  else if (strcmp(platform, "osmesa") == 0)
    osmesa_context(core);
  else
    spy_die("unknown platform '%s' (osmesa, egl or glx)", platform);
}

#endif
