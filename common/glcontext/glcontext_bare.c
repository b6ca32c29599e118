/*
 * glcontext_bare.c - the API of glcontext_bare.h, each call handed to the platform's file
 * through its glctx_platform_ops (glcontext_internal.h).
 */
#include "glcontext_internal.h"

glctx_bare_display *glctx_bare_open(glctx_platform platform, const char *display, char *err, size_t n)
{
  const glctx_platform_ops *ops = glctx_platform_ops_of(platform);
  glctx_bare_display *d;
  if (err && n) err[0] = '\0';
  if (!ops) {
    glctx_set_err(err, n, "glcontext: bare contexts need a platform (glx, egl or osmesa), not %s",
                  glctx_platform_name(platform));
    return NULL;
  }
  d = ops->bare_open(display, err, n);
  if (d) d->ops = ops;
  return d;
}

void glctx_bare_close(glctx_bare_display *d)
{
  if (d) d->ops->bare_close(d);
}

const char *glctx_bare_description(const glctx_bare_display *d)
{
  return d ? d->description : "";
}

glctx_bare_context *glctx_bare_create(glctx_bare_display *d, const context_request *request,
                                      glctx_bare_context *share, char *err, size_t n)
{
  const context_request none = {0, 0, CONTEXT_PROFILE_ANY, 0, 0};
  char what[128];
  if (err && n) err[0] = '\0';
  if (!request) request = &none;
  context_request_describe(request, what, sizeof what);
  return d->ops->bare_create(d, request, what, share, err, n);
}

int glctx_bare_make_current(glctx_bare_display *d, glctx_bare_context *c)
{
  return d->ops->bare_make_current(d, c);
}

void glctx_bare_destroy(glctx_bare_display *d, glctx_bare_context *c)
{
  if (c) d->ops->bare_destroy(d, c);
}

void *glctx_bare_proc_address(glctx_bare_display *d, const char *name)
{
  return name ? d->ops->bare_proc_address(d, name) : NULL;
}
