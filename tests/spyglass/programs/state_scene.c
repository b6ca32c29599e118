/*
 * state_scene [compat|core]: sets GL state to known values on an OSMesa context, leaves an
 * error for itself to read, changes one state (the viewport) and draws. The state a
 * --dump-state-at stop reports is checked against these calls' own arguments, the call
 * numbers against the program's record (SPY_RECORD), and what the program reads back
 * (the error, a pixel) against a run without the tracer.
 *
 *   glViewport(1, 2, 30, 40), blending with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA,
 *   clear colour (0.25, 0.5, 0.75, 1), glEnable(0xBAD) (GL_INVALID_ENUM, left pending),
 *   glViewport(5, 6, 50, 60), glClear, then glGetError and one pixel, printed.
 */
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>

int main(int argc, char **argv) {
  static unsigned char pixels[64 * 64 * 4];
  const int core = argc > 1 && strcmp(argv[1], "core") == 0;
  const int attribs[] = {
    OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
    OSMESA_PROFILE, core ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
    OSMESA_CONTEXT_MAJOR_VERSION, core ? 4 : 2, OSMESA_CONTEXT_MINOR_VERSION, core ? 5 : 1,
    0
  };
  spy_set_progname(argv[0]);
  OSMesaContext ctx = RECORDED(OSMesaCreateContextAttribs, "pp", attribs, NULL);
  if (!ctx)
    spy_die("cannot create a %s OSMesa context", core ? "core 4.5" : "compatibility 2.1");
  if (!RECORDED(OSMesaMakeCurrent, "ppuii", ctx, pixels, GL_UNSIGNED_BYTE, 64, 64))
    spy_die("OSMesaMakeCurrent failed");

  RECORDED(glViewport, "iiii", 1, 2, 30, 40);
  RECORDED(glEnable, "u", GL_BLEND);
  RECORDED(glBlendFunc, "uu", GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  RECORDED(glClearColor, "ffff", 0.25f, 0.5f, 0.75f, 1.0f);
  RECORDED(glEnable, "u", 0xBAD); /* GL_INVALID_ENUM, which only the program reads */
  RECORDED(glViewport, "iiii", 5, 6, 50, 60);
  RECORDED(glClear, "u", GL_COLOR_BUFFER_BIT);
  GLenum error = RECORDED0(glGetError);
  RECORDED0(glFinish);
  printf("first error: 0x%04x\n", (unsigned)error);
  printf("pixel: %u %u %u %u\n", pixels[0], pixels[1], pixels[2], pixels[3]);
  RECORDED(OSMesaDestroyContext, "p", ctx);
  return 0;
}
