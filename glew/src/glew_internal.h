/* Internal interfaces between the loader's runtime modules. */
#ifndef GLEW_INTERNAL_H
#define GLEW_INTERNAL_H

#include <stddef.h>

#include "glew_tables.h"

#define GLEW_HIDDEN __attribute__((visibility("hidden")))

typedef void *(*glew_getproc_fn)(const char *name);

/* The context that is current on this thread, and how to reach its entry points. */
struct glew_platform {
  int kind;                 /* GLEW_PLATFORM_* */
  glew_getproc_fn getproc;  /* the platform's own getter */
};

/* platform.c */
GLEW_HIDDEN int glew_platform_detect(struct glew_platform *out);
GLEW_HIDDEN void *glew_platform_symbol(int kind, const char *name);
GLEW_HIDDEN const struct glew_platform *glew_current_platform(void);
GLEW_HIDDEN void glew_set_current_platform(const struct glew_platform *p);

/* units.c */
GLEW_HIDDEN const struct glew_unit *glew_find_unit(const char *name, size_t len);
static inline const char *glew_unit_name(const struct glew_unit *u) {
  return glew_names + u->name;
}
/* Marks each unit of `api` named in a space-separated list as reported. */
GLEW_HIDDEN void glew_mark_reported(unsigned char *reported, int api, const char *list);
GLEW_HIDDEN void glew_mark_one(unsigned char *reported, int api, const char *name, size_t len);

/* init.c: per unit, whether the driver reported it (NULL before glewInit) */
GLEW_HIDDEN const unsigned char *glew_reported_units(void);

/* resolve.c: fills the pointers of units and sets their flags */
GLEW_HIDDEN void glew_load_api(int api, glew_getproc_fn getproc, const unsigned char *reported,
                               int major, int minor, int core_profile);

#endif
