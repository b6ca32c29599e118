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

#define SIZE 64
#include "spy_contexts.h"

int main(int argc, char **argv) {
  const int core = argc > 2 && strcmp(argv[2], "core") == 0;
  spy_set_progname(argv[0]);
  spy_make_context(argc > 1 ? argv[1] : "osmesa", core);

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
