/*
 * With glewExperimental, how many extensions does a loader mark supported
 * that the driver does not report? Prints
 * "<loader> <platform> experimental=0|1 reported=N supported=N unreported_but_true=N".
 * The extension names come from a file (one per line), the registry's list.
 */
#include <GL/glew.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "glcontext.h"

#ifndef LOADER_NAME
#define LOADER_NAME "unknown"
#endif

int main(int argc, char **argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: %s glx|egl|osmesa 0|1 NAMES_FILE\n", argv[0]);
    return 2;
  }
  glctx_options o;
  glctx_default_options(&o);
  char err[256];
  glctx *ctx = glctx_parse_platform(argv[1], &o.platform) ? NULL : glctx_create(&o, err, sizeof err);
  FILE *names = fopen(argv[3], "r");
  if (!ctx || !names) {
    fprintf(stderr, "experimental_flags: error: %s: cannot create the context or read names\n", argv[1]);
    return 1;
  }
  glewExperimental = atoi(argv[2]) ? GL_TRUE : GL_FALSE;
  if (glewInit() != GLEW_OK)
    return 1;
  typedef void (*get_integerv_fn)(GLenum, GLint *);
  typedef const GLubyte *(*get_stringi_fn)(GLenum, GLuint);
  get_integerv_fn get_integerv = (get_integerv_fn)glctx_get_proc_address(ctx, "glGetIntegerv");
  get_stringi_fn get_stringi = (get_stringi_fn)glctx_get_proc_address(ctx, "glGetStringi");
  GLint reported = 0;
  get_integerv(GL_NUM_EXTENSIONS, &reported);
  char name[128];
  int supported = 0, unreported_but_true = 0;
  while (fscanf(names, "%127s", name) == 1) {
    if (!glewIsSupported(name))
      continue;
    ++supported;
    int is_reported = 0;
    for (GLint i = 0; i < reported && !is_reported; ++i)
      is_reported = !strcmp((const char *)get_stringi(GL_EXTENSIONS, (GLuint)i), name);
    unreported_but_true += !is_reported;
  }
  printf("%s %s experimental=%d reported=%d supported=%d unreported_but_true=%d\n", LOADER_NAME,
         argv[1], glewExperimental, reported, supported, unreported_but_true);
  fclose(names);
  glctx_destroy(ctx);
  return 0;
}
