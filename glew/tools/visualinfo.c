/*
 * visualinfo: the visuals (GLX), configs (EGL) or formats (OSMesa) of a
 * platform as one table, with the driver's strings, as GLEW's visualinfo.
 */
#include <stdio.h>

#include "glew_internal.h"
#include "tool_args.h"

static const char *const tool = "visualinfo";

static const char *yes_no(int v) { return v ? "y" : "."; }

static void print_config(const glctx_config_info *c, void *user) {
  (void)user;
  printf("0x%04x %2d %2d %2d %2d %2d | %2d %2d %2d %2d %2d |  %s  %s %2d %2d | %s\n", (unsigned)c->id,
         c->red + c->green + c->blue + c->alpha, c->red, c->green, c->blue, c->alpha, c->depth,
         c->stencil, c->accum_red + c->accum_green + c->accum_blue + c->accum_alpha, c->samples,
         c->level, yes_no(c->double_buffer), yes_no(c->stereo), c->aux_buffers, 0,
         c->kind ? c->kind : "");
}

int main(int argc, char **argv) {
  tool_args args;
  int exit_code;
  glctx *ctx = tool_start(tool, "Lists the visuals, configs or formats of a platform and the "
                          "driver's OpenGL strings.", argc, argv, &args, &exit_code);
  if (!ctx)
    return exit_code;
  typedef const GLubyte *(*get_string_fn)(GLenum);
  get_string_fn get_string = (get_string_fn)glewGetProcAddress("glGetString");
  glctx_platform platform = glctx_get_platform(ctx);
  printf("Platform: %s\n", glctx_platform_name(platform));
  printf("OpenGL vendor string: %s\n", get_string(GL_VENDOR));
  printf("OpenGL renderer string: %s\n", get_string(GL_RENDERER));
  printf("OpenGL version string: %s\n", get_string(GL_VERSION));
  if (get_string(GL_SHADING_LANGUAGE_VERSION))
    printf("OpenGL shading language version string: %s\n", get_string(GL_SHADING_LANGUAGE_VERSION));
  printf("\n");

  printf("   id  rgba  r  g  b  a | dp st ac ms lv | db st ax    | kind\n");
  printf("-----------------------------------------------------------------\n");
  char err[256] = "";
  int count = glctx_enumerate_configs(platform, args.context.display, print_config, NULL, err, sizeof err);
  glctx_destroy(ctx);
  if (count < 0) {
    fprintf(stderr, "%s: error: %s configs: %s\n", tool, glctx_platform_name(platform), err);
    return 1;
  }
  printf("%d %s\n", count, platform == GLCTX_PLATFORM_GLX ? "FBConfigs" : "configs");
  return 0;
}
