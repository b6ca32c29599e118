/*
 * glewinfo: which OpenGL, GLX and EGL versions and extensions the current
 * driver supports, in GLEW's report format, with every entry point's status.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glew_internal.h"
#include "tool_args.h"

static const char *const tool = "glewinfo";

/* GLEW 2.2's glewinfo prints GL from version 1.1 and GLX from 1.2; EGL is
   ours, and every version of it is printed. */
static int listed(const struct glew_unit *u) {
  if (!u->is_feature)
    return 1;
  int first = u->api == GLEW_API_GL ? 11 : u->api == GLEW_API_GLX ? 12 : 10;
  return u->major * 10 + u->minor >= first;
}

/* Spaces after "NAME:" so that the status starts where GLEW's glewinfo puts it. */
static int padding(const char *name, int width) {
  int len = (int)strlen(name);
  return len <= width ? width - len : 1;
}

/* A section's line as GLEW's glewinfo prints it: the flag, then in brackets
   glewIsSupported and the extension string (glewGetExtension), each only
   where it disagrees with the flag. A reported extension with an entry point
   missing reads "MISSING [OK]". */
static void print_section(const char *name, GLboolean flag, GLboolean supported, GLboolean in_string) {
  printf("\n%s:%*s%s ", name, padding(name, 62), "", flag ? "OK" : "MISSING");
  if (supported != flag)
    printf("[%s] ", supported ? "OK" : "MISSING");
  if (in_string != flag)
    printf("[%s]", in_string ? "OK" : "MISSING");
  printf("\n");
  for (size_t i = 0; i < strlen(name) + 1; ++i)
    putchar('-');
  putchar('\n');
}

static int by_name(const void *a, const void *b) {
  return strcmp(glew_names + (*(const struct glew_command *const *)a)->name,
                glew_names + (*(const struct glew_command *const *)b)->name);
}

/* The unit's entry points in ASCII order, each OK when its pointer is loaded. */
static void print_entry_points(const struct glew_unit *u) {
  const struct glew_command *sorted[u->nall ? u->nall : 1];
  for (unsigned j = 0; j < u->nall; ++j)
    sorted[j] = &glew_commands[glew_unit_commands[u->first + j]];
  qsort(sorted, u->nall, sizeof sorted[0], by_name);
  for (unsigned j = 0; j < u->nall; ++j) {
    const char *name = glew_names + sorted[j]->name;
    printf("  %s:%*s%s\n", name, padding(name, 60), "", *sorted[j]->slot ? "OK" : "MISSING");
  }
}

static void print_unit(const struct glew_unit *u) {
  const char *name = glew_unit_name(u);
  GLboolean flag = *u->flag;
  /* A version is never in the extension string; GLEW's glewinfo passes its flag thrice. */
  GLboolean supported = u->is_feature ? flag : glewIsSupported(name);
  GLboolean in_string = u->is_feature                ? flag
                        : u->api == GLEW_API_GL  ? glewGetExtension(name)
                        : u->api == GLEW_API_GLX ? glxewGetExtension(name)
                                                 : eglewGetExtension(name);
  print_section(name, flag, supported, in_string);
  if (flag || supported || in_string || glewExperimental)
    print_entry_points(u);
}

/* Versions in order first, then extensions by name, as GLEW lists them. */
static void print_api(int api) {
  for (int major = 0; major <= 9; ++major)
    for (int minor = 0; minor <= 9; ++minor)
      for (unsigned i = 0; i < glew_unit_count; ++i) {
        const struct glew_unit *u = &glew_units[i];
        if (u->api == api && u->is_feature && u->major == major && u->minor == minor && listed(u))
          print_unit(u);
      }
  for (unsigned i = 0; i < glew_unit_count; ++i)
    if (glew_units[i].api == api && !glew_units[i].is_feature)
      print_unit(&glew_units[i]);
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
  if (platform == GLCTX_PLATFORM_GLX) /* GLEW's line: the -display given, and the X visual used */
    printf("Reporting capabilities of display %s, visual 0x%x\n",
           args.context.display ? args.context.display : "", (unsigned)glctx_visual_id(ctx));
  else
    printf("Reporting capabilities of platform %s\n", glctx_platform_name(platform));
  printf("Running on a %s from %s\n", get_string(GL_RENDERER), get_string(GL_VENDOR));
  printf("OpenGL version %s is supported\n", get_string(GL_VERSION));

  print_api(GLEW_API_GL);
  if (platform == GLCTX_PLATFORM_GLX)
    print_api(GLEW_API_GLX);
  if (platform == GLCTX_PLATFORM_EGL)
    print_api(GLEW_API_EGL);
  glctx_destroy(ctx);
  return 0;
}
