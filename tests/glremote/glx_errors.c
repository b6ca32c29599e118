/* glx_errors - provokes GLX errors and prints what the program's X error handler receives.
 *
 * Each line: `<case>: error <GLX+code relative to GLX's error base, or the core code>
 * request <GLX minor opcode> returned <what the call returned>`, or `<case>: no error,
 * returned <value>`. The glremote test runs it directly on GLX and under glremote on a
 * server without GLX and compares the error codes, so the program's own record of its
 * errors is the oracle. `glx_errors --swap-control N` checks the swap control extensions
 * instead (swap_control below). A bogus drawable in glXMakeCurrent: Mesa's direct GLX answers
 * it with the core BadDrawable of an XGetGeometry of its own and True, so only what stays
 * current after it is compared. */
#include <GL/glx.h>
#include <X11/Xlib.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static int error_base, last_error, last_minor, errors;

static int record(Display *display, XErrorEvent *event) {
  (void)display;
  last_error = event->error_code;
  last_minor = event->minor_code;
  ++errors;
  return 0;
}

static void report(Display *display, const char *name, long returned) {
  XSync(display, False);
  if (errors == 0) {
    printf("%s: no error, returned %ld\n", name, returned);
  } else {
    const int code = last_error >= error_base ? last_error - error_base : last_error;
    printf("%s: error %s%d request %d returned %ld\n", name, last_error >= error_base ? "GLX+" : "", code,
           last_minor, returned);
  }
  errors = 0;
}

/* --swap-control: GLX_EXT_swap_control, GLX_MESA_swap_control and GLX_SGI_swap_control on the
 * current window, then the time of 13 swaps at interval `pace` (EXT). Not compared with Mesa's
 * GLX, whose glXSwapIntervalEXT crashes on its software rasterizer: the test holds the lines
 * against the extensions' specifications. */
static void swap_control(Display *display, Window window, GLXDrawable bogus, int pace) {
  typedef void (*SwapIntervalEXT)(Display *, GLXDrawable, int);
  typedef int (*SwapIntervalMESA)(unsigned);
  typedef int (*GetSwapIntervalMESA)(void);
  typedef int (*SwapIntervalSGI)(int);
  SwapIntervalEXT ext = (SwapIntervalEXT)glXGetProcAddressARB((const GLubyte *)"glXSwapIntervalEXT");
  SwapIntervalMESA mesa = (SwapIntervalMESA)glXGetProcAddressARB((const GLubyte *)"glXSwapIntervalMESA");
  GetSwapIntervalMESA get_mesa = (GetSwapIntervalMESA)glXGetProcAddressARB((const GLubyte *)"glXGetSwapIntervalMESA");
  SwapIntervalSGI sgi = (SwapIntervalSGI)glXGetProcAddressARB((const GLubyte *)"glXSwapIntervalSGI");
  if (!ext || !mesa || !get_mesa || !sgi) {
    printf("swap control: not every function is there\n");
    return;
  }
  unsigned value = 0, most = 0;
  glXQueryDrawable(display, window, GLX_SWAP_INTERVAL_EXT, &value);
  report(display, "the swap interval at first (EXT)", value);
  glXQueryDrawable(display, window, GLX_MAX_SWAP_INTERVAL_EXT, &most);
  report(display, "the largest swap interval is at least 2 (EXT)", most >= 2);
  ext(display, window, 2);
  glXQueryDrawable(display, window, GLX_SWAP_INTERVAL_EXT, &value);
  report(display, "swap interval 2 (EXT)", value);
  report(display, "swap interval 2, as MESA reads it", get_mesa());
  ext(display, window, -1);
  report(display, "swap interval -1 (EXT)", 0);
  ext(display, bogus, 1);
  report(display, "swap interval of a bogus drawable (EXT)", 0);
  report(display, "swap interval 3 (MESA)", mesa(3));
  glXQueryDrawable(display, window, GLX_SWAP_INTERVAL_EXT, &value);
  report(display, "swap interval 3, as EXT reads it", value);
  report(display, "swap interval 0 (SGI)", sgi(0));
  report(display, "swap interval 1 (SGI)", sgi(1));
  report(display, "swap interval 1, as MESA reads it", get_mesa());
  ext(display, window, 0);
  report(display, "swap interval 0 (EXT)", get_mesa());
  ext(display, window, 100);
  glXQueryDrawable(display, window, GLX_SWAP_INTERVAL_EXT, &value);
  report(display, "swap interval 100 is clamped to the largest (EXT)", value == most);

  ext(display, window, pace);
  struct timespec start, end;
  clock_gettime(CLOCK_MONOTONIC, &start);
  for (int i = 0; i < 13; ++i) {
    glClear(GL_COLOR_BUFFER_BIT);
    glXSwapBuffers(display, window);
  }
  clock_gettime(CLOCK_MONOTONIC, &end);
  printf("13 swaps at interval %d: %.3f s\n", pace,
         (double)(end.tv_sec - start.tv_sec) + (double)(end.tv_nsec - start.tv_nsec) * 1e-9);
}

