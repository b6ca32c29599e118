/*
 * glewinfo: which OpenGL, GLX and EGL versions and extensions the current
 * driver supports, in GLEW's report format, with every entry point's status.
 */
#include <stdio.h>
#include <string.h>

#include "glew_internal.h"
#include "tool_args.h"

static const char *const tool = "glewinfo";

/* "NAME:" then the status in a fixed column, as GLEW's glewinfo prints it. */
static void print_status(const char *indent, const char *name, int column, const char *status) {
  int width = (int)(strlen(indent) + strlen(name) + 1);
  printf("%s%s:%*s%s\n", indent, name, width < column ? column - width : 1, "", status);
}

static void print_unit(const struct glew_unit *u, const unsigned char *reported) {
  size_t index = (size_t)(u - glew_units);
  int is_reported = u->is_feature ? *u->flag : (reported && reported[index]);
  const char *status = *u->flag ? "OK"
                       : is_reported ? "MISSING [reported by the driver, entry points missing]"
                                     : "MISSING";
  printf("\n");
  print_status("", glew_unit_name(u), 63, status);
  size_t underline = strlen(glew_unit_name(u)) + 1;
  for (size_t i = 0; i < underline; ++i)
    putchar('-');
  putchar('\n');
  for (unsigned j = 0; j < u->nall; ++j) {
    const struct glew_command *c = &glew_commands[glew_unit_commands[u->first + j]];
    print_status("  ", glew_names + c->name, 63, *c->slot ? "OK" : "MISSING");
  }
}

/* Versions in order first, then extensions by name, as GLEW lists them. */
static void print_api(int api, const unsigned char *reported) {
  for (int pass = 0; pass < 2; ++pass) {
    for (int major = 0; major <= 9; ++major)
      for (int minor = 0; minor <= 9; ++minor)
        for (unsigned i = 0; pass == 0 && i < glew_unit_count; ++i) {
          const struct glew_unit *u = &glew_units[i];
          if (u->api == api && u->is_feature && u->major == major && u->minor == minor)
            print_unit(u, reported);
        }
    for (unsigned i = 0; pass == 1 && i < glew_unit_count; ++i)
      if (glew_units[i].api == api && !glew_units[i].is_feature)
        print_unit(&glew_units[i], reported);
  }
}

int main(int argc, char **argv) {
  tool_args args;
  int exit_code;
  glctx *ctx = tool_start(tool, "Reports the OpenGL versions and extensions the driver supports, "
                          "and the status of each entry point.", argc, argv, &args, &exit_code);
  if (!ctx)
    return exit_code;
  typedef const GLubyte *(*get_string_fn)(GLenum);
  get_string_fn get_string = (get_string_fn)glewGetProcAddress("glGetString");
  glctx_platform platform = glctx_get_platform(ctx);

  printf("---------------------------\n");
  printf("    GLEW Extension Info\n");
  printf("---------------------------\n\n");
  printf("GLEW version %s\n", glewGetString(GLEW_VERSION));
  printf("Reporting capabilities of platform %s", glctx_platform_name(platform));
  if (platform == GLCTX_PLATFORM_GLX)
    printf(", display %s", args.context.display ? args.context.display : "$DISPLAY");
  if (args.context.visual >= 0)
    printf(", visual 0x%x", (unsigned)args.context.visual);
  printf("\n");
  printf("Running on a %s from %s\n", get_string(GL_RENDERER), get_string(GL_VENDOR));
  printf("OpenGL version %s is supported\n", get_string(GL_VERSION));

  const unsigned char *reported = glew_reported_units();
  print_api(GLEW_API_GL, reported);
  if (platform == GLCTX_PLATFORM_GLX)
    print_api(GLEW_API_GLX, reported);
  if (platform == GLCTX_PLATFORM_EGL)
    print_api(GLEW_API_EGL, reported);
  glctx_destroy(ctx);
  return 0;
}
