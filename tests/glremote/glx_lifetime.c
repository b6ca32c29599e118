/* glx_lifetime - GLX windows, contexts and threads that come and go.
 *
 *   glx_lifetime --windows N      N windows opened, drawn, swapped and destroyed in turn with
 *                                 one context; prints `sockets B A`: the process's sockets
 *                                 (from /proc/self/fd) before the first GLX call and after
 *   glx_lifetime --exit-alive     a window and a current context, drawn, and exit(0) with
 *                                 all of it alive
 *   glx_lifetime --threads N      N threads, each with its own window and context, 3 frames
 *                                 each; prints `threads N ok`
 * Exit status 0, or 1 with one line `glx_lifetime: error: <what>` on stderr. */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>

#include <dirent.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void fail(const char *what) {
  fprintf(stderr, "glx_lifetime: error: %s\n", what);
  exit(1);
}

static int count_sockets(void) {
  DIR *fds = opendir("/proc/self/fd");
  if (!fds) fail("cannot read /proc/self/fd");
  int sockets = 0;
  for (struct dirent *entry; (entry = readdir(fds)) != NULL;) {
    char path[300], target[64];
    snprintf(path, sizeof path, "/proc/self/fd/%s", entry->d_name);
    const ssize_t n = readlink(path, target, sizeof target - 1);
    if (n > 0 && strncmp(target, "socket:", 7) == 0) ++sockets;
  }
  closedir(fds);
  return sockets;
}

static Display *display;
static XVisualInfo *visual;

static Window open_window(int x) {
  Window root = RootWindow(display, visual->screen);
  XSetWindowAttributes set = {0};
  set.colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  return XCreateWindow(display, root, x, 0, 64, 48, 0, visual->depth, InputOutput, visual->visual,
                       CWColormap | CWBorderPixel, &set);
}

static void draw(float shade) {
  glClearColor(shade, 0.5f, 1.0f - shade, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

static void *thread_main(void *argument) {
  const int index = (int)(long)argument;
  Window window = open_window(70 * index);
  GLXContext context = glXCreateContext(display, visual, NULL, True);
  if (!context || !glXMakeCurrent(display, window, context)) fail("make current in a thread");
  for (int frame = 0; frame < 3; ++frame) {
    draw((float)frame / 3.0f);
    glXSwapBuffers(display, window);
  }
  glXMakeCurrent(display, None, NULL);
  glXDestroyContext(display, context);
  XDestroyWindow(display, window);
  return NULL;
}

int main(int argc, char **argv) {
  if (argc < 2) fail("usage: glx_lifetime --windows N | --exit-alive | --threads N");
  const int threads = strcmp(argv[1], "--threads") == 0;
  if (threads && !XInitThreads()) fail("XInitThreads failed");
  display = XOpenDisplay(NULL);
  if (!display) fail("cannot open the display");
  const int sockets_before = count_sockets();
  int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
  visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  if (!visual) fail("no double-buffered RGBA visual");

  if (strcmp(argv[1], "--windows") == 0 && argc == 3) {
    const int count = atoi(argv[2]);
    GLXContext context = glXCreateContext(display, visual, NULL, True);
    for (int i = 0; i < count; ++i) {
      Window window = open_window(0);
      if (!glXMakeCurrent(display, window, context)) fail("make current");
      draw((float)(i % 10) / 10.0f);
      glXSwapBuffers(display, window);
      glXMakeCurrent(display, None, NULL);
      XDestroyWindow(display, window);
    }
    XSync(display, False);
    printf("sockets %d %d\n", sockets_before, count_sockets());
    glXDestroyContext(display, context);
  } else if (strcmp(argv[1], "--exit-alive") == 0) {
    Window window = open_window(0);
    XMapWindow(display, window);
    GLXContext context = glXCreateContext(display, visual, NULL, True);
    if (!glXMakeCurrent(display, window, context)) fail("make current");
    draw(0.3f);
    glXSwapBuffers(display, window);
    exit(0);  /* window, context and display alive */
  } else if (threads && argc == 3) {
    const int count = atoi(argv[2]);
    pthread_t *ids = calloc((size_t)count, sizeof *ids);
    for (long i = 0; i < count; ++i)
      if (pthread_create(&ids[i], NULL, thread_main, (void *)i) != 0) fail("pthread_create failed");
    for (int i = 0; i < count; ++i) pthread_join(ids[i], NULL);
    free(ids);
    printf("threads %d ok\n", count);
  } else {
    fail("usage: glx_lifetime --windows N | --exit-alive | --threads N");
  }
  XFree(visual);
  XCloseDisplay(display);
  return 0;
}
