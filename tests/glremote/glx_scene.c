/* glx_scene - a fixed, non-uniform GLX scene whose windows are read back with XGetImage.
 *
 *   glx_scene [--mode MODE] [--frames N] [--size WxH] OUT.ppm
 *
 * Draws N frames (smooth-shaded, depth-tested and blended triangles that move from frame to
 * frame) and writes what the X server holds in the window after the last one as a binary
 * PPM; with two windows, the two side by side. MODE:
 *   double       a double-buffered window, glXSwapBuffers after each frame (the default)
 *   static       as double, but every frame the same as the first
 *   single       a single-buffered window, glFlush after each frame
 *   front        double-buffered, every frame drawn into the front buffer
 *                (glDrawBuffer(GL_FRONT)) with a mark over it, then glFlush; no swaps.
 *                (What the front holds after a swap is left out: GLX says the shown
 *                frame, Mesa's software GLX keeps a front of its own that a swap does
 *                not touch.)
 *   delete-bound double-buffered; before each frame a framebuffer object is made, bound
 *                and deleted with every name from 1 to 16 (which also names the
 *                implementation's own objects under glremote), so that 0 is bound again
 *   delete-foreign  as front, but before each frame the renderbuffers and buffer objects
 *                named 1 to 16 are deleted, names the program never made (under glremote,
 *                those of its drawable and its pixel buffers), which GL ignores
 *   resize       double-buffered, the window resized before each frame (WxH, then
 *                smaller and larger), glViewport to the new size
 *   two-windows  one context drawing two windows in turn
 *   two-threads  two threads, each with its own window and context
 *   pbuffer      drawn into a pbuffer (GLX 1.3), read back with glReadPixels, and that
 *                image drawn into the window with glDrawPixels and swapped
 *   pixmap       drawn into a GLX pixmap of a single-buffered visual, glXWaitGL, and the
 *                pixmap (not a window) read with XGetImage
 * The glremote tests run it directly on GLX and under glremote on a server without GLX and
 * compare the images: the X server's pixels are the oracle, not glremote's own record.
 * Exit status 0, or 1 with one line `glx_scene: error: <what>` on stderr. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <pthread.h>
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

/* A mark over the frame. */
static void draw_mark(int frame) {
  glDisable(GL_DEPTH_TEST);
  glLoadIdentity();
  glBegin(GL_TRIANGLES);
  glColor3f(1.0f, 1.0f, 1.0f); glVertex2f(-0.5f + 0.1f * (float)frame, -0.5f);
  glColor3f(0.9f, 0.1f, 0.1f); glVertex2f(0.5f, -0.4f);
  glColor3f(0.1f, 0.1f, 0.9f); glVertex2f(0.0f, 0.3f);
  glEnd();
}

struct window {
  Display *display;
  Window id;
  GLXContext context;
  int width, height;
};

static XVisualInfo *choose_visual(Display *display, int double_buffered) {
  int attributes[] = {GLX_RGBA, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24,
                      double_buffered ? GLX_DOUBLEBUFFER : None, None};
  XVisualInfo *visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  if (!visual) fail("no RGBA visual with depth");
  return visual;
}

/* A mapped window of `visual` (drawn only once it is on the screen) and a context for it. */
static struct window open_window(Display *display, XVisualInfo *visual, int x, int width, int height) {
  struct window w = {display, 0, NULL, width, height};
  Window root = RootWindow(display, visual->screen);
  XSetWindowAttributes set = {0};
  set.colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  set.event_mask = StructureNotifyMask;
  w.id = XCreateWindow(display, root, x, 0, (unsigned)width, (unsigned)height, 0, visual->depth, InputOutput,
                       visual->visual, CWColormap | CWEventMask | CWBorderPixel, &set);
  XMapWindow(display, w.id);
  for (XEvent event;;) {
    XWindowEvent(display, w.id, StructureNotifyMask, &event);
    if (event.type == MapNotify) break;
  }
  w.context = glXCreateContext(display, visual, NULL, True);
  if (!w.context) fail("cannot create a GLX context");
  return w;
}

