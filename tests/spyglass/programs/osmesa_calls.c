/*
 * osmesa_calls: one call of each argument format the tracer must print, made
 * both through libOSMesa's exported gl* symbols (what a preload shim
 * interposes) and through OSMesaGetProcAddress pointers (what it must wrap
 * when it answers GetProcAddress). Every printed value is one the tracer
 * could disturb: the error the program itself reads back, returned ids and
 * query results. Nothing printed depends on the driver's version strings.
 * Every call is RECORDED, the program's own list that the trace must equal.
 */
#define SPY_WITH_OSMESA
#include "spy_common.h"

#include <GL/gl.h>
#include <GL/glext.h>

/* gl.h declares GL 1.0 functions but no pointer types for them. */
typedef void (APIENTRY *blend_func_fn)(GLenum sfactor, GLenum dfactor);

/*
 * AttribMask in gl.xml names 0x00000001-0x00080000, 0x20000000 and
 * 0xFFFFFFFF; 0x00800000 is no AttribMask bit (gl.xml uses that value only in
 * unrelated groups: GL_FONT_HEIGHT_BIT_NV, GL_MAT_EMISSION_BIT_PGI,
 * GL_STENCIL_BUFFER_BIT7_QCOM), so the tracer must print it as a leftover
 * number next to GL_CURRENT_BIT. GL ignores unknown attribute bits.
 */
#define UNNAMED_ATTRIB_BIT 0x00800000u

/* GLSL 1.10 with one line over 100 characters, to exercise truncation. */
static const char *const fragment_source =
  "#version 110\n"
  "void main() {\n"
  "  gl_FragColor = vec4(0.125, 0.25, 0.5, 1.0) * vec4(1.0, 1.0, 1.0, 1.0)"
  " + vec4(0.0, 0.0, 0.0, 0.0) * 0.5 + vec4(0.0625);\n"
  "}\n";

/* A NULL pointer is reported, not called. void (*)(void) is the type that
 * -Wcast-function-type lets convert to any other function pointer. */
typedef void (*generic_fn)(void);

static generic_fn proc(const char *name) {
  generic_fn p = (generic_fn)RECORDED(OSMesaGetProcAddress, "s", name);
  if (!p)
    spy_die("OSMesaGetProcAddress(\"%s\") returned NULL", name);
  return p;
}

int main(int argc, char **argv) {
  static unsigned char pixels[64 * 64 * 4];
  (void)argc;
  spy_set_progname(argv[0]);
  OSMesaContext ctx = spy_osmesa_context(pixels, 64, 64);
  if (!ctx)
    spy_die("cannot create a 64x64 OSMesa compat context");

  blend_func_fn blend_func = (blend_func_fn)proc("glBlendFunc");
  PFNGLCREATESHADERPROC create_shader = (PFNGLCREATESHADERPROC)proc("glCreateShader");
  PFNGLSHADERSOURCEPROC shader_source = (PFNGLSHADERSOURCEPROC)proc("glShaderSource");
  PFNGLCOMPILESHADERPROC compile_shader = (PFNGLCOMPILESHADERPROC)proc("glCompileShader");
  PFNGLGETSHADERIVPROC get_shaderiv = (PFNGLGETSHADERIVPROC)proc("glGetShaderiv");
  PFNGLDELETESHADERPROC delete_shader = (PFNGLDELETESHADERPROC)proc("glDeleteShader");
  PFNGLGENBUFFERSPROC gen_buffers = (PFNGLGENBUFFERSPROC)proc("glGenBuffers");
  PFNGLDELETEBUFFERSPROC delete_buffers = (PFNGLDELETEBUFFERSPROC)proc("glDeleteBuffers");

  /* Floats, a bitmask of two named bits, an enum, and immediate mode. */
  RECORDED(glClearColor, "ffff", 0.5f, 0.5f, 0.5f, 1.0f);
  RECORDED(glClear, "u", GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  RECORDED(glBegin, "u", GL_POINTS);
  RECORDED(glVertex2f, "ff", 0.25f, -0.5f);
  RECORDED0(glEnd);

  /* GL_ZERO shares the value 0 with GL_NONE, GL_FALSE, GL_POINTS... */
  RECORDED_AS("glBlendFunc", blend_func, "uu", GL_ZERO, GL_ONE_MINUS_SRC_ALPHA);
  RECORDED(glDrawBuffer, "u", GL_NONE);
  /* OSMesa starts on GL_FRONT (it is single-buffered), but Mesa accepts
   * GL_BACK without an error, which keeps glEnable(0)'s error the first. */
  RECORDED(glDrawBuffer, "u", GL_BACK);

  /* Booleans, then the all-bits mask and a mask with a bit no name covers. */
  RECORDED(glColorMask, "uuuu", GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
  RECORDED(glPushAttrib, "u", GL_ALL_ATTRIB_BITS);
  RECORDED0(glPopAttrib);
  RECORDED(glPushAttrib, "u", GL_CURRENT_BIT | UNNAMED_ATTRIB_BIT);
  RECORDED0(glPopAttrib);

  /* A tracer that polls glGetError must hand this error back to us. */
  RECORDED(glEnable, "u", 0);
  printf("glGetError after glEnable(0): 0x%04x\n", (unsigned)RECORDED0(glGetError));

  RECORDED(glEnable, "u", GL_BLEND);
  printf("glIsEnabled(GL_BLEND): %u\n", (unsigned)RECORDED(glIsEnabled, "u", GL_BLEND));
  printf("glGetString(GL_VENDOR) non-NULL: %s\n", RECORDED(glGetString, "u", GL_VENDOR) ? "yes" : "no");

  GLuint shader = RECORDED_AS("glCreateShader", create_shader, "u", GL_FRAGMENT_SHADER);
  printf("glCreateShader(GL_FRAGMENT_SHADER): %u\n", shader);
  RECORDED_AS("glShaderSource", shader_source, "uipp", shader, 1, &fragment_source, NULL);
  RECORDED_AS("glCompileShader", compile_shader, "u", shader);
  GLint compiled = 0;
  RECORDED_AS("glGetShaderiv", get_shaderiv, "uup", shader, GL_COMPILE_STATUS, &compiled);
  printf("GL_COMPILE_STATUS: %d\n", compiled);
  RECORDED_AS("glDeleteShader", delete_shader, "u", shader);

  GLuint buffer = 0;
  RECORDED_AS("glGenBuffers", gen_buffers, "ip", 1, &buffer);
  printf("glGenBuffers: %u\n", buffer);
  RECORDED_AS("glDeleteBuffers", delete_buffers, "ip", 1, &buffer);

  RECORDED0(glFinish);
  printf("final glGetError: 0x%04x\n", (unsigned)RECORDED0(glGetError));

  RECORDED(OSMesaDestroyContext, "p", ctx);
  return 0;
}
