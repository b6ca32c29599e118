// --dump-state-at N: the program's calls numbered from 1 across its threads in the order
// they begin (the trace's order; a GL library's nested calls are not the program's), and
// before call N runs, the state its context answers for every entry of spy_states
// (registry/gl_state.xml), asked on the program's own thread, as strict JSON.
//
// Transparent: the errors GL holds for the program are taken first and handed back by the
// glGetError wrapper as if GL still held them; every query's own error is the query's,
// reported beside it. Only glGet* is called, which changes no state.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "spy_internal.h"

namespace spy {
namespace {

constexpr unsigned kGlVendor = 0x1F00, kGlRenderer = 0x1F01, kGlVersion = 0x1F02, kGlDebugOutput = 0x92E0;

std::atomic<long> calls_made{0};

// The first traced process (SPYGLASS_DUMP_OWNER) writes --state-output FILE; a forked or
// exec'd child numbers its own calls from 1 and writes FILE.<pid>.
bool dumping_process_is_owner() {
  const char *owner = std::getenv("SPYGLASS_DUMP_OWNER");
  return !owner || std::atol(owner) == static_cast<long>(getpid());
}

std::string dump_path() {
  const std::string &base = config().state_output;
  return dumping_process_is_owner() ? base : base + "." + std::to_string(getpid());
}

// A real GL function, never the wrapper: the dump's own calls are not traced.
template <typename Fn>
Fn real(const char *name) {
  const int index = find_command(name);
  return index < 0 ? nullptr : reinterpret_cast<Fn>(SPY_REAL(index));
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

void write_dump(unsigned command, const spy_arg *args, long number) {
  using json = nlohmann::ordered_json;
  static const Getters gl;
  const auto started = std::chrono::steady_clock::now();
  Line call_text;
  format_call(call_text, command, args);
  json dump = {{"version", 1},
               {"call", {{"number", number},
                         {"thread", thread_number()},
                         {"command", spy_commands[command].name},
                         {"text", std::string(call_text.text, call_text.size)}}}};
  if (!hold_program_errors()) {
    dump["context"] = nullptr;
    dump["why"] = "inside glBegin/glEnd, where GL answers no query";
  } else if (const char *version = gl.GetString ? gl.GetString(kGlVersion) : nullptr) {
    dump["context"] = {{"version", version},
                       {"renderer", gl.GetString(kGlRenderer) ? gl.GetString(kGlRenderer) : ""},
                       {"vendor", gl.GetString(kGlVendor) ? gl.GetString(kGlVendor) : ""}};
    json pending = json::array();
    for (unsigned error : held_errors()) pending.push_back(error_name(error));
    dump["pending_errors"] = pending;
    json state = json::object(), indexed = json::object(), mismatches = json::object();
    // The queries a context refuses raise errors, which its debug output would hand the
    // program's callback: off while asking, if it was on.
    const bool debug_output = gl.IsEnabled(kGlDebugOutput);
    gl.GetError();  // a context without debug output refuses the name
    if (debug_output) gl.Disable(kGlDebugOutput);
    context_state(gl, state, indexed, mismatches);
    if (debug_output) gl.Enable(kGlDebugOutput);
    dump["state"] = state;
    dump["indexed"] = indexed;  // glGet*i_v: per viewport, draw buffer, binding point
    if (!mismatches.empty()) dump["count_mismatches"] = mismatches;
  } else {
    gl.GetError();  // glGetString's, without a context (if it set one)
    dump["context"] = nullptr;
    dump["why"] = "no GL context is current on the calling thread";
  }
  // From the stop until the state is in memory, before it is encoded and written.
  const double asked_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  const std::string path = dump_path();
  std::ofstream out(path);
  out << dump.dump(1, ' ', false, json::error_handler_t::replace) << '\n';  // a string's bytes cut mid-character
  if (!out) {
    std::fprintf(stderr, "spyglass: error: --state-output %s: cannot be written\n", path.c_str());
    return;
  }
  std::fprintf(stderr, "spyglass: the state before call %ld (%s) is in %s (asked in %.2f ms)\n", number,
               spy_commands[command].name, path.c_str(), asked_ms);
}

}  // namespace

void count_call(unsigned command, const spy_arg *args) {
  const long number = calls_made.fetch_add(1, std::memory_order_relaxed) + 1;
  if (number != config().dump_state_at) return;
  try {
    write_dump(command, args, number);
  } catch (const std::exception &e) {  // never into the program's GL call
    std::fprintf(stderr, "spyglass: error: --dump-state-at %ld: %s\n", number, e.what());
  }
}

void dump_after_fork_in_child() { calls_made.store(0); }

void claim_dump_owner() {
  const char *owner = std::getenv("SPYGLASS_DUMP_OWNER");
  if (!owner || !*owner) setenv("SPYGLASS_DUMP_OWNER", std::to_string(getpid()).c_str(), 1);
}

void report_unreached_dump() {
  const long made = calls_made.load();
  if (config().dump_state_at > made && dumping_process_is_owner())
    std::fprintf(stderr, "spyglass: --dump-state-at %ld: the program made %ld calls; no state was written\n",
                 config().dump_state_at, made);
}

}  // namespace spy
