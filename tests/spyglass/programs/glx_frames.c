/*
 * glx_frames [FRAMES]: a mapped 64x64 GLX window and FRAMES frames of
 * clear and glXSwapBuffers, the frame boundary a tracer marks. One GL
 * function is called through a glXGetProcAddressARB pointer. Needs $DISPLAY
 * (Xvfb in the tests). Every GLX and GL call is recorded (spy_record.h).
 */
#include "spy_common.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

int main(int argc, char **argv) {
  spy_set_progname(argv[0]);
  if (argc > 2)
    spy_die("usage: %s [FRAMES]", spy_progname);
  long frames = argc > 1 ? spy_count_arg(argv[1], "FRAMES") : 3;

  Display *dpy = XOpenDisplay(NULL);
  if (!dpy) {
    const char *name = XDisplayName(NULL);
    spy_die("cannot open X display '%s'%s", name, *name ? "" : " ($DISPLAY is not set)");
  }

  static const int fb_attribs[] = {
    GLX_X_RENDERABLE, True,
    GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT,
    GLX_RENDER_TYPE, GLX_RGBA_BIT,
    GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
    GLX_DOUBLEBUFFER, True,
    None
  };
  int count = 0;
  GLXFBConfig *configs = RECORDED(glXChooseFBConfig, "pipp", dpy, DefaultScreen(dpy), fb_attribs, &count);
  if (!configs || count < 1)
    spy_die("no double-buffered RGBA GLX framebuffer config");
  XVisualInfo *vi = RECORDED(glXGetVisualFromFBConfig, "pp", dpy, configs[0]);
  if (!vi)
    spy_die("the GLX config has no X visual");

  /* The window must use the config's visual, which needs its own colormap
   * whenever that visual is not the screen's default. */
  Window root = RootWindow(dpy, vi->screen);
  Colormap cmap = XCreateColormap(dpy, root, vi->visual, AllocNone);
  XSetWindowAttributes swa = { .colormap = cmap, .border_pixel = 0,
                               .event_mask = StructureNotifyMask };
  Window win = XCreateWindow(dpy, root, 0, 0, 64, 64, 0, vi->depth, InputOutput,
                             vi->visual, CWColormap | CWBorderPixel | CWEventMask, &swa);
  XMapWindow(dpy, win);
  /* Drawing before the window is mapped may be discarded. */
  for (XEvent ev;;) {
    XNextEvent(dpy, &ev);
    if (ev.type == MapNotify && ev.xmap.window == win)
      break;
  }

  GLXContext ctx = RECORDED(glXCreateNewContext, "ppipi", dpy, configs[0], GLX_RGBA_TYPE, NULL, True);
  if (!ctx)
    spy_die("glXCreateNewContext failed");
  if (!RECORDED(glXMakeContextCurrent, "pppp", dpy, win, win, ctx))
    spy_die("glXMakeContextCurrent failed");

  PFNGLGENBUFFERSPROC gen_buffers =
    (PFNGLGENBUFFERSPROC)RECORDED(glXGetProcAddressARB, "s", (const GLubyte *)"glGenBuffers");
  if (!gen_buffers)
    spy_die("glXGetProcAddressARB(\"glGenBuffers\") returned NULL");
  GLuint buffer = 0;
  RECORDED_AS("glGenBuffers", gen_buffers, "ip", 1, &buffer);
  printf("glGenBuffers: %u\n", buffer);

  for (long frame = 0; frame < frames; frame++) {
    RECORDED(glClearColor, "ffff", (float)frame / 10.0f, 0.0f, 0.0f, 1.0f);
    RECORDED(glClear, "u", GL_COLOR_BUFFER_BIT);
    RECORDED(glXSwapBuffers, "pp", dpy, win);
  }
  GLenum err = RECORDED0(glGetError);
  printf("frames=%ld glGetError=0x%04x\n", frames, (unsigned)err);

  RECORDED(glXMakeContextCurrent, "pppp", dpy, None, None, NULL);
  RECORDED(glXDestroyContext, "pp", dpy, ctx);
  XDestroyWindow(dpy, win);
  XFreeColormap(dpy, cmap);
  XFree(vi);
  XFree(configs);
  XCloseDisplay(dpy);
  if (err != GL_NO_ERROR)
    spy_die("glGetError after the frames: 0x%04x", (unsigned)err);
  return 0;
}
