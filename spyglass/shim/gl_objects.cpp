// The textures and buffers of each share group, from the program's calls: GL can tell
// whether a name is an object, but not list them. Contexts share objects when made with a
// share context (glXCreateContext's shareList, eglCreateContext's share_context, OSMesa's
// sharelist), so each context maps to its group; a thread's current context picks one.
#include "gl_objects.h"

#include <cctype>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "gl_calls.h"

namespace spy {
namespace {

enum class Call : unsigned char {
  none, gen_textures, create_textures, delete_textures, bind_texture, gen_buffers, create_buffers, delete_buffers,
  create_context, make_current, destroy_context
};

// By the name of the command a command aliases (or its own): glBindTextureEXT is glBindTexture.
const std::vector<Call> &calls() {
  static const std::vector<Call> table = [] {
    static const std::map<std::string, Call> named = {
      {"glGenTextures", Call::gen_textures},     {"glCreateTextures", Call::create_textures},
      {"glDeleteTextures", Call::delete_textures}, {"glBindTexture", Call::bind_texture},
      {"glGenBuffers", Call::gen_buffers},       {"glCreateBuffers", Call::create_buffers},
      {"glDeleteBuffers", Call::delete_buffers},
      {"glXCreateContext", Call::create_context}, {"glXCreateNewContext", Call::create_context},
      {"glXCreateContextAttribsARB", Call::create_context}, {"eglCreateContext", Call::create_context},
      {"OSMesaCreateContext", Call::create_context}, {"OSMesaCreateContextExt", Call::create_context},
      {"OSMesaCreateContextAttribs", Call::create_context},
      {"glXMakeCurrent", Call::make_current},    {"glXMakeContextCurrent", Call::make_current},
      {"glXMakeCurrentReadSGI", Call::make_current}, {"eglMakeCurrent", Call::make_current},
      {"OSMesaMakeCurrent", Call::make_current},
      {"glXDestroyContext", Call::destroy_context}, {"eglDestroyContext", Call::destroy_context},
      {"OSMesaDestroyContext", Call::destroy_context}};
    std::vector<Call> t(spy_command_count, Call::none);
    for (unsigned i = 0; i < spy_command_count; ++i) {
      const int alias = spy_commands[i].alias;
      for (const char *name : {spy_commands[i].name, alias >= 0 ? spy_commands[alias].name : ""}) {
        const auto it = named.find(name);
        if (it != named.end()) t[i] = it->second;
      }
    }
    return t;
  }();
  return table;
}

struct ShareGroup {
  std::map<unsigned, unsigned> textures;  // name -> target (0: none yet)
  std::set<unsigned> buffers;
};

std::mutex objects_lock;
std::map<uint64_t, std::shared_ptr<ShareGroup>> group_of;  // by context handle
thread_local uint64_t current_context = 0;
thread_local CurrentSurface surface;

ShareGroup &current_group_locked() {
  std::shared_ptr<ShareGroup> &group = group_of[current_context];
  if (!group) group = std::make_shared<ShareGroup>();
  return *group;
}

// The share context's parameter: shareList, share_list, share_context, sharelist.
int share_param(unsigned command) {
  const spy_command &c = spy_commands[command];
  for (unsigned i = 0; i < c.nparams; ++i) {
    std::string lower = c.param_names[i];
    for (char &ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (lower.find("share") != std::string::npos) return static_cast<int>(i);
  }
  return -1;
}

// The names an array argument holds after the call: n of them, where the program put them.
std::vector<unsigned> names_in(unsigned command, const spy_arg *args, const char *array) {
  const int n = find_param(command, "n"), at = find_param(command, array);
  if (n < 0 || at < 0 || args[n].i <= 0 || args[n].i > (1 << 20) || !args[at].u) return {};
  const auto *names = reinterpret_cast<const unsigned *>(args[at].u);
  return std::vector<unsigned>(names, names + args[n].i);
}

constexpr int kEglWidth = 0x3057, kEglHeight = 0x3056;

// Right after the program's own successful eglMakeCurrent, whose EGL_SUCCESS a query keeps.
void note_surface(unsigned command, const spy_arg *args) {
  const std::string name = spy_commands[command].name;
  const int ctx = find_param(command, "ctx");
  surface = {};
  if (ctx < 0 || !args[ctx].u) return;  // released
  if (name == "OSMesaMakeCurrent") {
    surface.platform = CurrentSurface::Platform::osmesa;
    surface.width = static_cast<int>(args[find_param(command, "width")].i);
    surface.height = static_cast<int>(args[find_param(command, "height")].i);
  } else if (name == "eglMakeCurrent") {
    using Query = unsigned (*)(void *, void *, int, int *);
    static const auto query = provided<Query>("eglQuerySurface");
    surface.platform = CurrentSurface::Platform::egl;
    surface.display = args[0].u;
    surface.drawable = args[find_param(command, "read")].u;
    if (surface.drawable && query) {
      void *display = reinterpret_cast<void *>(surface.display), *read = reinterpret_cast<void *>(surface.drawable);
      query(display, read, kEglWidth, &surface.width);
      query(display, read, kEglHeight, &surface.height);
    }
  } else {
    surface.platform = CurrentSurface::Platform::glx;
    surface.display = args[0].u;
    const int read = find_param(command, "read");
    surface.drawable = args[read >= 0 ? read : find_param(command, "drawable")].u;
  }
}

}  // namespace

bool objects_watch(unsigned command) { return calls()[command] != Call::none; }

bool makes_current(unsigned command) { return calls()[command] == Call::make_current; }

void objects_after_call(unsigned command, const spy_arg *args, const spy_arg *result) {
  const Call call = calls()[command];
  if (call == Call::make_current) {
    const int ctx = find_param(command, "ctx");
    if (result && result->u && ctx >= 0) {
      current_context = args[ctx].u;
      note_surface(command, args);
    }
    return;
  }
  std::lock_guard<std::mutex> lock(objects_lock);
  switch (call) {
  case Call::create_context: {
    if (!result || !result->u) return;
    const int share = share_param(command);
    const auto shared = share >= 0 && args[share].u ? group_of.find(args[share].u) : group_of.end();
    group_of[result->u] = shared != group_of.end() ? shared->second : std::make_shared<ShareGroup>();
    return;
  }
  case Call::destroy_context:
    if (const int ctx = find_param(command, "ctx"); ctx >= 0) group_of.erase(args[ctx].u);
    return;
  case Call::gen_textures:
    for (unsigned name : names_in(command, args, "textures")) current_group_locked().textures[name] = 0;
    return;
  case Call::create_textures: {
    const unsigned target = static_cast<unsigned>(args[find_param(command, "target")].u);
    for (unsigned name : names_in(command, args, "textures")) current_group_locked().textures[name] = target;
    return;
  }
  case Call::delete_textures:
    for (unsigned name : names_in(command, args, "textures")) current_group_locked().textures.erase(name);
    return;
  case Call::bind_texture: {
    const unsigned name = static_cast<unsigned>(args[1].u);
    if (name) current_group_locked().textures[name] = static_cast<unsigned>(args[0].u);  // compat: binding makes one
    return;
  }
  case Call::gen_buffers:
  case Call::create_buffers:
    for (unsigned name : names_in(command, args, "buffers")) current_group_locked().buffers.insert(name);
    return;
  case Call::delete_buffers:
    for (unsigned name : names_in(command, args, "buffers")) current_group_locked().buffers.erase(name);
    return;
  default: return;
  }
}

CurrentSurface current_surface() { return surface; }

std::vector<TrackedTexture> current_textures() {
  std::lock_guard<std::mutex> lock(objects_lock);
  std::vector<TrackedTexture> out;
  for (const auto &[name, target] : current_group_locked().textures) out.push_back({name, target});
  return out;
}

std::vector<unsigned> current_buffers() {
  std::lock_guard<std::mutex> lock(objects_lock);
  const std::set<unsigned> &buffers = current_group_locked().buffers;
  return std::vector<unsigned>(buffers.begin(), buffers.end());
}

unsigned texture_target(unsigned name) {
  std::lock_guard<std::mutex> lock(objects_lock);
  const auto &textures = current_group_locked().textures;
  const auto it = textures.find(name);
  return it == textures.end() ? 0 : it->second;
}

}  // namespace spy
