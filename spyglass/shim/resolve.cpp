// Finding the real functions: exported ones with dlsym(RTLD_NEXT), the rest
// through the real getter of whichever platform the application uses.
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <string>

#include "spy_internal.h"

namespace spy {

namespace {

struct Getter {
  const char *name;
  const char *library;
};
// Indexed by spy_namespace; GL entry points may come from any of them.
const Getter getters[] = {{"glXGetProcAddressARB", "libGL.so.1"},
                          {"glXGetProcAddressARB", "libGL.so.1"},
                          {"eglGetProcAddress", "libEGL.so.1"},
                          {"OSMesaGetProcAddress", "libOSMesa.so.8"}};

void *next_symbol(const char *name, const char *library) {
  if (void *p = dlsym(RTLD_NEXT, name))
    return p;
  // The application may have dlopen'ed the library privately.
  void *handle = dlopen(library, RTLD_LAZY | RTLD_NOLOAD);
  if (!handle)
    return nullptr;
  void *p = dlsym(handle, name);
  dlclose(handle);
  return p;
}

using getter_fn = void *(*)(const char *);

// Called when nothing provides a function the application calls: better a
// message and a zero than a jump to address 0.
extern "C" uint64_t spy_missing_function() {
  std::fprintf(stderr, "spyglass: error: the application called a GL function that no library provides\n");
  return 0;
}

}  // namespace

bool is_missing_function(const void *function) {
  return function == reinterpret_cast<const void *>(&spy_missing_function);
}

void *real_getter(unsigned ns) {
  static void *cache[4];
  static bool looked[4];
  if (ns >= 4)
    return nullptr;
  if (!looked[ns]) {
    cache[ns] = next_symbol(getters[ns].name, getters[ns].library);
    looked[ns] = true;
  }
  return cache[ns];
}

int find_param(unsigned command, const char *name) {
  const spy_command &c = spy_commands[command];
  for (unsigned i = 0; i < c.nparams; ++i)
    if (std::strcmp(c.param_names[i], name) == 0)
      return static_cast<int>(i);
  return -1;
}

int find_command(const char *name) {
  unsigned lo = 0, hi = spy_command_count;
  while (lo < hi) {
    unsigned mid = lo + (hi - lo) / 2;
    int c = std::strcmp(name, spy_commands[mid].name);
    if (c == 0)
      return static_cast<int>(mid);
    if (c < 0)
      hi = mid;
    else
      lo = mid + 1;
  }
  return -1;
}

void note_untraced(const char *name) {
  static std::mutex lock;
  static std::set<std::string> seen;
  std::lock_guard<std::mutex> guard(lock);
  if (!seen.insert(name).second)
    return;
  Line line;
  line.put("// spyglass: untraced: ");
  line.put(name);
  line.put(" is not in the registry; calls to it are not traced\n");
  write_line(line);
}

}  // namespace spy

extern "C" void *spy_resolve(unsigned command) {
  using namespace spy;
  const spy_command &c = spy_commands[command];
  static const char *const libraries[] = {"libGL.so.1", "libGL.so.1", "libEGL.so.1", "libOSMesa.so.8"};
  void *p = next_symbol(c.name, libraries[c.ns < 4 ? c.ns : 0]);
  // GL functions that only a getter hands out; ask each platform's getter.
  static const unsigned order[] = {SPY_NS_OSMESA, SPY_NS_EGL, SPY_NS_GLX};
  for (unsigned i = 0; !p && i < 3; ++i)
    if (auto get = reinterpret_cast<getter_fn>(real_getter(order[i])))
      p = get(c.name);
  if (!p)
    p = reinterpret_cast<void *>(&spy_missing_function);
  __atomic_store_n(&spy_real[command], p, __ATOMIC_RELEASE);
  return p;
}
