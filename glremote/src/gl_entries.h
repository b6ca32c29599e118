/* gl_entries.h - libglremote_gl.so: GL's entry points, for a back end whose contexts
 * are not current in libglvnd's dispatch (OSMesa makes them current in Mesa's own).
 *
 * A program linked against libGL calls libGL's entries, which dispatch through libglvnd
 * and would reach no OSMesa context. The launcher preloads this library after
 * libglremote.so, so that those calls bind to one generated entry per GL command
 * (build/glremote/generated/glr_gl_entries.c) instead, which calls the back end's
 * function; glremote's own GL functions (gl_overrides.h) still come first. */
#ifndef GLR_GL_ENTRIES_H
#define GLR_GL_ENTRIES_H

#include "glr_runtime.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Stored for a function the back end does not have: its entry does nothing, returns 0. */
extern void glr_gl_absent(void) __attribute__((visibility("hidden")));

/* The back end's function `name`, also stored in `slot` (glr_gl_absent where it has none,
 * with a warning, once). */
glr_proc glr_gl_resolve(const char *name, glr_proc *slot) __attribute__((visibility("hidden")));

/* Exported by libglremote.so: the back end's function `name` (glremote's own first). */
glr_proc glremote_gl_proc_address(const char *name);

#ifdef __cplusplus
}
#endif
#endif
