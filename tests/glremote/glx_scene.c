/* glx_scene - a fixed, non-uniform GLX scene whose window is read back with XGetImage.
 *
 *   glx_scene [--frames N] [--size WxH] OUT.ppm
 *
 * Opens a double-buffered RGBA window with a depth buffer, draws N frames (smooth-shaded,
 * depth-tested and blended triangles that move from frame to frame), swaps each, and
 * writes what the X server holds in the window after the last swap as a binary PPM. The
 * glremote tests run it directly on GLX and under glremote on a server without GLX and
 * compare the two images: the X server's pixels are the oracle, not glremote's own record.
 * Exit status 0, or 1 with one line `glx_scene: error: <what>` on stderr. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void fail(const char *what) {
  fprintf(stderr, "glx_scene: error: %s\n", what);
  exit(1);
}

static void draw_frame(int frame) {
  const float t = (float)frame * 0.25f;
  glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRotatef(17.0f * t, 0.0f, 0.0f, 1.0f);
  glBegin(GL_TRIANGLES); /* two interpenetrating shaded triangles */
  glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-0.9f, -0.8f, -0.5f);
  glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(0.8f, -0.7f, 0.5f);
  glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 0.9f, 0.0f);
  glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-0.8f, 0.6f, 0.4f);
  glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(0.9f, 0.5f, -0.4f);
  glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(0.1f, -0.9f, 0.1f);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND); /* a translucent band over both */
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glLoadIdentity();
  glBegin(GL_QUADS);
  glColor4f(1.0f, 1.0f, 1.0f, 0.2f); glVertex2f(-1.0f, -0.2f + 0.05f * t);
  glColor4f(1.0f, 0.5f, 0.0f, 0.7f); glVertex2f(1.0f, -0.2f);
  glColor4f(0.2f, 0.2f, 1.0f, 0.5f); glVertex2f(1.0f, 0.2f);
  glColor4f(0.0f, 1.0f, 0.3f, 0.9f); glVertex2f(-1.0f, 0.2f + 0.05f * t);
  glEnd();
  glDisable(GL_BLEND);
}

static void write_window(Display *display, Window window, int width, int height, const char *path) {
  XImage *image = XGetImage(display, window, 0, 0, (unsigned)width, (unsigned)height, AllPlanes, ZPixmap);
  if (!image) fail("XGetImage of the window failed");
  FILE *out = fopen(path, "wb");
  if (!out) fail("cannot write the output image");
  fprintf(out, "P6\n%d %d\n255\n", width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const unsigned long pixel = XGetPixel(image, x, y);
      const unsigned char rgb[3] = {(unsigned char)((pixel & image->red_mask) >> 16),
                                    (unsigned char)((pixel & image->green_mask) >> 8),
                                    (unsigned char)(pixel & image->blue_mask)};
      fwrite(rgb, 1, 3, out);
    }
  }
  if (fclose(out) != 0) fail("cannot write the output image");
  XDestroyImage(image);
}

int main(int argc, char **argv) {
  int frames = 3, width = 256, height = 192;
  const char *out = NULL;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) frames = atoi(argv[++i]);
    else if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
      if (sscanf(argv[++i], "%dx%d", &width, &height) != 2) fail("--size: not WxH");
    } else out = argv[i];
  }
  if (!out || frames < 1 || width < 1 || height < 1) fail("usage: glx_scene [--frames N] [--size WxH] OUT.ppm");

  Display *display = XOpenDisplay(NULL);
  if (!display) fail("cannot open the display");
  int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                      GLX_DEPTH_SIZE, 24, None};
  XVisualInfo *visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  if (!visual) fail("no double-buffered RGBA visual with depth");
  Window root = RootWindow(display, visual->screen);
  XSetWindowAttributes set = {0};
  set.colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  set.event_mask = StructureNotifyMask | ExposureMask;
  Window window = XCreateWindow(display, root, 0, 0, (unsigned)width, (unsigned)height, 0, visual->depth,
                                InputOutput, visual->visual, CWColormap | CWEventMask | CWBorderPixel, &set);
  XMapWindow(display, window);
  for (XEvent event;;) { /* drawn only once the window is on the screen */
    XNextEvent(display, &event);
    if (event.type == MapNotify) break;
  }
  GLXContext context = glXCreateContext(display, visual, NULL, True);
  if (!context || !glXMakeCurrent(display, window, context)) fail("cannot make a GLX context current");
  for (int frame = 0; frame < frames; ++frame) {
    draw_frame(frame);
    glXSwapBuffers(display, window);
  }
  glFinish();
  XSync(display, False);
  write_window(display, window, width, height, out);
  glXMakeCurrent(display, None, NULL);
  glXDestroyContext(display, context);
  XDestroyWindow(display, window);
  XFree(visual);
  XCloseDisplay(display);
  return 0;
}
