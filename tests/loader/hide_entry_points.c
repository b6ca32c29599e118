/*
 * A preload library for tests: OSMesaGetProcAddress answers NULL for the names
 * in $HIDE_ENTRY_POINTS (space separated), as a driver that reports an
 * extension but lacks one of its functions would.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <stdlib.h>
#include <string.h>

typedef void (*proc)(void);

static int hidden(const char *name) {
  const char *list = getenv("HIDE_ENTRY_POINTS");
  size_t len = strlen(name);
  for (const char *p = list ? strstr(list, name) : NULL; p; p = strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[len] == ' ' || p[len] == '\0'))
      return 1;
  return 0;
}

proc OSMesaGetProcAddress(const char *name) {
  proc (*real)(const char *) = (proc(*)(const char *))dlsym(RTLD_NEXT, "OSMesaGetProcAddress");
  if (!real) {
    void *lib = dlopen("libOSMesa.so.8", RTLD_LAZY | RTLD_NOLOAD);
    real = lib ? (proc(*)(const char *))dlsym(lib, "OSMesaGetProcAddress") : NULL;
  }
  return real && !hidden(name) ? real(name) : NULL;
}
