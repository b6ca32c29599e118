/*
 * glcontext_bare.h - bare OpenGL contexts: many on one display of a platform, shared with
 * each other, with no drawable of their own, made current only when asked. For a program
 * whose drawables are its own framebuffer objects (glremote's back ends); glcontext.h's
 * glctx is one context with a drawable, current at once, for the loader's tools.
 *
 * The same platform files make both: a context is created in one place per platform.
 * Like glcontext.h, this links against no GL, EGL or X11 library and includes none of
 * their headers.
 */
#ifndef COMMON_GLCONTEXT_BARE_H
#define COMMON_GLCONTEXT_BARE_H

#include <stddef.h>

#include "context_request.h"
#include "glcontext.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct glctx_bare_display glctx_bare_display;
typedef struct glctx_bare_context glctx_bare_context;

/* Opens the platform's display (AUTO is not a platform here):
 *   EGL:    "surfaceless" (NULL), "device" (the first EGL device), or "gpu" (the first
 *           device that is not Mesa's software one, else the surfaceless platform);
 *   GLX:    an X display name (NULL: $DISPLAY), on a connection of its own whose X errors
 *           are dropped there and never reach the process's error handler; its contexts
 *           are current on one 1x1 pbuffer;
 *   OSMesa: ignored; its contexts are current on one 1x1 buffer nobody reads.
 * NULL and one sentence in err where it cannot. */
glctx_bare_display *glctx_bare_open(glctx_platform platform, const char *display, char *err, size_t n);

/* Destroys nothing of the contexts' (destroy them first) and closes the display. */
void glctx_bare_close(glctx_bare_display *d);

/* What the display is, for messages: "EGL device 0", "EGL surfaceless", "GLX on :1", "OSMesa". */
const char *glctx_bare_description(const glctx_bare_display *d);

/* A context for `request`, sharing objects with `share` (NULL: a new share group); not
 * current anywhere. NULL and one sentence in err where the platform cannot make it. */
glctx_bare_context *glctx_bare_create(glctx_bare_display *d, const context_request *request,
                                      glctx_bare_context *share, char *err, size_t n);

/* Makes c current on the calling thread; NULL releases the thread's context of d. 0 ok. */
int glctx_bare_make_current(glctx_bare_display *d, glctx_bare_context *c);

/* Destroys c, which must be current nowhere. NULL is ok. */
void glctx_bare_destroy(glctx_bare_display *d, glctx_bare_context *c);

/* A GL function of the platform's library, or NULL. */
void *glctx_bare_proc_address(glctx_bare_display *d, const char *name);

/* How both kinds of context look up the functions of the libraries they open (dlsym by
 * default). A process that interposes dlsym itself, as glremote does, passes the C
 * library's, so that its own entries never answer. Set it before the first context. */
void glctx_set_symbol_lookup(void *(*lookup)(void *handle, const char *name));

#ifdef __cplusplus
}
#endif

#endif /* COMMON_GLCONTEXT_BARE_H */
