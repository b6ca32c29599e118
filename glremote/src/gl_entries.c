/* gl_entries.c - how libglremote_gl.so's generated entries find the back end's functions. */
#include "gl_entries.h"

#include <stdio.h>

/* libglremote.so checks for this marker before it starts a back end that needs the entries. */
GLR_EXPORT const int glremote_gl_entry_points = 1;

void glr_gl_absent(void) {}

glr_proc glr_gl_resolve(const char *name, glr_proc *slot) {
    glr_proc proc = glremote_gl_proc_address(name);
    if (!proc) {
        fprintf(stderr, "glremote: warning: the back end has no %s; it does nothing and returns 0\n", name);
        proc = glr_gl_absent;
    }
    __atomic_store_n(slot, proc, __ATOMIC_RELEASE);
    return proc;
}
