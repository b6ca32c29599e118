// What the shim asks the program's current context: every state of spy_states
// (registry/gl_state.xml) with glGet*, and the colour buffer with glReadPixels.
//
// Transparent: the errors GL holds for the program are taken first and handed back by the
// glGetError wrapper as if GL still held them; every query's own error is the query's,
// reported beside it. Reading pixels changes the pack state, which is put back.
#include "gl_state.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "spy_internal.h"

namespace spy {
namespace {

constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01, kGlVersion = 0x1F02, kGlDebugOutput = 0x92E0;

// A real GL function, never the wrapper: the dump's own calls are not traced.
template <typename Fn>
Fn real(const char *name) {
  const int index = find_command(name);
  return index < 0 ? nullptr : reinterpret_cast<Fn>(SPY_REAL(index));
}

// A platform's function, or null where no loaded library provides it (the program may use
// another platform).
template <typename Fn>
Fn provided(const char *name) {
  const int index = find_command(name);
  void *function = index < 0 ? nullptr : SPY_REAL(index);
  return function && !is_missing_function(function) ? reinterpret_cast<Fn>(function) : nullptr;
}

struct Getters {
  unsigned (*GetError)() = real<unsigned (*)()>("glGetError");
  void (*GetBooleanv)(unsigned, unsigned char *) = real<void (*)(unsigned, unsigned char *)>("glGetBooleanv");
  void (*GetIntegerv)(unsigned, int *) = real<void (*)(unsigned, int *)>("glGetIntegerv");
  void (*GetInteger64v)(unsigned, int64_t *) = real<void (*)(unsigned, int64_t *)>("glGetInteger64v");
  void (*GetFloatv)(unsigned, float *) = real<void (*)(unsigned, float *)>("glGetFloatv");
  void (*GetBooleani_v)(unsigned, unsigned, unsigned char *) =
      real<void (*)(unsigned, unsigned, unsigned char *)>("glGetBooleani_v");
  void (*GetIntegeri_v)(unsigned, unsigned, int *) = real<void (*)(unsigned, unsigned, int *)>("glGetIntegeri_v");
  void (*GetInteger64i_v)(unsigned, unsigned, int64_t *) =
      real<void (*)(unsigned, unsigned, int64_t *)>("glGetInteger64i_v");
  void (*GetFloati_v)(unsigned, unsigned, float *) = real<void (*)(unsigned, unsigned, float *)>("glGetFloati_v");
  const char *(*GetString)(unsigned) = real<const char *(*)(unsigned)>("glGetString");
  unsigned char (*IsEnabled)(unsigned) = real<unsigned char (*)(unsigned)>("glIsEnabled");
  void (*Enable)(unsigned) = real<void (*)(unsigned)>("glEnable");
  void (*Disable)(unsigned) = real<void (*)(unsigned)>("glDisable");
};

const char *error_name(unsigned error) {
  const char *name = gl_enum_name(error);
  return name ? name : "unknown GL error";
}

// JSON has no NaN or infinity: such values are written as strings.
nlohmann::ordered_json number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return v;
}

// One state's values, asked by `get` into a buffer filled with `pattern` first, so that
// how many the driver wrote shows (`written`); the first `count` of them, each converted.
template <typename T, typename Get, typename Convert>
nlohmann::ordered_json values_of(Get get, T pattern, int count, int &written, Convert convert) {
  const int room = count + 64;  // beyond the count, to see a driver write more
  std::vector<T> v(static_cast<size_t>(room), pattern);
  get(v.data());
  written = 0;
  for (int i = 0; i < room; ++i)
    if (std::memcmp(&v[i], &pattern, sizeof pattern) != 0) written = i + 1;
  nlohmann::ordered_json values = nlohmann::ordered_json::array();
  for (int i = 0; i < count; ++i) values.push_back(convert(v[i]));
  return values;
}

// The state's `count` values, with glGet*v, or with glGet*i_v at `index` (>= 0).
nlohmann::ordered_json ask(const Getters &gl, const spy_state_entry &s, int count, int index, int &written) {
  using json = nlohmann::ordered_json;
  const unsigned pname = s.pname, at = static_cast<unsigned>(index);
  json values;
  switch (s.type) {
  case SPY_STATE_BOOL:
    values = values_of<unsigned char>(
        [&](unsigned char *v) { index < 0 ? gl.GetBooleanv(pname, v) : gl.GetBooleani_v(pname, at, v); }, 0xA5, count,
        written, [](unsigned char v) { return json(v != 0); });
    break;
  case SPY_STATE_INT64:
    values = values_of<int64_t>(
        [&](int64_t *v) { index < 0 ? gl.GetInteger64v(pname, v) : gl.GetInteger64i_v(pname, at, v); },
        INT64_C(0x5A5A5A5A5A5A5A5A), count, written, [](int64_t v) { return json(v); });
    break;
  case SPY_STATE_FLOAT:
    values = values_of<float>([&](float *v) { index < 0 ? gl.GetFloatv(pname, v) : gl.GetFloati_v(pname, at, v); },
                              -12345.678f, count, written, number);
    break;
  default:  // int, enum, bitmask, name
    values = values_of<int>([&](int *v) { index < 0 ? gl.GetIntegerv(pname, v) : gl.GetIntegeri_v(pname, at, v); },
                            0x5A5A5A5A, count, written, [&s](int v) {
                              const char *name =
                                  s.type == SPY_STATE_ENUM && v != 0 ? gl_enum_name(static_cast<uint32_t>(v)) : nullptr;
                              return name ? json(name) : json(v);
                            });
  }
  if (count == 1 && s.count == 1) return values[0];
  return values;
}

// What one query answered, or {"error": name} where it raised an error (which is the
// query's, never left for the program).
nlohmann::ordered_json answer(const Getters &gl, const spy_state_entry &s, int count, int index,
                              nlohmann::ordered_json &mismatches) {
  int written = 0;
  nlohmann::ordered_json values = ask(gl, s, count, index, written);
  if (const unsigned error = gl.GetError()) return {{"error", error_name(error)}};
  if (written != count) {
    const std::string key = index < 0 ? std::string(s.name) : s.name + ("[" + std::to_string(index) + "]");
    mismatches[key] = {{"table", count}, {"written", written}};
  }
  return values;
}

// The most indices asked of one indexed state (llvmpipe has 84 uniform buffer bindings),
// and the most values of one state counted by another (compressed texture formats).
constexpr long kMaxIndices = 32, kMaxCounted = 4096;

void context_state(const Getters &gl, nlohmann::ordered_json &state, nlohmann::ordered_json &indexed,
                   nlohmann::ordered_json &mismatches) {
  using json = nlohmann::ordered_json;
  std::vector<long> single(spy_state_count, -1);  // each single int state's value, for counts
  for (unsigned i = 0; i < spy_state_count; ++i) {
    const spy_state_entry &s = spy_states[i];
    int count = s.count;
    if (count == 0) {
      const long counted = single[static_cast<unsigned>(s.count_state)];
      if (counted < 0) {
        state[s.name] = {{"error", std::string("its count, ") + spy_states[s.count_state].name + ", is unknown"}};
        continue;
      }
      count = static_cast<int>(std::min<long>(counted, kMaxCounted));
    }
    state[s.name] = answer(gl, s, count, -1, mismatches);
    if (s.count == 1 && s.type == SPY_STATE_INT && state[s.name].is_number()) single[i] = state[s.name].get<long>();
  }
  for (unsigned i = 0; i < spy_state_count; ++i) {  // the limits are known now, wherever listed
    const spy_state_entry &s = spy_states[i];
    if (s.index_state < 0) continue;
    const long indices = std::min(single[static_cast<unsigned>(s.index_state)], kMaxIndices);
    json values = json::array();
    for (long index = 0; index < indices; ++index)
      values.push_back(answer(gl, s, s.count, static_cast<int>(index), mismatches));
    indexed[s.name] = values;
  }
}

}  // namespace

