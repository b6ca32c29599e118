/*
 * uniform_loop [CALLS] [osmesa|glx|egl]: the tracer's overhead benchmark.
 * Times CALLS glUniform1f calls on a valid location, the cheapest call that
 * still reaches the driver, and prints the mean cost per call. The call goes
 * through the exported symbol, which a preload shim interposes. The glx and
 * egl modes exist so tracers that cannot trace OSMesa (apitrace) can be
 * compared on the same loop; glx needs $DISPLAY.
 *
 * Link order matters: libOSMesa comes first, so the gl* symbols bind to its
 * exports. Those dispatch through Mesa's shared libglapi, which Mesa's GLX and
 * EGL drivers also make current, so they reach every mode's context (the
 * value read back at the end checks that); libGL's exports would be no-ops
 * under OSMesa.
 */
#define _POSIX_C_SOURCE 200809L
#define GL_GLEXT_PROTOTYPES
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <time.h>

/* What each mode must tear down, once the loop is done. */
static struct {
  OSMesaContext osmesa;
  Display *x;
  Window window;
  Colormap cmap;
  GLXContext glx;
  EGLDisplay egl;
  EGLSurface egl_surface;
  EGLContext egl_ctx;
} cur;

static void make_osmesa(void) {
  static unsigned char pixels[16 * 16 * 4];
  cur.osmesa = spy_osmesa_context(pixels, 16, 16);
  if (!cur.osmesa)
    spy_die("cannot create an OSMesa compat context");
}

static void make_glx(void) {
  cur.x = XOpenDisplay(NULL);
  if (!cur.x)
    spy_die("cannot open X display '%s' (glx mode needs $DISPLAY)", XDisplayName(NULL));
  static const int attribs[] = {
    GLX_X_RENDERABLE, True, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
    GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DOUBLEBUFFER, True, None
  };
  int count = 0;
  GLXFBConfig *configs = glXChooseFBConfig(cur.x, DefaultScreen(cur.x), attribs, &count);
  XVisualInfo *vi = configs && count > 0 ? glXGetVisualFromFBConfig(cur.x, configs[0]) : NULL;
  if (!vi)
    spy_die("no RGBA GLX framebuffer config with a visual");
  /* Never mapped: nothing is drawn, the window only makes the context
   * current. */
  Window root = RootWindow(cur.x, vi->screen);
  cur.cmap = XCreateColormap(cur.x, root, vi->visual, AllocNone);
  XSetWindowAttributes swa = { .colormap = cur.cmap, .border_pixel = 0 };
  cur.window = XCreateWindow(cur.x, root, 0, 0, 16, 16, 0, vi->depth, InputOutput,
                             vi->visual, CWColormap | CWBorderPixel, &swa);
  cur.glx = glXCreateNewContext(cur.x, configs[0], GLX_RGBA_TYPE, NULL, True);
  XFree(vi);
  XFree(configs);
  if (!cur.glx || !glXMakeContextCurrent(cur.x, cur.window, cur.window, cur.glx))
    spy_die("cannot make a GLX context current");
}

static void make_egl(void) {
  cur.egl = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (cur.egl == EGL_NO_DISPLAY || !eglInitialize(cur.egl, NULL, NULL) ||
      !eglBindAPI(EGL_OPENGL_API))
    spy_die("cannot initialize surfaceless EGL for desktop OpenGL");
  static const EGLint attribs[] = {
    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE
  };
  static const EGLint size[] = { EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE };
  EGLConfig config;
  EGLint count = 0;
  if (!eglChooseConfig(cur.egl, attribs, &config, 1, &count) || count < 1)
    spy_die("no EGL pbuffer config for desktop OpenGL");
  cur.egl_surface = eglCreatePbufferSurface(cur.egl, config, size);
  cur.egl_ctx = eglCreateContext(cur.egl, config, EGL_NO_CONTEXT, NULL);
  if (cur.egl_surface == EGL_NO_SURFACE || cur.egl_ctx == EGL_NO_CONTEXT ||
      !eglMakeCurrent(cur.egl, cur.egl_surface, cur.egl_surface, cur.egl_ctx))
    spy_die("cannot make an EGL context current");
}

static void destroy_context(void) {
  if (cur.osmesa)
    OSMesaDestroyContext(cur.osmesa);
  if (cur.x) {
    glXMakeContextCurrent(cur.x, None, None, NULL);
    glXDestroyContext(cur.x, cur.glx);
    XDestroyWindow(cur.x, cur.window);
    XFreeColormap(cur.x, cur.cmap);
    XCloseDisplay(cur.x);
  }
  if (cur.egl) {
    eglMakeCurrent(cur.egl, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(cur.egl, cur.egl_ctx);
    eglDestroySurface(cur.egl, cur.egl_surface);
    eglTerminate(cur.egl);
    eglReleaseThread();
  }
}

static GLuint compile(GLenum type, const char *source) {
  GLuint shader = glCreateShader(type);
  GLint ok = 0;
  glShaderSource(shader, 1, &source, NULL);
  glCompileShader(shader);
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
    spy_die("a GLSL 1.10 shader failed to compile");
  return shader;
}

/* u feeds gl_FragColor, so the linker keeps it and its location is valid. */
static GLint uniform_program(GLuint *program) {
  GLuint vs = compile(GL_VERTEX_SHADER,
                      "#version 110\nvoid main() { gl_Position = ftransform(); }\n");
  GLuint fs = compile(GL_FRAGMENT_SHADER,
                      "#version 110\nuniform float u;\n"
                      "void main() { gl_FragColor = vec4(u, 0.0, 0.0, 1.0); }\n");
  GLuint prog = glCreateProgram();
  GLint ok = 0;
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (!ok)
    spy_die("the GLSL program failed to link");
  glDeleteShader(vs);
  glDeleteShader(fs);
  glUseProgram(prog);
  *program = prog;
  GLint location = glGetUniformLocation(prog, "u");
  if (location < 0)
    spy_die("uniform u has no location");
  return location;
}

int main(int argc, char **argv) {
  spy_set_progname(argv[0]);
  if (argc > 3)
    spy_die("usage: %s [CALLS] [osmesa|glx|egl]", spy_progname);
  long calls = argc > 1 ? spy_count_arg(argv[1], "CALLS") : 1000000;
  const char *mode = argc > 2 ? argv[2] : "osmesa";
  if (!strcmp(mode, "osmesa"))
    make_osmesa();
  else if (!strcmp(mode, "glx"))
    make_glx();
  else if (!strcmp(mode, "egl"))
    make_egl();
  else
    spy_die("unknown mode '%s' (expected osmesa, glx or egl)", mode);

  GLuint prog = 0;
  GLint location = uniform_program(&prog);
  struct timespec t0, t1;
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (long i = 0; i < calls; i++)
    glUniform1f(location, (float)i);
  clock_gettime(CLOCK_MONOTONIC, &t1);
  glFinish();

  /* The last value proves the calls reached this context's program. */
  GLfloat last = -1.0f;
  glGetUniformfv(prog, location, &last);
  GLenum err = glGetError();
  destroy_context();
  if (err != GL_NO_ERROR)
    spy_die("glGetError after the loop: 0x%04x", (unsigned)err);
  if (calls > 0 && last != (float)(calls - 1))
    spy_die("u is %g after the loop, expected %ld", (double)last, calls - 1);

  double ns = (double)(t1.tv_sec - t0.tv_sec) * 1e9 + (double)(t1.tv_nsec - t0.tv_nsec);
  printf("calls=%ld ns_per_call=%.2f\n", calls, calls > 0 ? ns / (double)calls : 0.0);
  return 0;
}
