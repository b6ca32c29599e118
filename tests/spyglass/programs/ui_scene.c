/*
 * ui_scene [osmesa|egl|glx] [compat|core] [FRAMES]: frames for the --ui debugger to stop in,
 * on a SIZE x SIZE context (64, or as built: spy_ui_scene_256) of the platform and profile
 * asked (spy_contexts.h).
 *
 * Frame f (from 1): glViewport(0, 0, SIZE, SIZE), glClearColor((f * 10 % 256) / 255, 64 / 255,
 * 128 / 255, 1), glClear, in odd frames glEnable(0xBAD) (GL_INVALID_ENUM, for the program
 * itself to read),
 * glDrawArrays(GL_POINTS, 0, (f - 1) % 4 + 1) of points at the centre in red, and the frame's end
 * (glFinish, eglSwapBuffers or glXSwapBuffers). So a stop before frame f's glDrawArrays sees
 * every pixel in the clear colour, and in frames 1 to 4 `count == f` names the frame.
 *
 * First it makes the objects of make_objects() and prints what it put in them. After each
 * frame the program prints what it reads back itself: its first error, its
 * GL_PACK_ALIGNMENT (set to 2 at the start) and two pixels (a corner, the centre). A debugger
 * that left anything behind at a stop changes these lines.
 */
#define GL_GLEXT_PROTOTYPES
#define SPY_WITH_OSMESA
#include "spy_common.h"

#ifndef SIZE
#define SIZE 64
#endif
#include "spy_contexts.h"

#include <GL/glext.h>

static const char *const vertex_compat =
  "#version 120\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); gl_PointSize = 1.0; }\n";
static const char *const fragment_compat = "#version 120\nvoid main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n";
static const char *const vertex_core = "#version 450 core\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n";
/* Core: the red comes from a uniform block, so a stop can show a buffer in the types its block
   gives it. std140: tint at 0, scale at 16, alpha at 20, warp at 32 (2 columns of 3, each
   padded to 16 bytes), turn at 64 (row-major: 2 rows of 3, each padded to 16 bytes). */
static const char *const fragment_core =
  "#version 450 core\nlayout(std140, binding = 0) uniform Tint {\n"
  "  vec4 tint; float scale; int alpha; mat2x3 warp; layout(row_major) mat3x2 turn;\n};\n"
  "out vec4 colour;\n"
  "void main() { colour = vec4(tint.r * scale * warp[0][0] * turn[0][0], 0.0, 0.0, float(alpha)); }\n";

static GLuint shader(GLenum type, const char *source) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, NULL);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok)
    spy_die("a shader does not compile");
  return s;
}

/* Prints a shader's source on one line, its newlines as \n. */
static void print_source(const char *what, const char *source) {
  printf("%s:", what);
  for (const char *c = source; *c; ++c)
    fputs(*c == '\n' ? "\\n" : (char[]){*c, 0}, stdout);
  putchar('\n');
}

/*
 * The objects a stop shows, each printed as the program made it: a 4x4 texture made with
 * glCreateTextures and never bound, a framebuffer object with a colour and a depth
 * renderbuffer, cleared (its depth as the program reads it back), a vertex buffer that
 * attribute 0 reads as pairs of floats and (core) the uniform buffer of the block Tint. The framebuffer stays bound until the glBindFramebuffer
 * of 0 that ends this, where a test stops to look at them.
 */
/* A GL function from the platform's getter: libOSMesa exports no GL 4.5 functions, and
   libGL's would not reach an OSMesa context. */
static void (*gl_function(const char *platform, const char *name))(void) {
  void (*f)(void) = strcmp(platform, "egl") == 0   ? eglGetProcAddress(name)
                    : strcmp(platform, "glx") == 0 ? glXGetProcAddressARB((const GLubyte *)name)
                                                   : (void (*)(void))OSMesaGetProcAddress(name);
  if (!f)
    spy_die("no %s", name);
  return f;
}