nlohmann::ordered_json ask_context_state() {
  using json = nlohmann::ordered_json;
  static const Getters gl;
  json out = json::object();
  if (!hold_program_errors()) {
    out["context"] = nullptr;
    out["why"] = "inside glBegin/glEnd, where GL answers no query";
  } else if (const char *version = gl.GetString ? gl.GetString(kGlVersion) : nullptr) {
    out["context"] = {{"version", version},
                       {"renderer", gl.GetString(kGlRenderer) ? gl.GetString(kGlRenderer) : ""},
                       {"vendor", gl.GetString(kGlVendor) ? gl.GetString(kGlVendor) : ""}};
    json pending = json::array();
    for (unsigned error : held_errors()) pending.push_back(error_name(error));
    out["pending_errors"] = pending;
    json state = json::object(), indexed = json::object(), mismatches = json::object();
    // The queries a context refuses raise errors, which its debug output would hand the
    // program's callback: off while asking, if it was on.
    const bool debug_output = gl.IsEnabled(kGlDebugOutput);
    gl.GetError();  // a context without debug output refuses the name
    if (debug_output) gl.Disable(kGlDebugOutput);
    context_state(gl, state, indexed, mismatches);
    if (debug_output) gl.Enable(kGlDebugOutput);
    out["state"] = state;
    out["indexed"] = indexed;  // glGet*i_v: per viewport, draw buffer, binding point
    if (!mismatches.empty()) out["count_mismatches"] = mismatches;
  } else {
    gl.GetError();  // glGetString's, without a context (if it set one)
    out["context"] = nullptr;
    out["why"] = "no GL context is current on the calling thread";
  }
  return out;
}

