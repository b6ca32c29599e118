/* slices - glremote's heavy benchmark program: 256 blended, view-aligned slices of a 128^3 3D
 * texture filling a double-buffered GLX window, like volren's work (thesis fig. 8.4).
 *
 *   slices [--size WxH] [--seconds S] [--static]
 *
 * Draws frames for S seconds (a turn of the volume each frame unless --static) and prints its
 * own record: `frames F seconds S fps X swap_p50_ms Y period_p50_ms Z`, the median time inside
 * glXSwapBuffers and the median time from one swap to the next. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <X11/Xlib.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { kSide = 128, kSlices = 256, kMaxFrames = 100000 };

static void fail(const char *what) {
  fprintf(stderr, "slices: error: %s\n", what);
  exit(1);
}

static double now_ms(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

static int by_value(const void *a, const void *b) {
  const double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median(double *values, int count) {
  if (count == 0) return 0;
  qsort(values, (size_t)count, sizeof *values, by_value);
  return values[count / 2];
}

/* A smooth volume with structure at several scales, premultiplied RGBA. */
static void upload_volume(void) {
  unsigned char *voxels = malloc((size_t)kSide * kSide * kSide * 4);
  for (int z = 0; z < kSide; ++z)
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x) {
        const float u = (float)x / kSide - 0.5f, v = (float)y / kSide - 0.5f, w = (float)z / kSide - 0.5f;
        const float r = sqrtf(u * u + v * v + w * w);
        const float value = 0.5f + 0.5f * sinf(18.0f * r) * cosf(7.0f * u) * cosf(5.0f * v + 3.0f * w);
        const float alpha = r < 0.5f ? 0.04f * value : 0.0f;
        unsigned char *p = voxels + (((size_t)z * kSide + y) * kSide + x) * 4;
        p[0] = (unsigned char)(255.0f * alpha * value);
        p[1] = (unsigned char)(255.0f * alpha * (1.0f - value));
        p[2] = (unsigned char)(255.0f * alpha * 0.6f);
        p[3] = (unsigned char)(255.0f * alpha);
      }
  GLuint texture;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_3D, texture);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_BORDER);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, kSide, kSide, kSide, 0, GL_RGBA, GL_UNSIGNED_BYTE, voxels);
  free(voxels);
}

/* Full-window slices back to front; the texture coordinates turn about the volume's centre. */
static void draw_frame(float angle) {
  glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_3D);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_TEXTURE);
  glLoadIdentity();
  glTranslatef(0.5f, 0.5f, 0.5f);
  glRotatef(angle, 0.3f, 1.0f, 0.2f);
  glScalef(1.4f, 1.4f, 1.4f);
  glTranslatef(-0.5f, -0.5f, -0.5f);
  glBegin(GL_QUADS);
  for (int i = 0; i < kSlices; ++i) {
    const float r = (float)i / (kSlices - 1);
    glTexCoord3f(0, 0, r); glVertex2f(-1, -1);
    glTexCoord3f(1, 0, r); glVertex2f(1, -1);
    glTexCoord3f(1, 1, r); glVertex2f(1, 1);
    glTexCoord3f(0, 1, r); glVertex2f(-1, 1);
  }
  glEnd();
}

int main(int argc, char **argv) {
  int width = 512, height = 512, still = 0;
  double seconds = 3;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
      if (sscanf(argv[++i], "%dx%d", &width, &height) != 2) fail("--size: not WxH");
    } else if (strcmp(argv[i], "--seconds") == 0 && i + 1 < argc) {
      seconds = atof(argv[++i]);
    } else if (strcmp(argv[i], "--static") == 0) {
      still = 1;
    } else {
      fail("usage: slices [--size WxH] [--seconds S] [--static]");
    }
  }
  Display *display = XOpenDisplay(NULL);
  if (!display) fail("cannot open the display");
  int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, None};
  XVisualInfo *visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  if (!visual) fail("no double-buffered RGBA visual");
  Window root = RootWindow(display, visual->screen);
  XSetWindowAttributes set = {0};
  set.colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  set.event_mask = StructureNotifyMask;
  Window window = XCreateWindow(display, root, 0, 0, (unsigned)width, (unsigned)height, 0, visual->depth,
                                InputOutput, visual->visual, CWColormap | CWEventMask | CWBorderPixel, &set);
  XMapWindow(display, window);
  for (XEvent event;;) {
    XNextEvent(display, &event);
    if (event.type == MapNotify) break;
  }
  GLXContext context = glXCreateContext(display, visual, NULL, True);
  if (!context || !glXMakeCurrent(display, window, context)) fail("cannot make a GLX context current");
  upload_volume();

  static double swap_ms[kMaxFrames], period_ms[kMaxFrames];
  int frames = 0;
  const double start = now_ms();
  double last_swap = start;
  while (frames < kMaxFrames && now_ms() - start < seconds * 1e3) {
    draw_frame(still ? 30.0f : 30.0f + 2.0f * (float)frames);
    const double before = now_ms();
    glXSwapBuffers(display, window);
    const double after = now_ms();
    swap_ms[frames] = after - before;
    period_ms[frames] = after - last_swap;
    last_swap = after;
    ++frames;
  }
  glXWaitGL();
  const double elapsed = (now_ms() - start) / 1e3;
  printf("frames %d seconds %.3f fps %.2f swap_p50_ms %.3f period_p50_ms %.3f\n", frames, elapsed, frames / elapsed,
         median(swap_ms, frames), median(period_ms, frames));
  glXMakeCurrent(display, None, NULL);
  glXDestroyContext(display, context);
  XDestroyWindow(display, window);
  XCloseDisplay(display);
  return 0;
}
