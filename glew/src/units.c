/* Finding versions and extensions by name in the generated, sorted unit table. */
#include <string.h>

#include "glew_internal.h"

/* Compares a counted name with a NUL-terminated table entry, like strcmp. */
static int compare_counted(const char *name, size_t len, const char *entry) {
  int c = strncmp(name, entry, len);
  if (c != 0)
    return c;
  return entry[len] == '\0' ? 0 : -1;
}

const struct glew_unit *glew_find_unit(const char *name, size_t len) {
  size_t lo = 0, hi = glew_unit_count;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    int c = compare_counted(name, len, glew_unit_name(&glew_units[mid]));
    if (c == 0)
      return &glew_units[mid];
    if (c < 0)
      hi = mid;
    else
      lo = mid + 1;
  }
  return NULL;
}

void glew_mark_one(unsigned char *reported, int api, const char *name, size_t len) {
  const struct glew_unit *u = glew_find_unit(name, len);
  if (u && u->api == api && !u->is_feature)
    reported[u - glew_units] = 1;
}

void glew_mark_reported(unsigned char *reported, int api, const char *list) {
  if (!list)
    return;
  const char *p = list;
  while (*p) {
    while (*p == ' ')
      ++p;
    const char *start = p;
    while (*p && *p != ' ')
      ++p;
    if (p > start)
      glew_mark_one(reported, api, start, (size_t)(p - start));
  }
}
