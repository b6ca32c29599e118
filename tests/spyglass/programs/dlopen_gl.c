/*
 * dlopen_gl osmesa|egl|glx: loads GL the way GLFW, glad2's loader, SDL2 and
 * Python's ctypes do. Nothing GL is linked: each library is dlopen'ed
 * (RTLD_LOCAL, so no symbol reaches the global scope) and every entry point
 * comes from dlsym or dlvsym on its handle, or from the getter found there.
 * The library is opened a second time by its full path, and closed twice at
 * the end. glx needs $DISPLAY; it draws three frames with glXSwapBuffers.
 * Every call is RECORDED (spy_record.h).
 */
#define _GNU_SOURCE
#include "spy_common.h"

#include <dlfcn.h>
#include <link.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/osmesa.h>
#include <X11/Xlib.h>

typedef void *(*getter_fn)(const char *);

static void *open_library(const char *name) {
  void *handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    spy_die("dlopen %s: %s", name, dlerror());
  /* The same library again, by the path it was found at. */
  struct link_map *map = NULL;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !dlopen(map->l_name, RTLD_NOW | RTLD_LOCAL))
    spy_die("dlopen %s a second time failed", name);
  return handle;
}

static void close_library(void *handle) {
  if (dlclose(handle) != 0 || dlclose(handle) != 0)
    spy_die("dlclose: %s", dlerror());
}

static void *symbol(void *handle, const char *name) {
  void *p = dlsym(handle, name);
  if (!p)
    spy_die("dlsym %s: %s", name, dlerror());
  return p;
}

/* The GL calls every platform makes: through dlsym on the handle that
   exports GL, and through the platform's getter. The libraries' symbols carry
   no version, so dlvsym finds none (with or without a tracer), and glFinish
   comes from dlsym after all. */
static void draw(void *gl_handle, const char *soname, getter_fn get, const char *getter, int frame,
                 int has_framebuffer) {
  void (*clear_color)(GLfloat, GLfloat, GLfloat, GLfloat) =
      (void (*)(GLfloat, GLfloat, GLfloat, GLfloat))symbol(gl_handle, "glClearColor");
  void (*clear)(GLbitfield) = (void (*)(GLbitfield))RECORDED_AS(getter, get, "s", "glClear");
  void (*finish)(void) = (void (*)(void))dlvsym(gl_handle, "glFinish", soname);
  if (finish)
    spy_die("dlvsym found a versioned glFinish in %s", soname);
  finish = (void (*)(void))symbol(gl_handle, "glFinish");
  RECORDED_AS("glClearColor", clear_color, "ffff", (float)frame / 4.0f, 0.5f, 0.25f, 1.0f);
  if (has_framebuffer) /* a surfaceless EGL context has none to clear */
    RECORDED_AS("glClear", clear, "u", GL_COLOR_BUFFER_BIT);
  RECORDED0_AS("glFinish", finish);
}

static void run_osmesa(void) {
  void *lib = open_library("libOSMesa.so.8");
  OSMesaContext (*create)(GLenum, GLint, GLint, GLint, OSMesaContext) =
      (OSMesaContext(*)(GLenum, GLint, GLint, GLint, OSMesaContext))symbol(lib, "OSMesaCreateContextExt");
  GLboolean (*make_current)(OSMesaContext, void *, GLenum, GLsizei, GLsizei) =
      (GLboolean(*)(OSMesaContext, void *, GLenum, GLsizei, GLsizei))symbol(lib, "OSMesaMakeCurrent");
  getter_fn get = (getter_fn)symbol(lib, "OSMesaGetProcAddress");
  void (*destroy)(OSMesaContext) = (void (*)(OSMesaContext))symbol(lib, "OSMesaDestroyContext");
  static unsigned char pixels[16 * 16 * 4];
  OSMesaContext ctx = RECORDED_AS("OSMesaCreateContextExt", create, "uiiip", OSMESA_RGBA, 16, 0, 0, NULL);
  if (!ctx || !RECORDED_AS("OSMesaMakeCurrent", make_current, "ppuii", ctx, pixels, GL_UNSIGNED_BYTE, 16, 16))
    spy_die("no OSMesa context");
  draw(lib, "libOSMesa.so.8", get, "OSMesaGetProcAddress", 0, 1);
  RECORDED_AS("OSMesaDestroyContext", destroy, "p", ctx);
  close_library(lib);
}

