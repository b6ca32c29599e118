/*
 * debug_callback: the program's own GL calls made from inside a GL call. A
 * synchronous KHR_debug callback runs inside glEnable(0), the call that
 * raises the error, and there calls glGetString and glIsEnabled itself. Those
 * are the program's calls (the tracer must trace them, once each, in order),
 * unlike the calls Mesa makes inside glFinish, which are the library's.
 */
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <GL/glext.h>

static int messages;

static void APIENTRY on_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                const GLchar *message, const void *user) {
  (void)source, (void)type, (void)id, (void)severity, (void)length, (void)message, (void)user;
  /* The last result is used after the call: a GL call as the callback's last
     act would compile to a tail call, whose return address is the library's
     (spyglass/README.md: such a call reads as the library's own). */
  (void)RECORDED(glGetString, "u", GL_RENDERER);
  messages += RECORDED(glIsEnabled, "u", GL_DEBUG_OUTPUT) ? 1 : 1000;
}

int main(int argc, char **argv) {
  static unsigned char pixels[16 * 16 * 4];
  (void)argc;
  spy_set_progname(argv[0]);
  OSMesaContext ctx = spy_osmesa_context(pixels, 16, 16);
  if (!ctx)
    spy_die("cannot create an OSMesa context");
  PFNGLDEBUGMESSAGECALLBACKPROC callback =
      (PFNGLDEBUGMESSAGECALLBACKPROC)RECORDED(OSMesaGetProcAddress, "s", "glDebugMessageCallback");
  if (!callback)
    spy_die("no glDebugMessageCallback");
  RECORDED(glEnable, "u", GL_DEBUG_OUTPUT);
  RECORDED(glEnable, "u", GL_DEBUG_OUTPUT_SYNCHRONOUS);
  RECORDED_AS("glDebugMessageCallback", callback, "pp", on_message, NULL);
  RECORDED(glEnable, "u", 0); /* GL_INVALID_ENUM: the callback runs inside */
  GLenum error = RECORDED0(glGetError);
  RECORDED0(glFinish);
  RECORDED(OSMesaDestroyContext, "p", ctx);
  printf("messages=%d error=0x%04x\n", messages, error);
  return messages > 0 ? 0 : 1;
}
