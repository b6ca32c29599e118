/* Compiled as C11 against the generated headers, the way a GLEW user builds. */
#define _GNU_SOURCE
#include <GL/glew.h>
#include <GL/glxew.h>
#include <GL/eglew.h>

#include <dlfcn.h>
#include <link.h>
#include <stdio.h>
#include <string.h>

#include "c_api_probe.h"
#include "glcontext.h"

/* Only the project's GL/glew.h defines these: the system's (GLEW 2.2) lacks them. */
#if !defined(GLEW_PLATFORM_OSMESA) || !defined(GLEW_ERROR_NO_CONTEXT)
#error "the system GL/glew.h was found before the generated one"
#endif

int probe_header_is_ours(void) { return GLEW_PLATFORM_OSMESA == 3; }

/* Where the libGLEW that the dynamic linker loaded for us lives. */
const char *probe_library_path(void) {
  static char path[4096];
  /* By its SONAME, which names a loaded object without a file-system search. */
  void *handle = dlopen("libGLEW.so.2.2", RTLD_LAZY | RTLD_NOLOAD);
  struct link_map *map = NULL;
  if (!handle || dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map)
    return "";
  snprintf(path, sizeof path, "%s", map->l_name);
  dlclose(handle);
  return path;
}

int probe_osmesa_init(struct probe_result *out) {
  memset(out, 0, sizeof *out);
  glctx_options o;
  glctx_default_options(&o);
  o.platform = GLCTX_PLATFORM_OSMESA;
  char err[200];
  glctx *ctx = glctx_create(&o, err, sizeof err);
  if (!ctx)
    return -1;
  out->status = (int)glewInit();
  out->platform = glewGetPlatform();
  /* Macros over freestanding pointers, and flags, as GLEW programs use them. */
  out->has_gen_buffers = glGenBuffers != NULL;
  out->version_2_0 = GLEW_VERSION_2_0;
  out->arb_vbo = GLEW_ARB_vertex_buffer_object;
  out->supported = glewIsSupported("GL_VERSION_2_0 GL_ARB_vertex_buffer_object");
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  out->buffer = (int)buffer;
  glDeleteBuffers(1, &buffer);
  glctx_destroy(ctx);
  return 0;
}
