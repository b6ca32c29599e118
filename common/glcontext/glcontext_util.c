/*
 * glcontext_util.c - what the platforms share: allocation, the request, glGetError, errors,
 * extension lists and loading libraries with dlopen. See glcontext_internal.h.
 */
#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include "glcontext_internal.h"

#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void *glctx_alloc(size_t size, const glctx_platform_ops *ops, glctx_platform platform, const glctx_options *o)
{
  glctx *c = calloc(1, size);
  if (!c) return NULL;
  c->ops = ops;
  c->platform = platform;
  c->width = o->width > 0 ? o->width : 16;
  c->height = o->height > 0 ? o->height : 16;
  return c;
}

context_request glctx_asked(const glctx_options *o)
{
  context_request r;
  r.major = o->major > 0 ? o->major : 0;
  r.minor = o->major > 0 && o->minor > 0 ? o->minor : 0;
  r.profile = o->profile == GLCTX_PROFILE_CORE ? CONTEXT_PROFILE_CORE
            : o->profile == GLCTX_PROFILE_COMPAT ? CONTEXT_PROFILE_COMPAT
            : CONTEXT_PROFILE_ANY;
  r.debug = o->debug != 0;
  r.forward_compatible = o->forward_compatible != 0;
  return r;
}

context_request glctx_effective(const glctx_options *o)
{
  context_request r = glctx_asked(o);
  if (r.major == 0 && r.profile == CONTEXT_PROFILE_CORE) {
    r.major = 3;
    r.minor = 2;
  }
  return r;
}

void glctx_fetch_get_error(glctx *c)
{
  void *p = glctx_get_proc_address(c, "glGetError");
  int i;
  memcpy(&c->GetError, &p, sizeof p);
  for (i = 0; c->GetError && i < 64 && c->GetError() != 0; ++i)
    ;
}

void glctx_unload(void **lib)
{
  *lib = NULL;
}

void glctx_set_err(char *err, size_t len, const char *fmt, ...)
{
  va_list ap;
  if (!err || len == 0) return;
  va_start(ap, fmt);
  vsnprintf(err, len, fmt, ap);
  va_end(ap);
}

int glctx_has_ext(const char *list, const char *name)
{
  size_t n = strlen(name);
  const char *p = list;
  if (!list || n == 0) return 0;
  while ((p = strstr(p, name)) != NULL) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
      return 1;
    p += n;
  }
  return 0;
}

void *glctx_open_first(const char *const *names, const char **opened,
                        char *why, size_t whylen)
{
  int i;
  if (why && whylen) why[0] = '\0';
  for (i = 0; names[i]; ++i) {
    void *h = dlopen(names[i], RTLD_NOW | RTLD_LOCAL);
    if (h) {
      if (opened) *opened = names[i];
      return h;
    }
    {
      const char *e = dlerror(); /* also clears the pending error */
      if (i == 0 && why && whylen) snprintf(why, whylen, "%s", e ? e : "unknown error");
    }
  }
  return NULL;
}

static void *(*symbol_lookup)(void *, const char *) = dlsym;

void glctx_set_symbol_lookup(void *(*lookup)(void *handle, const char *name))
{
  symbol_lookup = lookup ? lookup : dlsym;
}

void *glctx_lookup(void *lib, const char *name)
{
  return symbol_lookup(lib, name);
}

int glctx_load_sym(void *lib, const char *name, void *dst, size_t sz)
{
  void *p = glctx_lookup(lib, name);
  if (!p) return -1;
  memcpy(dst, &p, sz);
  return 0;
}

int glctx_load_required(void **lib, const char *const *names, const char **libname,
                         const glctx_required_sym *req, size_t count, void *api,
                         const char *platform, char *err, size_t n)
{
  char why[256];
  size_t i;
  *lib = glctx_open_first(names, libname, why, sizeof why);
  if (!*lib) {
    glctx_set_err(err, n, "%s: %s not found: %s", platform, names[0], why);
    return -1;
  }
  for (i = 0; i < count; ++i) {
    if (glctx_load_sym(*lib, req[i].name, (char *)api + req[i].off, sizeof(void (*)(void)))) {
      glctx_set_err(err, n, "%s: %s does not export %s", platform, *libname, req[i].name);
      glctx_unload(lib);
      return -1;
    }
  }
  return 0;
}