static void run_egl(void) {
  void *lib = open_library("libEGL.so.1");
  void *gl = open_library("libOpenGL.so.0");
  getter_fn get = (getter_fn)symbol(lib, "eglGetProcAddress");
  EGLDisplay (*get_display)(EGLenum, void *, const EGLAttrib *) =
      (EGLDisplay(*)(EGLenum, void *, const EGLAttrib *))symbol(lib, "eglGetPlatformDisplay");
  EGLBoolean (*initialize)(EGLDisplay, EGLint *, EGLint *) =
      (EGLBoolean(*)(EGLDisplay, EGLint *, EGLint *))symbol(lib, "eglInitialize");
  EGLBoolean (*bind_api)(EGLenum) = (EGLBoolean(*)(EGLenum))symbol(lib, "eglBindAPI");
  EGLContext (*create)(EGLDisplay, EGLConfig, EGLContext, const EGLint *) =
      (EGLContext(*)(EGLDisplay, EGLConfig, EGLContext, const EGLint *))symbol(lib, "eglCreateContext");
  EGLBoolean (*make_current)(EGLDisplay, EGLSurface, EGLSurface, EGLContext) =
      (EGLBoolean(*)(EGLDisplay, EGLSurface, EGLSurface, EGLContext))RECORDED_AS(
          "eglGetProcAddress", get, "s", "eglMakeCurrent");
  EGLBoolean (*terminate)(EGLDisplay) = (EGLBoolean(*)(EGLDisplay))symbol(lib, "eglTerminate");
  EGLDisplay dpy = RECORDED_AS("eglGetPlatformDisplay", get_display, "upp", EGL_PLATFORM_SURFACELESS_MESA,
                               EGL_DEFAULT_DISPLAY, NULL);
  EGLint major, minor;
  if (!RECORDED_AS("eglInitialize", initialize, "ppp", dpy, &major, &minor) ||
      !RECORDED_AS("eglBindAPI", bind_api, "u", EGL_OPENGL_API))
    spy_die("no surfaceless EGL display");
  EGLContext ctx = RECORDED_AS("eglCreateContext", create, "pppp", dpy, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, NULL);
  if (ctx == EGL_NO_CONTEXT ||
      !RECORDED_AS("eglMakeCurrent", make_current, "pppp", dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx))
    spy_die("no EGL context");
  draw(gl, "libOpenGL.so.0", get, "eglGetProcAddress", 0, 0);
  RECORDED_AS("eglMakeCurrent", make_current, "pppp", dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  RECORDED_AS("eglTerminate", terminate, "p", dpy);
  close_library(gl);
  close_library(lib);
}

static void run_glx(void) {
  Display *x = XOpenDisplay(NULL);
  if (!x)
    spy_die("cannot open the X display");
  void *lib = open_library("libGL.so.1");
  getter_fn get = (getter_fn)symbol(lib, "glXGetProcAddressARB");
  XVisualInfo *(*choose)(Display *, int, int *) = (XVisualInfo * (*)(Display *, int, int *)) symbol(lib, "glXChooseVisual");
  GLXContext (*create)(Display *, XVisualInfo *, GLXContext, Bool) =
      (GLXContext(*)(Display *, XVisualInfo *, GLXContext, Bool))symbol(lib, "glXCreateContext");
  Bool (*make_current)(Display *, GLXDrawable, GLXContext) =
      (Bool(*)(Display *, GLXDrawable, GLXContext))symbol(lib, "glXMakeCurrent");
  void (*swap)(Display *, GLXDrawable) =
      (void (*)(Display *, GLXDrawable))RECORDED_AS("glXGetProcAddressARB", get, "s", "glXSwapBuffers");
  void (*destroy)(Display *, GLXContext) = (void (*)(Display *, GLXContext))symbol(lib, "glXDestroyContext");
  int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, None};
  XVisualInfo *vi = RECORDED_AS("glXChooseVisual", choose, "pip", x, DefaultScreen(x), attribs);
  if (!vi)
    spy_die("no double-buffered RGBA visual");
  Window root = RootWindow(x, vi->screen);
  XSetWindowAttributes swa = {.colormap = XCreateColormap(x, root, vi->visual, AllocNone)};
  Window win = XCreateWindow(x, root, 0, 0, 32, 32, 0, vi->depth, InputOutput, vi->visual, CWColormap, &swa);
  GLXContext ctx = RECORDED_AS("glXCreateContext", create, "pppi", x, vi, NULL, True);
  if (!ctx || !RECORDED_AS("glXMakeCurrent", make_current, "pup", x, (unsigned)win, ctx))
    spy_die("no GLX context");
  for (int frame = 0; frame < 3; ++frame) {
    draw(lib, "libGL.so.1", get, "glXGetProcAddressARB", frame, 1);
    RECORDED_AS("glXSwapBuffers", swap, "pu", x, (unsigned)win);
  }
  RECORDED_AS("glXMakeCurrent", make_current, "pup", x, 0u, NULL);
  RECORDED_AS("glXDestroyContext", destroy, "pp", x, ctx);
  XDestroyWindow(x, win);
  XFree(vi);
  /* libGL hooks the display's closing: close it while libGL is still there. */
  XCloseDisplay(x);
  close_library(lib);
}

int main(int argc, char **argv) {
  spy_set_progname(argv[0]);
  if (argc != 2)
    spy_die("usage: %s osmesa|egl|glx", spy_progname);
  if (strcmp(argv[1], "osmesa") == 0)
    run_osmesa();
  else if (strcmp(argv[1], "egl") == 0)
    run_egl();
  else if (strcmp(argv[1], "glx") == 0)
    run_glx();
  else
    spy_die("unknown platform '%s'", argv[1]);
  printf("done\n");
  return 0;
}
