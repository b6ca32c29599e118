/*
 * glcontext.h - create an OpenGL context on a platform chosen at run time.
 *
 * Platforms: GLX (an X display, e.g. Xvfb), EGL (surfaceless or device
 * platform) and OSMesa.  The implementation loads libX11, libGL/libGLX,
 * libEGL and libOSMesa with dlopen at run time; nothing here links against
 * them, so a program using this module only needs -ldl.
 *
 * This header includes no GL, EGL or X11 header (native handles are void*),
 * so it can be included next to the project's own GL/glew.h.
 *
 * X errors: glctx_create on GLX catches the errors of its own connection
 * while it makes the context (XESetWireToError), and never replaces the
 * process-wide Xlib error handler, which other threads may rely on.
 *
 * glcontext_bare.h makes bare contexts (many, shared, without drawables) on
 * the same platform files.
 */
#ifndef GLEW_TOOLS_GLCONTEXT_H
#define GLEW_TOOLS_GLCONTEXT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  GLCTX_PLATFORM_AUTO = 0,
  GLCTX_PLATFORM_GLX,
  GLCTX_PLATFORM_EGL,
  GLCTX_PLATFORM_OSMESA
} glctx_platform;

typedef enum {
  GLCTX_PROFILE_ANY = 0,
  GLCTX_PROFILE_COMPAT,
  GLCTX_PROFILE_CORE
} glctx_profile;

typedef struct glctx_options {
  glctx_platform platform; /* AUTO = glctx_default_platform(display) */
  int major, minor;        /* 0,0 = the platform's default context (legacy
                              create call); with profile CORE, 0,0 means
                              "3.2 or later" */
  glctx_profile profile;
  int debug, forward_compatible; /* context flags, 0/1 (ignored by OSMesa,
                                    which has no context flags) */
  const char *display;     /* GLX: X display name (NULL = $DISPLAY).
                              EGL: "surfaceless" (default when NULL) or
                              "device" (EGL_EXT_platform_device, first
                              device).  OSMesa: ignored. */
  int visual;              /* GLX only: GLX_FBCONFIG_ID (preferred) or
                              GLX_VISUAL_ID of the config to use; -1 = pick
                              a default RGBA config with depth */
  int width, height;       /* drawable size; 0 = 16x16 */
} glctx_options;

typedef struct glctx glctx;

/* AUTO, 0.0, ANY, no flags, display NULL, visual -1, 0x0 (= 16x16). */
void glctx_default_options(glctx_options *o);

/* Creates the context and makes it current on the calling thread.  On
 * failure returns NULL and writes one human-readable sentence (no newline)
 * into err (may be NULL), e.g. "GLX: cannot open display ':5'". */
glctx *glctx_create(const glctx_options *o, char *err, size_t errlen);

/* Releases the context if it is current on the calling thread, destroys
 * context, drawable and display, and unloads the libraries.  NULL is ok. */
void glctx_destroy(glctx *c);

glctx_platform glctx_get_platform(const glctx *c);

/* GLX: the X visual ID of the context's config (0 for a config without one).
 * -1 on other platforms. */
int glctx_visual_id(const glctx *c);

/* "glx", "egl", "osmesa", "auto" ("unknown" for anything else). */
const char *glctx_platform_name(glctx_platform p);

/* Accepts glx|egl|osmesa|auto (case-insensitive); 0 ok, -1 bad. */
int glctx_parse_platform(const char *s, glctx_platform *out);

/* GLX if an X display can be opened (display or $DISPLAY), else EGL if
 * libEGL loads and a surfaceless display initializes, else OSMesa. */
glctx_platform glctx_default_platform(const char *display);

/* Via glXGetProcAddressARB / eglGetProcAddress / OSMesaGetProcAddress.
 * The result is a function pointer stored in a void*. */
void *glctx_get_proc_address(const glctx *c, const char *name);

/* GLX: Display*, EGL: EGLDisplay, OSMesa: NULL. */
void *glctx_native_display(const glctx *c);

/* Make c current on the calling thread again (e.g. on another thread after
 * glctx_release_current on the first); 0 ok, -1 failure. */
int glctx_make_current(glctx *c);

/* Release c if it is current on the calling thread (no-op otherwise). */
void glctx_release_current(glctx *c);

/* For visualinfo: one entry per visual/config of a platform. */
typedef struct glctx_config_info {
  int id;  /* GLX: GLX_FBCONFIG_ID, EGL: EGL_CONFIG_ID,
              OSMesa: the OSMESA_* format constant */
  int red, green, blue, alpha, depth, stencil;
  int accum_red, accum_green, accum_blue, accum_alpha;
  int samples, double_buffer, stereo, aux_buffers, level;
  const char *kind; /* GLX: X visual class ("TrueColor", ...) or "pbuffer"
                       / "pixmap" for configs without a visual;
                       EGL: surface types ("window,pbuffer", ...);
                       OSMesa: format name ("RGBA", ...); or NULL */
} glctx_config_info;

/* Calls cb once per config with a filled struct (valid during the call
 * only).  p = AUTO means glctx_default_platform(display).  Returns the
 * number of configs, or -1 with a sentence in err. */
int glctx_enumerate_configs(glctx_platform p, const char *display,
                            void (*cb)(const glctx_config_info *, void *),
                            void *user, char *err, size_t errlen);

#ifdef __cplusplus
}
#endif

#endif /* GLEW_TOOLS_GLCONTEXT_H */
