/*
 * ui_scene [osmesa|egl|glx] [compat|core] [FRAMES]: frames for the --ui debugger to stop in,
 * on a 64 x 64 context of the platform and profile asked (spy_contexts.h).
 *
 * Frame f (from 1): glViewport(0, 0, 64, 64), glClearColor((f * 10 % 256) / 255, 64 / 255,
 * 128 / 255, 1), glClear, glEnable(0xBAD) (GL_INVALID_ENUM, for the program itself to read),
 * glDrawArrays(GL_POINTS, 0, f) of a point at the centre in red, and the frame's end
 * (glFinish, eglSwapBuffers or glXSwapBuffers). So a stop before frame f's glDrawArrays sees
 * every pixel in the clear colour, and `count == f` names the frame.
 *
 * After each frame the program prints what it reads back itself: its first error, its
 * GL_PACK_ALIGNMENT (set to 2 at the start) and two pixels (a corner, the centre). A debugger
 * that left anything behind at a stop changes these lines.
 */
#define GL_GLEXT_PROTOTYPES
#define SPY_WITH_OSMESA
#include "spy_common.h"

#define SIZE 64
#include "spy_contexts.h"

#include <GL/glext.h>

static const char *const vertex_compat =
  "#version 120\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); gl_PointSize = 1.0; }\n";
static const char *const fragment_compat = "#version 120\nvoid main() { gl_FragColor = vec4(1.0, 0.0, 0.0, 1.0); }\n";
static const char *const vertex_core = "#version 450 core\nvoid main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n";
static const char *const fragment_core =
  "#version 450 core\nout vec4 colour;\nvoid main() { colour = vec4(1.0, 0.0, 0.0, 1.0); }\n";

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
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  if (!core)
    glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glPixelStorei(GL_PACK_ALIGNMENT, 2);

  for (long f = 1; f <= frames; ++f) {
    glViewport(0, 0, SIZE, SIZE);
    glClearColor((float)(f * 10 % 256) / 255.0f, 64.0f / 255.0f, 128.0f / 255.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(0xBAD);
    glDrawArrays(GL_POINTS, 0, (GLsizei)f);
    GLenum error = glGetError();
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
