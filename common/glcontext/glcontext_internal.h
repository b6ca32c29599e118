/*
 * glcontext_internal.h - what glcontext.c and its three platform files share: one small
 * interface (glctx_platform_ops) that each platform implements in its own file
 * (glcontext_osmesa.c, glcontext_egl.c, glcontext_glx.c), the start every platform's
 * context shares, and the helpers that load libraries and report errors.
 */
#ifndef COMMON_GLCONTEXT_INTERNAL_H
#define COMMON_GLCONTEXT_INTERNAL_H

#include <stddef.h>

#include "context_request.h"
#include "glcontext.h"
#include "glcontext_bare.h"

#define GLCTX_HIDDEN __attribute__((visibility("hidden")))

typedef void (*glctx_voidfn)(void);
typedef unsigned int glctx_glenum;

/* What every platform's context starts with; glctx_destroy frees it. */
struct glctx {
  const struct glctx_platform_ops *ops;
  glctx_platform platform;
  int width, height;
  glctx_glenum (*GetError)(void);
};

/* One platform. */
typedef struct glctx_platform_ops {
  /* Whether the platform can start here, for glctx_default_platform (display: X or EGL). */
  int (*available)(const char *display);
  /* A new context, current on the calling thread; NULL and one sentence in err. */
  glctx *(*create)(const glctx_options *o, char *err, size_t n);
  int (*make_current)(glctx *c);
  void (*release)(glctx *c); /* if current on the calling thread */
  void (*destroy)(glctx *c); /* everything but the memory of c itself */
  void *(*proc_address)(const glctx *c, const char *name);
  void *(*native_display)(const glctx *c);
  int (*visual_id)(const glctx *c);
  int (*enumerate)(const char *display, void (*cb)(const glctx_config_info *, void *), void *user,
                   char *err, size_t n);
  /* Bare contexts (glcontext_bare.h), made by the same code as the platform's glctx. */
  glctx_bare_display *(*bare_open)(const char *display, char *err, size_t n);
  void (*bare_close)(glctx_bare_display *d);
  /* `what`: the request described, for errors. */
  glctx_bare_context *(*bare_create)(glctx_bare_display *d, const context_request *request, const char *what,
                                     glctx_bare_context *share, char *err, size_t n);
  int (*bare_make_current)(glctx_bare_display *d, glctx_bare_context *c);
  void (*bare_destroy)(glctx_bare_display *d, glctx_bare_context *c);
  void *(*bare_proc_address)(glctx_bare_display *d, const char *name);
} glctx_platform_ops;

/* What every platform's bare display starts with; bare_close frees it. */
struct glctx_bare_display {
  const glctx_platform_ops *ops;
  char description[64];
};

/* The lookup glctx_set_symbol_lookup set: dlsym unless a process asked for another. */
GLCTX_HIDDEN void *glctx_lookup(void *lib, const char *name);

GLCTX_HIDDEN extern const glctx_platform_ops glctx_osmesa_ops, glctx_egl_ops, glctx_glx_ops;
/* The ops of GLX, EGL or OSMesa; NULL for AUTO or anything else. */
GLCTX_HIDDEN const glctx_platform_ops *glctx_platform_ops_of(glctx_platform p);

/* A new context of `size` bytes (a platform's struct, which starts with a glctx). */
GLCTX_HIDDEN void *glctx_alloc(size_t size, const glctx_platform_ops *ops, glctx_platform platform,
                               const glctx_options *o);

/* The request as the options make it, and as it is asked of the platform: CORE without a
 * version means 3.2 (the first version with profiles; implementations return the newest
 * compatible one). */
GLCTX_HIDDEN context_request glctx_asked(const glctx_options *o);
GLCTX_HIDDEN context_request glctx_effective(const glctx_options *o);

/* The context's glGetError, with the errors of its set-up drained; NULL where it has none. */
GLCTX_HIDDEN void glctx_fetch_get_error(glctx *c);

GLCTX_HIDDEN void glctx_set_err(char *err, size_t len, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
/* Word match of name in a space separated extension list. */
GLCTX_HIDDEN int glctx_has_ext(const char *list, const char *name);

/* dlopen the first library of names that loads; *why gets the first dlerror() when none does. */
GLCTX_HIDDEN void *glctx_open_first(const char *const *names, const char **opened, char *why, size_t whylen);
/* Store dlsym(lib, name) into the function pointer at dst (size sz); -1 where it is missing. */
GLCTX_HIDDEN int glctx_load_sym(void *lib, const char *name, void *dst, size_t sz);
#define LOADSYM(lib, dst, name) glctx_load_sym((lib), (name), (void *)&(dst), sizeof(dst))

/* A required entry point of a library: its name and where it goes in the api struct. */
typedef struct { const char *name; size_t off; } glctx_required_sym;
/* Opens the first of `names` and fills every required symbol of `api`, or fails with
 * "<platform>: <library> ..." and leaves nothing open. */
GLCTX_HIDDEN int glctx_load_required(void **lib, const char *const *names, const char **libname,
                                     const glctx_required_sym *req, size_t count, void *api,
                                     const char *platform, char *err, size_t n);
/* GL libraries stay loaded once opened: drivers keep global state and exit handlers that do
 * not expect to be unloaded, and leak checkers can only name (and so suppress) a driver's
 * own leaks while it is still mapped. */
GLCTX_HIDDEN void glctx_unload(void **lib);

#endif /* COMMON_GLCONTEXT_INTERNAL_H */