int main(int argc, char **argv) {
  const int swap_control_pace = argc == 3 && strcmp(argv[1], "--swap-control") == 0 ? atoi(argv[2]) : -1;
  Display *display = XOpenDisplay(NULL);
  if (!display) {
    fprintf(stderr, "glx_errors: error: cannot open the display\n");
    return 1;
  }
  int event_base;
  if (!glXQueryExtension(display, &error_base, &event_base)) {
    fprintf(stderr, "glx_errors: error: no GLX\n");
    return 1;
  }
  XSetErrorHandler(record);
  int attributes[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 24, None};
  XVisualInfo *visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  Window root = DefaultRootWindow(display);
  XSetWindowAttributes set = {0};
  set.colormap = XCreateColormap(display, root, visual->visual, AllocNone);
  Window window = XCreateWindow(display, root, 0, 0, 64, 64, 0, visual->depth, InputOutput, visual->visual,
                                CWColormap | CWBorderPixel, &set);
  GLXContext context = glXCreateContext(display, visual, NULL, True);
  const GLXDrawable bogus = window + 0x1000;  /* an XID of this client's that names nothing */

  report(display, "make current on the window", glXMakeCurrent(display, window, context));
  if (swap_control_pace >= 0) {
    swap_control(display, window, bogus, swap_control_pace);
    return 0;
  }
  glXSwapBuffers(display, bogus);
  report(display, "swap a bogus drawable", 0);

  int count = 0;
  GLXFBConfig *configs = glXGetFBConfigs(display, DefaultScreen(display), &count);
  typedef GLXContext (*CreateAttribs)(Display *, GLXFBConfig, GLXContext, Bool, const int *);
  CreateAttribs create = (CreateAttribs)glXGetProcAddressARB((const GLubyte *)"glXCreateContextAttribsARB");
  const int too_new[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 9, GLX_CONTEXT_MINOR_VERSION_ARB, 9, None};
  report(display, "context of version 9.9", create && count ? create(display, configs[0], NULL, True, too_new) != NULL : -1);
  const int bad_profile[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 3,
                             GLX_CONTEXT_PROFILE_MASK_ARB, 0x100, None};
  report(display, "context of an unknown profile", create && count ? create(display, configs[0], NULL, True, bad_profile) != NULL : -1);
  const int bad_attribute[] = {0x7fff, 1, None};
  report(display, "context with an unknown attribute", create && count ? create(display, configs[0], NULL, True, bad_attribute) != NULL : -1);
  report(display, "make current with draw but no read", glXMakeContextCurrent(display, window, None, context));
  glXDestroyContext(display, (GLXContext)0);
  report(display, "destroy a null context", 0);
  glXMakeCurrent(display, window, context);
  /* Its error differs (Mesa's is the core BadDrawable of a GetGeometry of its own, and it
   * returns True), so only what stays current is compared. */
  glXMakeCurrent(display, bogus, context);
  XSync(display, False);
  errors = 0;
  printf("current after making it current on a bogus drawable: %s\n",
         glXGetCurrentContext() == context ? "the context" : "another or none");

  glXMakeCurrent(display, None, NULL);
  glXDestroyContext(display, context);
  XFree(configs);
  XDestroyWindow(display, window);
  XFree(visual);
  XCloseDisplay(display);
  return 0;
}
