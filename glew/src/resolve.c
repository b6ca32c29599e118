/*
 * Fills the entry points of the versions and extensions a context supports,
 * and sets each flag only when the context reports the version or extension
 * AND every entry point it needs resolved: no false positives.
 */
#include <stdlib.h>
#include <string.h>

#include "glew_internal.h"

/*
 * Entry points from glXGetProcAddress, eglGetProcAddress and
 * OSMesaGetProcAddress do not depend on the context, so a name is asked of a
 * getter once per process; a later glewInit (a new context) reuses the answer.
 */
static glew_getproc_fn cache_owner[3];
static void **cached;
static unsigned char *asked;

static void *lookup(glew_getproc_fn getproc, unsigned k) {
  if (!cached)
    return getproc(glew_names + glew_commands[k].name);
  if (!asked[k]) {
    cached[k] = getproc(glew_names + glew_commands[k].name);
    asked[k] = 1;
  }
  return cached[k];
}

static void begin_cache(int api, glew_getproc_fn getproc) {
  if (!cached) {
    cached = calloc(glew_command_count ? glew_command_count : 1, sizeof *cached);
    asked = calloc(glew_command_count ? glew_command_count : 1, 1);
    if (!cached || !asked) {
      free(cached);
      free(asked);
      cached = NULL;
      asked = NULL;
      return;
    }
  }
  if (cache_owner[api] != getproc) {
    for (unsigned k = 0; k < glew_command_count; ++k)
      if (glew_commands[k].api == api)
        asked[k] = 0;
    cache_owner[api] = getproc;
  }
}

static int version_at_least(int major, int minor, const struct glew_unit *u) {
  return major > u->major || (major == u->major && minor >= u->minor);
}

/* Looks up a unit's entry points; whether every one its flag needs resolved. */
static int load_unit(const struct glew_unit *u, glew_getproc_fn getproc, int core_profile) {
  int complete = 1;
  for (unsigned j = 0; j < u->nall; ++j) {
    unsigned k = glew_unit_commands[u->first + j];
    const struct glew_command *c = &glew_commands[k];
    if (core_profile && c->compat_only)
      continue;
    /* Units share entry points; the cache asks the getter once for each. */
    if (!*c->slot && getproc)
      *c->slot = lookup(getproc, k);
    if (j < u->nflag && *c->slot == NULL)
      complete = 0;
  }
  return complete;
}

void glew_load_api(int api, glew_getproc_fn getproc, const unsigned char *reported, int major,
                   int minor, int core_profile) {
  if (getproc)
    begin_cache(api, getproc);
  for (unsigned k = 0; k < glew_command_count; ++k)
    if (glew_commands[k].api == api)
      *glew_commands[k].slot = NULL;

  for (unsigned i = 0; i < glew_unit_count; ++i) {
    const struct glew_unit *u = &glew_units[i];
    if (u->api != api)
      continue;
    int on = u->is_feature ? version_at_least(major, minor, u) : reported[i];
    *u->flag = (GLboolean)(on && load_unit(u, getproc, core_profile) && !u->undeclared);
  }
  /* glewExperimental loads the entry points of unreported extensions too, but
     never turns their flags on. Only after every supported unit: OSMesa's
     getter hands out 255 dynamic stubs for names outside its static table,
     and once unreported names have used them up it answers NULL for real
     functions too (GL 4.5's glGetnTexImage). */
  if (!glewExperimental)
    return;
  for (unsigned i = 0; i < glew_unit_count; ++i) {
    const struct glew_unit *u = &glew_units[i];
    if (u->api == api && !u->is_feature && !reported[i])
      load_unit(u, getproc, core_profile);
  }
}