static void close_window(struct window *w) {
  glXMakeCurrent(w->display, None, NULL);
  glXDestroyContext(w->display, w->context);
  XDestroyWindow(w->display, w->id);
}

static void resize_window(struct window *w, int width, int height) {
  XResizeWindow(w->display, w->id, (unsigned)width, (unsigned)height);
  for (XEvent event;;) {
    XWindowEvent(w->display, w->id, StructureNotifyMask, &event);
    if (event.type == ConfigureNotify && event.xconfigure.width == width && event.xconfigure.height == height) break;
  }
  w->width = width;
  w->height = height;
  glViewport(0, 0, width, height);
}

/* The pbuffer mode: the frames drawn into a pbuffer of the window's size, its pixels read
 * back and drawn into the (double-buffered) window. */
static void draw_through_pbuffer(struct window *w, int frames) {
  int count = 0;
  /* alpha 8 leaves out Mesa's 10-bit configs (10/10/10/2), which sort first */
  const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RED_SIZE, 8, GLX_ALPHA_SIZE, 8,
                            GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, False, None};
  GLXFBConfig *configs = glXChooseFBConfig(w->display, DefaultScreen(w->display), attributes, &count);
  if (!configs || count == 0) fail("no pbuffer config");
  const int size[] = {GLX_PBUFFER_WIDTH, w->width, GLX_PBUFFER_HEIGHT, w->height, None};
  GLXPbuffer pbuffer = glXCreatePbuffer(w->display, configs[0], size);
  GLXContext context = glXCreateNewContext(w->display, configs[0], GLX_RGBA_TYPE, NULL, True);
  if (!pbuffer || !context || !glXMakeContextCurrent(w->display, pbuffer, pbuffer, context))
    fail("cannot make a pbuffer current");
  unsigned int width = 0;
  glXQueryDrawable(w->display, pbuffer, GLX_WIDTH, &width);
  if ((int)width != w->width) fail("glXQueryDrawable: the pbuffer's width is not the one asked for");
  for (int frame = 0; frame < frames; ++frame) draw_frame(frame);
  unsigned char *pixels = malloc((size_t)w->width * (size_t)w->height * 4);
  glReadBuffer(GL_FRONT);
  glReadPixels(0, 0, w->width, w->height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  if (!glXMakeCurrent(w->display, w->id, w->context)) fail("cannot make the window current");
  glDrawBuffer(GL_BACK);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glRasterPos2f(-1.0f, -1.0f); /* the bottom-left pixel, with identity matrices */
  glDrawPixels(w->width, w->height, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  glXSwapBuffers(w->display, w->id);
  glXWaitGL();
  free(pixels);
  glXDestroyContext(w->display, context);
  glXDestroyPbuffer(w->display, pbuffer);
  XFree(configs);
}

/* The pixmap mode: the frames drawn into a GLX pixmap; the pixmap is what is written. */
static void draw_into_pixmap(Display *display, XVisualInfo *visual, int width, int height, int frames,
                             const char *path);

/* Each window's pixels as RGB rows, the windows side by side. */
static void write_windows(struct window *windows, int count, const char *path) {
  const int height = windows[0].height;
  int width = 0;
  for (int i = 0; i < count; ++i) width += windows[i].width;
  unsigned char *rgb = calloc((size_t)width * (size_t)height, 3);
  int left = 0;
  for (int i = 0; i < count; ++i) {
    XImage *image = XGetImage(windows[i].display, windows[i].id, 0, 0, (unsigned)windows[i].width,
                              (unsigned)windows[i].height, AllPlanes, ZPixmap);
    if (!image) fail("XGetImage of the window failed");
    if (image->red_mask == 0) { /* a pixmap's image has no visual: the 24-bit TrueColor layout */
      image->red_mask = 0xff0000;
      image->green_mask = 0xff00;
      image->blue_mask = 0xff;
    }
    for (int y = 0; y < windows[i].height && y < height; ++y) {
      for (int x = 0; x < windows[i].width; ++x) {
        const unsigned long pixel = XGetPixel(image, x, y);
        unsigned char *out = rgb + ((size_t)y * (size_t)width + (size_t)(left + x)) * 3;
        out[0] = (unsigned char)((pixel & image->red_mask) >> 16);
        out[1] = (unsigned char)((pixel & image->green_mask) >> 8);
        out[2] = (unsigned char)(pixel & image->blue_mask);
      }
    }
    XDestroyImage(image);
    left += windows[i].width;
  }
  FILE *out = fopen(path, "wb");
  if (!out) fail("cannot write the output image");
  fprintf(out, "P6\n%d %d\n255\n", width, height);
  fwrite(rgb, 3, (size_t)width * (size_t)height, out);
  if (fclose(out) != 0) fail("cannot write the output image");
  free(rgb);
}

static void draw_into_pixmap(Display *display, XVisualInfo *visual, int width, int height, int frames,
                             const char *path) {
  Pixmap pixmap = XCreatePixmap(display, RootWindow(display, visual->screen), (unsigned)width, (unsigned)height,
                                (unsigned)visual->depth);
  GLXPixmap glx_pixmap = glXCreateGLXPixmap(display, visual, pixmap);
  GLXContext context = glXCreateContext(display, visual, NULL, True);
  if (!glx_pixmap || !context || !glXMakeCurrent(display, glx_pixmap, context)) fail("cannot make a pixmap current");
  glViewport(0, 0, width, height);
  for (int frame = 0; frame < frames; ++frame) draw_frame(frame);
  glXWaitGL();
  XSync(display, False);
  struct window as_window = {display, pixmap, context, width, height};
  write_windows(&as_window, 1, path);  /* XGetImage works on pixmaps as on windows */
  glXMakeCurrent(display, None, NULL);
  glXDestroyContext(display, context);
  glXDestroyGLXPixmap(display, glx_pixmap);
  XFreePixmap(display, pixmap);
}

struct thread_job {
  Display *display;
  XVisualInfo *visual;
  struct window *window;
  int index, frames;
};

static void *draw_in_thread(void *argument) {
  struct thread_job *job = argument;
  if (!glXMakeCurrent(job->display, job->window->id, job->window->context)) fail("make current in a thread");
  for (int frame = 0; frame < job->frames; ++frame) {
    draw_frame(frame + 5 * job->index);
    glXSwapBuffers(job->display, job->window->id);
  }
  glXWaitGL();
  glXMakeCurrent(job->display, None, NULL);
  return NULL;
}

/* delete-bound: GL 4.6, 9.2: deleting the bound framebuffer object binds 0. */
static void bind_and_delete_a_framebuffer(void) {
  typedef void (*GenOrDelete)(GLsizei, GLuint *);
  typedef void (*Bind)(GLenum, GLuint);
  GenOrDelete gen = (GenOrDelete)glXGetProcAddressARB((const GLubyte *)"glGenFramebuffers");
  GenOrDelete del = (GenOrDelete)glXGetProcAddressARB((const GLubyte *)"glDeleteFramebuffers");
  Bind bind = (Bind)glXGetProcAddressARB((const GLubyte *)"glBindFramebuffer");
  if (!gen || !del || !bind) fail("no framebuffer objects");
  GLuint object = 0, every[16];
  gen(1, &object);
  bind(0x8D40 /* GL_FRAMEBUFFER */, object);
  for (GLuint i = 0; i < 16; ++i) every[i] = i + 1;
  del(16, every);
}

/* delete-foreign: glDeleteRenderbuffers and glDeleteBuffers of names never made are no-ops. */
static void delete_names_never_made(void) {
  typedef void (*Delete)(GLsizei, const GLuint *);
  Delete renderbuffers = (Delete)glXGetProcAddressARB((const GLubyte *)"glDeleteRenderbuffers");
  Delete buffers = (Delete)glXGetProcAddressARB((const GLubyte *)"glDeleteBuffers");
  if (!renderbuffers || !buffers) fail("no glDeleteRenderbuffers or glDeleteBuffers");
  GLuint every[16];
  for (GLuint i = 0; i < 16; ++i) every[i] = i + 1;
  renderbuffers(16, every);
  buffers(16, every);
}

int main(int argc, char **argv) {
  int frames = 3, width = 256, height = 192;
  const char *out = NULL, *mode = "double";
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--frames") == 0 && i + 1 < argc) frames = atoi(argv[++i]);
    else if (strcmp(argv[i], "--mode") == 0 && i + 1 < argc) mode = argv[++i];
    else if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
      if (sscanf(argv[++i], "%dx%d", &width, &height) != 2) fail("--size: not WxH");
    } else out = argv[i];
  }
  if (!out || frames < 1 || width < 8 || height < 8)
    fail("usage: glx_scene [--mode MODE] [--frames N] [--size WxH] OUT.ppm");
  const int threads = strcmp(mode, "two-threads") == 0;
  if (threads && !XInitThreads()) fail("XInitThreads failed");
  Display *display = XOpenDisplay(NULL);
  if (!display) fail("cannot open the display");
  const int single = strcmp(mode, "single") == 0 || strcmp(mode, "pixmap") == 0;
  XVisualInfo *visual = choose_visual(display, !single);
  if (strcmp(mode, "pixmap") == 0) {
    draw_into_pixmap(display, visual, width, height, frames, out);
    XFree(visual);
    XCloseDisplay(display);
    return 0;
  }
  struct window windows[2];
  int count = 1;
  windows[0] = open_window(display, visual, 0, width, height);

  const int still = strcmp(mode, "static") == 0;
  const int delete_bound = strcmp(mode, "delete-bound") == 0;
  const int delete_foreign = strcmp(mode, "delete-foreign") == 0;
  if (strcmp(mode, "double") == 0 || still || single || strcmp(mode, "front") == 0 || strcmp(mode, "resize") == 0 ||
      delete_bound || delete_foreign) {
    if (!glXMakeCurrent(display, windows[0].id, windows[0].context)) fail("cannot make the context current");
    const int front = strcmp(mode, "front") == 0 || delete_foreign;
    if (front) glDrawBuffer(GL_FRONT);
    for (int frame = 0; frame < frames; ++frame) {
      if (strcmp(mode, "resize") == 0 && frame > 0) {
        static const int scale[] = {60, 130, 85};
        resize_window(&windows[0], width * scale[frame % 3] / 100, height * scale[(frame + 1) % 3] / 100);
      }
      if (delete_bound) bind_and_delete_a_framebuffer();
      if (delete_foreign) delete_names_never_made();
      draw_frame(still ? 0 : frame);
      if (front) draw_mark(frame);
      if (single || front) glFlush();
      else glXSwapBuffers(display, windows[0].id);
    }
    glXWaitGL(); /* GL's results before the X requests that follow (the XGetImage) */
  } else if (strcmp(mode, "pbuffer") == 0) {
    draw_through_pbuffer(&windows[0], frames);
  } else if (strcmp(mode, "two-windows") == 0) {
    windows[1] = open_window(display, visual, width + 10, width, height);
    count = 2;
    for (int frame = 0; frame < frames; ++frame) {
      for (int i = 0; i < 2; ++i) {  /* the first window's context draws both */
        if (!glXMakeCurrent(display, windows[i].id, windows[0].context)) fail("cannot make the context current");
        draw_frame(frame + 5 * i);
        glXSwapBuffers(display, windows[i].id);
      }
    }
    for (int i = 0; i < 2; ++i) {
      glXMakeCurrent(display, windows[i].id, windows[0].context);
      glXWaitGL();
    }
  } else if (threads) {
    windows[1] = open_window(display, visual, width + 10, width, height);
    count = 2;
    pthread_t thread[2];
    struct thread_job jobs[2];
    for (int i = 0; i < 2; ++i) {
      jobs[i] = (struct thread_job){display, visual, &windows[i], i, frames};
      if (pthread_create(&thread[i], NULL, draw_in_thread, &jobs[i]) != 0) fail("pthread_create failed");
    }
    for (int i = 0; i < 2; ++i) pthread_join(thread[i], NULL);
  } else {
    fail("--mode: not double, static, single, front, delete-bound, delete-foreign, resize, two-windows, two-threads, "
         "pbuffer or pixmap");
  }
  XSync(display, False);
  write_windows(windows, count, out);
  for (int i = 0; i < count; ++i) close_window(&windows[i]);
  XFree(visual);
  XCloseDisplay(display);
  return 0;
}