static void make_objects(const char *platform, int core) {
  unsigned char texels[4 * 4 * 4];
  for (int i = 0; i < 16; ++i) {
    texels[i * 4 + 0] = (unsigned char)(i * 16);
    texels[i * 4 + 1] = (unsigned char)(255 - i * 16);
    texels[i * 4 + 2] = (unsigned char)(i * 3);
    texels[i * 4 + 3] = 255;
  }
  GLuint texture = 0;
  if (core) {  /* GL 4.5's direct state access: never bound */
    PFNGLCREATETEXTURESPROC create = (PFNGLCREATETEXTURESPROC)gl_function(platform, "glCreateTextures");
    PFNGLTEXTURESTORAGE2DPROC storage = (PFNGLTEXTURESTORAGE2DPROC)gl_function(platform, "glTextureStorage2D");
    PFNGLTEXTURESUBIMAGE2DPROC upload = (PFNGLTEXTURESUBIMAGE2DPROC)gl_function(platform, "glTextureSubImage2D");
    create(GL_TEXTURE_2D, 1, &texture);
    storage(texture, 1, GL_RGBA8, 4, 4);
    upload(texture, 0, 0, 0, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  } else {  /* GL 2.1: bound to be made, then unbound */
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  printf("texture %u:", texture);
  for (int i = 0; i < 64; ++i)
    printf("%02x", texels[i]);
  putchar('\n');

  GLuint framebuffer = 0, renderbuffers[2] = {0, 0};
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glGenRenderbuffers(2, renderbuffers);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, SIZE, SIZE);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, SIZE, SIZE);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, renderbuffers[1]);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    spy_die("the framebuffer object is not complete");
  glClearColor(51.0f / 255.0f, 102.0f / 255.0f, 204.0f / 255.0f, 1.0f);
  glClearDepth(0.25);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  float depth = -1.0f;
  glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &depth);
  printf("framebuffer %u: colour 51 102 204 255, depth %.9f\n", framebuffer, depth);

  static const float vertices[8] = {0.5f, -0.25f, 1.0f, 2.0f, -3.5f, 4.0f, 0.125f, 8.0f};
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, sizeof vertices, vertices, GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), NULL);
  glEnableVertexAttribArray(0);
  printf("buffer %u:", buffer);
  for (int i = 0; i < 8; ++i)
    printf(" %g", vertices[i]);
  putchar('\n');
  if (core) {  /* the fragment shader's block Tint at binding 0 */
    static const float warp[2][3] = {{1, 2, 3}, {4, 5, 6}};        /* [column][row] */
    static const float turn[3][2] = {{1, 7}, {8, 9}, {10, 11}};    /* [column][row] */
    struct { float tint[4]; float scale; int alpha; float pad[2]; float warp[2][4]; float turn[2][4]; } block = {
      {1.0f, 0.5f, 0.25f, 0.125f}, 1.0f, 1, {0, 0}, {{0}}, {{0}}};
    for (int c = 0; c < 2; ++c)
      for (int r = 0; r < 3; ++r)
        block.warp[c][r] = warp[c][r];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 2; ++r)
        block.turn[r][c] = turn[c][r];  /* row-major: a row's values side by side */
    GLuint name = 0;
    glGenBuffers(1, &name);
    glBindBuffer(GL_UNIFORM_BUFFER, name);
    glBufferData(GL_UNIFORM_BUFFER, sizeof block, &block, GL_STATIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, name);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
    printf("uniform buffer %u: tint %g %g %g %g, scale %g, alpha %d, warp", name, block.tint[0], block.tint[1],
           block.tint[2], block.tint[3], block.scale, block.alpha);
    for (int i = 0; i < 6; ++i)
      printf(" %g", warp[i / 3][i % 3]);  /* column by column, as GL lists a matrix */
    printf(", turn");
    for (int i = 0; i < 6; ++i)
      printf(" %g", turn[i / 2][i % 2]);
    putchar('\n');
  }
  /* A pixel pack buffer and a row length of its own across the stop: a debugger reading
     pixels must put both back. */
  GLuint pack = 0;
  glGenBuffers(1, &pack);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, pack);
  glPixelStorei(GL_PACK_ROW_LENGTH, 7);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  GLint bound = -1, row_length = -1;
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &bound);
  glGetIntegerv(GL_PACK_ROW_LENGTH, &row_length);
  printf("pixel pack buffer %s, row length %d\n", (GLuint)bound == pack ? "kept" : "changed", row_length);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
}

/* Core: the program's own debug output, printed; a debugger's refused queries must not
   reach it. */
static void APIENTRY on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                      const GLchar *message, const void *user) {
  (void)source; (void)severity; (void)length; (void)message; (void)user;
  printf("debug message: type 0x%04x id %u\n", type, id);
}

static void end_frame(const char *platform) {
  if (strcmp(platform, "egl") == 0)
    eglSwapBuffers(spy_surface.egl_display, spy_surface.egl_surface);
  else if (strcmp(platform, "glx") == 0)
    glXSwapBuffers(spy_surface.x_display, spy_surface.glx_pbuffer);
  else
    glFinish();
}

int main(int argc, char **argv) {
  spy_set_progname(argv[0]);
  const char *platform = argc > 1 ? argv[1] : "osmesa";
  const int core = argc > 2 && strcmp(argv[2], "core") == 0;
  const long frames = argc > 3 ? spy_count_arg(argv[3], "FRAMES") : 3;
  spy_make_context(platform, core);

  GLuint program = glCreateProgram();
  glAttachShader(program, shader(GL_VERTEX_SHADER, core ? vertex_core : vertex_compat));
  glAttachShader(program, shader(GL_FRAGMENT_SHADER, core ? fragment_core : fragment_compat));
  glLinkProgram(program);
  glUseProgram(program);
  print_source("vertex shader", core ? vertex_core : vertex_compat);
  print_source("fragment shader", core ? fragment_core : fragment_compat);
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  if (core) {
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, NULL);
    glEnable(GL_DEBUG_OUTPUT);
  }
  make_objects(platform, core);
  if (!core)
    glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);

  for (long f = 1; f <= frames; ++f) {
    glViewport(0, 0, SIZE, SIZE);
    glClearColor((float)(f * 10 % 256) / 255.0f, 64.0f / 255.0f, 128.0f / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (f % 2)  /* odd frames leave an error for the program to read; even ones none */
      glEnable(0xBAD);
    glDrawArrays(GL_POINTS, 0, (GLsizei)((f - 1) % 4 + 1));  /* within the buffer attribute 0 reads */
    GLenum error = glGetError(), more;
    while ((more = glGetError()) != GL_NO_ERROR)  /* any error beyond its own is printed too */
      printf("frame %ld: another error 0x%04x\n", f, more);
    GLint alignment = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &alignment);
    unsigned char corner[4] = {0}, centre[4] = {0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, corner);
    glReadPixels(SIZE / 2, SIZE / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    printf("frame %ld: error 0x%04x, pack alignment %d, corner %u %u %u %u, centre %u %u %u %u\n", f, error,
           alignment, corner[0], corner[1], corner[2], corner[3], centre[0], centre[1], centre[2], centre[3]);
    fflush(stdout);
    end_frame(platform);
  }
  return 0;
}