namespace {

// The GL names reading pixels uses, and the platforms' own, looked up once.
constexpr unsigned kReadFramebufferBinding = 0x8CAA, kReadBuffer = 0x0C02, kPixelPackBufferBinding = 0x88ED,
                   kPixelPackBuffer = 0x88EB, kRgba = 0x1908, kUnsignedByte = 0x1401;
// GL_PACK_SWAP_BYTES, LSB_FIRST, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, ALIGNMENT: what glReadPixels
// of one 2D image obeys (the image height and skipped images are for 3D packing only).
constexpr unsigned kPackStates[] = {0x0D00, 0x0D01, 0x0D02, 0x0D03, 0x0D04, 0x0D05};
constexpr int kPackDefaults[] = {0, 0, 0, 0, 0, 1};
constexpr int kEglWidth = 0x3057, kEglHeight = 0x3056, kEglRead = 0x305A, kGlxWidth = 0x801D, kGlxHeight = 0x801E;

struct Readers {
  void (*ReadPixels)(int, int, int, int, unsigned, unsigned, void *) =
      real<void (*)(int, int, int, int, unsigned, unsigned, void *)>("glReadPixels");
  void (*PixelStorei)(unsigned, int) = real<void (*)(unsigned, int)>("glPixelStorei");
  void (*BindBuffer)(unsigned, unsigned) = real<void (*)(unsigned, unsigned)>("glBindBuffer");
  void *(*OSMesaGetCurrentContext)() = provided<void *(*)()>("OSMesaGetCurrentContext");
  unsigned char (*OSMesaGetColorBuffer)(void *, int *, int *, int *, void **) =
      provided<unsigned char (*)(void *, int *, int *, int *, void **)>("OSMesaGetColorBuffer");
  void *(*eglGetCurrentContext)() = provided<void *(*)()>("eglGetCurrentContext");
  void *(*eglGetCurrentDisplay)() = provided<void *(*)()>("eglGetCurrentDisplay");
  void *(*eglGetCurrentSurface)(int) = provided<void *(*)(int)>("eglGetCurrentSurface");
  unsigned (*eglQuerySurface)(void *, void *, int, int *) = provided<unsigned (*)(void *, void *, int, int *)>("eglQuerySurface");
  void *(*glXGetCurrentContext)() = provided<void *(*)()>("glXGetCurrentContext");
  void *(*glXGetCurrentDisplay)() = provided<void *(*)()>("glXGetCurrentDisplay");
  unsigned long (*glXGetCurrentReadDrawable)() = provided<unsigned long (*)()>("glXGetCurrentReadDrawable");
  void (*glXQueryDrawable)(void *, unsigned long, int, unsigned *) =
      provided<void (*)(void *, unsigned long, int, unsigned *)>("glXQueryDrawable");
};

// The default framebuffer's size, from whichever platform made the context current (GL
// itself cannot tell); false for a context without one (EGL's surfaceless). OSMesa is asked
// last: its OSMesaGetCurrentContext answers with whatever context Mesa's dispatch holds,
// an EGL or GLX one too.
bool default_framebuffer_size(const Readers &p, int &width, int &height, std::string &why) {
  if (p.eglGetCurrentContext && p.eglGetCurrentContext() && p.eglGetCurrentSurface && p.eglQuerySurface) {
    void *surface = p.eglGetCurrentSurface(kEglRead);
    if (!surface) return why = "a surfaceless EGL context has no default framebuffer", false;
    return (p.eglQuerySurface(p.eglGetCurrentDisplay(), surface, kEglWidth, &width) &&
            p.eglQuerySurface(p.eglGetCurrentDisplay(), surface, kEglHeight, &height)) ||
           (why = "eglQuerySurface failed", false);
  }
  if (p.glXGetCurrentContext && p.glXGetCurrentContext() && p.glXQueryDrawable && p.glXGetCurrentReadDrawable) {
    unsigned w = 0, h = 0;
    p.glXQueryDrawable(p.glXGetCurrentDisplay(), p.glXGetCurrentReadDrawable(), kGlxWidth, &w);
    p.glXQueryDrawable(p.glXGetCurrentDisplay(), p.glXGetCurrentReadDrawable(), kGlxHeight, &h);
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return (w && h) || (why = "glXQueryDrawable gave no size", false);
  }
  if (p.OSMesaGetCurrentContext && p.OSMesaGetColorBuffer) {
    if (void *context = p.OSMesaGetCurrentContext()) {
      int format = 0;
      void *buffer = nullptr;
      return p.OSMesaGetColorBuffer(context, &width, &height, &format, &buffer) || (why = "OSMesa has no colour buffer", false);
    }
  }
  why = "no OSMesa, EGL or GLX context is current";
  return false;
}

}  // namespace

