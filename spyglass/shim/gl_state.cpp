// What the shim asks the program's current context: every state of spy_states
// (registry/gl_state.xml) with glGet*.
//
// Transparent: the errors GL holds for the program are taken first and handed back by the
// glGetError wrapper as if GL still held them; every query's own error is the query's,
// reported beside it.
#include "gl_state.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "gl_calls.h"

namespace spy {
namespace {

constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01, kGlVersion = 0x1F02, kGlDebugOutput = 0x92E0;

}  // namespace

nlohmann::ordered_json json_number(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return v;
}

const RealGl &real_gl() {
  static const RealGl gl;
  return gl;
}

int get_int(unsigned pname) {
  int v = 0;
  real_gl().GetIntegerv(pname, &v);
  return v;
}

std::string enum_text(unsigned value) {
  const char *name = gl_enum_name(value);
  return name ? name : std::to_string(value);
}

const char *error_name(unsigned error) {
  const char *name = gl_enum_name(error);
  return name ? name : "unknown GL error";
}

QuietQueries::QuietQueries() : debug_output_(real_gl().IsEnabled(kGlDebugOutput)) {
  real_gl().GetError();  // a context without debug output refuses the name
  if (debug_output_) real_gl().Disable(kGlDebugOutput);
}

QuietQueries::~QuietQueries() {
  if (debug_output_) real_gl().Enable(kGlDebugOutput);
}

namespace {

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
nlohmann::ordered_json ask(const RealGl &gl, const spy_state_entry &s, int count, int index, int &written) {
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
                              -12345.678f, count, written, json_number);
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
nlohmann::ordered_json answer(const RealGl &gl, const spy_state_entry &s, int count, int index,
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

void context_state(const RealGl &gl, nlohmann::ordered_json &state, nlohmann::ordered_json &indexed,
                   nlohmann::ordered_json &mismatches) {
  using json = nlohmann::ordered_json;
  std::vector<long> single(spy_state_count, -1);  // each single int state's value, for counts
  for (unsigned i = 0; i < spy_state_count; ++i) {
    const spy_state_entry &s = spy_states[i];
    if (!s.plain) continue;  // in "indexed" only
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
    if (s.index_state < 0 && s.index_count == 0) continue;
    const long indices = std::min(s.index_count ? s.index_count : single[static_cast<unsigned>(s.index_state)],
                                  kMaxIndices);
    json values = json::array();
    for (long index = 0; index < indices; ++index)
      values.push_back(answer(gl, s, s.count, static_cast<int>(index), mismatches));
    indexed[s.name] = values;
  }
}

}  // namespace

nlohmann::ordered_json ask_context_state() {
  using json = nlohmann::ordered_json;
  const RealGl &gl = real_gl();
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
    {
      QuietQueries quiet;  // the queries a context refuses raise errors
      context_state(gl, state, indexed, mismatches);
      if (state.contains("GL_DEBUG_OUTPUT") && state["GL_DEBUG_OUTPUT"].is_boolean())
        state["GL_DEBUG_OUTPUT"] = quiet.debug_output();  // not what it is while asking
    }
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

}  // namespace spy
