/*
 * glcontext.c - run-time selectable OpenGL context creation (GLX, EGL, OSMesa) for the
 * tools, tests and benchmarks: the public API of glcontext.h, each call handed to the
 * platform's file (glcontext_glx.c, glcontext_egl.c, glcontext_osmesa.c) through its
 * glctx_platform_ops (glcontext_internal.h).
 *
 * Nothing here links against libGL, libEGL, libOSMesa or libX11: every entry point is
 * looked up with dlsym in a library opened with RTLD_NOW | RTLD_LOCAL (never RTLD_GLOBAL,
 * since libOSMesa and libGL both export gl* symbols and must not interpose each other). The
 * system headers are included for types and constants only.
 */
#include "glcontext_internal.h"

#include <stdlib.h>
#include <string.h>

void glctx_default_options(glctx_options *o)
{
  if (!o) return;
  memset(o, 0, sizeof *o);
  o->platform = GLCTX_PLATFORM_AUTO;
  o->profile = GLCTX_PROFILE_ANY;
  o->display = NULL;
  o->visual = -1;
}

const char *glctx_platform_name(glctx_platform p)
{
  switch (p) {
  case GLCTX_PLATFORM_AUTO: return "auto";
  case GLCTX_PLATFORM_GLX: return "glx";
  case GLCTX_PLATFORM_EGL: return "egl";
  case GLCTX_PLATFORM_OSMESA: return "osmesa";
  default: return "unknown";
  }
}

static int ieq(const char *a, const char *b)
{
  for (; *a && *b; ++a, ++b) {
    char x = *a, y = *b;
    if (x >= 'A' && x <= 'Z') x = (char)(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = (char)(y - 'A' + 'a');
    if (x != y) return 0;
  }
  return *a == *b;
}

int glctx_parse_platform(const char *s, glctx_platform *out)
{
  static const glctx_platform all[] = {
    GLCTX_PLATFORM_AUTO, GLCTX_PLATFORM_GLX, GLCTX_PLATFORM_EGL, GLCTX_PLATFORM_OSMESA
  };
  size_t i;
  if (!s) return -1;
  for (i = 0; i < sizeof all / sizeof all[0]; ++i) {
    if (ieq(s, glctx_platform_name(all[i]))) {
      if (out) *out = all[i];
      return 0;
    }
  }
  return -1;
}

glctx_platform glctx_default_platform(const char *display)
{
  if (glctx_glx_ops.available(display)) return GLCTX_PLATFORM_GLX;
  if (glctx_egl_ops.available(display)) return GLCTX_PLATFORM_EGL;
  return GLCTX_PLATFORM_OSMESA;
}

const glctx_platform_ops *glctx_platform_ops_of(glctx_platform p)
{
  switch (p) {
  case GLCTX_PLATFORM_GLX: return &glctx_glx_ops;
  case GLCTX_PLATFORM_EGL: return &glctx_egl_ops;
  case GLCTX_PLATFORM_OSMESA: return &glctx_osmesa_ops;
  default: return NULL;
  }
}

/* AUTO resolution; an X display name is no EGL display name, so EGL chosen
 * automatically uses its default (surfaceless) unless "device" was given. */
static glctx_platform resolve(glctx_platform p, const char *display, const char **egl_display)
{
  *egl_display = display;
  if (p != GLCTX_PLATFORM_AUTO) return p;
  p = glctx_default_platform(display);
  if (p == GLCTX_PLATFORM_EGL && !(display && strcmp(display, "device") == 0))
    *egl_display = NULL;
  return p;
}

glctx *glctx_create(const glctx_options *o, char *err, size_t errlen)
{
  glctx_options def;
  const char *egl_display;
  const glctx_platform_ops *ops;
  if (err && errlen) err[0] = '\0';
  if (!o) {
    glctx_default_options(&def);
    o = &def;
  }
  ops = glctx_platform_ops_of(resolve(o->platform, o->display, &egl_display));
  if (!ops) {
    glctx_set_err(err, errlen, "glcontext: unknown platform %d", (int)o->platform);
    return NULL;
  }
  if (ops == &glctx_egl_ops && egl_display != o->display) {
    def = *o;
    def.display = egl_display;
    o = &def;
  }
  return ops->create(o, err, errlen);
}

void glctx_destroy(glctx *c)
{
  if (!c) return;
  c->ops->destroy(c);
  free(c);
}

glctx_platform glctx_get_platform(const glctx *c)
{
  return c ? c->platform : GLCTX_PLATFORM_AUTO;
}

int glctx_visual_id(const glctx *c)
{
  return c ? c->ops->visual_id(c) : -1;
}

void *glctx_get_proc_address(const glctx *c, const char *name)
{
  return c && name ? c->ops->proc_address(c, name) : NULL;
}

void *glctx_native_display(const glctx *c)
{
  return c ? c->ops->native_display(c) : NULL;
}

int glctx_make_current(glctx *c)
{
  return c ? c->ops->make_current(c) : -1;
}

void glctx_release_current(glctx *c)
{
  if (c) c->ops->release(c);
}

int glctx_enumerate_configs(glctx_platform p, const char *display,
                            void (*cb)(const glctx_config_info *, void *),
                            void *user, char *err, size_t errlen)
{
  const char *egl_display;
  const glctx_platform_ops *ops;
  if (err && errlen) err[0] = '\0';
  ops = glctx_platform_ops_of(resolve(p, display, &egl_display));
  if (!ops) {
    glctx_set_err(err, errlen, "glcontext: unknown platform %d", (int)p);
    return -1;
  }
  return ops->enumerate(ops == &glctx_egl_ops ? egl_display : display, cb, user, err, errlen);
}