ColourImage read_colour_image() {
  static const Getters gl;
  static const Readers p;
  ColourImage image;
  if (!hold_program_errors()) return image.error = "inside glBegin/glEnd", image;
  int framebuffer = 0, read_buffer = 0;
  gl.GetIntegerv(kReadFramebufferBinding, &framebuffer);
  gl.GetIntegerv(kReadBuffer, &read_buffer);
  const char *buffer_name = gl_enum_name(static_cast<uint32_t>(read_buffer));
  image.buffer = buffer_name ? buffer_name : std::to_string(read_buffer);
  if (gl.GetError()) return image.error = "the context answers no GL_READ_FRAMEBUFFER_BINDING", image;
  if (framebuffer != 0)
    return image.error = "framebuffer object " + std::to_string(framebuffer) + " is bound; only the default one is read",
           image;
  std::string why;
  if (!default_framebuffer_size(p, image.width, image.height, why)) return image.error = why, image;
  if (image.width <= 0 || image.height <= 0 || image.width > 16384 || image.height > 16384)
    return image.error = "the framebuffer's size is " + std::to_string(image.width) + "x" + std::to_string(image.height),
           image;
  int saved[std::size(kPackStates)], pack_buffer = 0;
  for (size_t i = 0; i < std::size(kPackStates); ++i) gl.GetIntegerv(kPackStates[i], &saved[i]);
  gl.GetIntegerv(kPixelPackBufferBinding, &pack_buffer);
  gl.GetError();  // a core context refuses the compatibility-only LSB_FIRST: harmless
  for (size_t i = 0; i < std::size(kPackStates); ++i)
    if (saved[i] != kPackDefaults[i]) p.PixelStorei(kPackStates[i], kPackDefaults[i]);
  if (pack_buffer) p.BindBuffer(kPixelPackBuffer, 0);
  image.pixels.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4);
  p.ReadPixels(0, 0, image.width, image.height, kRgba, kUnsignedByte, image.pixels.data());
  const unsigned error = gl.GetError();
  if (pack_buffer) p.BindBuffer(kPixelPackBuffer, static_cast<unsigned>(pack_buffer));
  for (size_t i = 0; i < std::size(kPackStates); ++i)
    if (saved[i] != kPackDefaults[i]) p.PixelStorei(kPackStates[i], saved[i]);
  if (error) {
    image.pixels.clear();
    image.error = std::string("glReadPixels raised ") + error_name(error);
  }
  return image;
}

}  // namespace spy
