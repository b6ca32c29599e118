/* glr_runtime.h - the C interface between the generated GLX entries and the runtime.
 *
 * Every GLX command has an exported entry (build/glremote/generated/glr_entries.c).
 * An entry calls glr_<command> where the runtime implements it; those are hidden,
 * weak symbols, so an unimplemented one is NULL at link time and the entry reports
 * it (once) and returns zero. */
#ifndef GLR_RUNTIME_H
#define GLR_RUNTIME_H

#define GLR_EXPORT __attribute__((visibility("default")))
#define GLR_HIDDEN_WEAK extern __attribute__((weak, visibility("hidden")))
/* How the runtime defines an implementation: hidden, found by the entry only. */
#define GLR_IMPL extern "C" __attribute__((visibility("hidden")))

#ifdef __cplusplus
extern "C" {
#endif

typedef void (*glr_proc)(void);

struct glr_command {
  const char *name;
  glr_proc entry;          /* the exported entry */
  glr_proc implementation; /* NULL: not implemented (glXGetProcAddress answers NULL) */
};

extern const struct glr_command glr_commands[]; /* sorted by name */
extern const unsigned glr_command_count;

/* An entry without an implementation was called: a warning, once per command. */
void glr_unimplemented(unsigned index);

#ifdef __cplusplus
}
#endif
#endif
