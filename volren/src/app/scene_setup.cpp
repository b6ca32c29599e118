#include "app/scene_setup.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "core/timing.h"
#include "io/nrrd_reader.h"
#include "io/volume_checks.h"
#include "io/raw_reader.h"
#include "scene/synthetic.h"

namespace volren {

Volume synthetic_volume(const std::string& name, int size, double time) {
  if (name == "sphere") return sphere_field(size, "--synthetic-size");
  if (name == "slab") return slab_field(size, "--synthetic-size");
  if (name == "marschner-lobb") return marschner_lobb(size, "--synthetic-size");
  if (name == "turbulence") return turbulence(size, 1, time, "--synthetic-size");
  throw InputError("--synthetic", "unknown field '" + name + "'");
}

namespace {

bool is_preset(const std::string& name) {
  for (const std::string& p : TransferFunction::preset_names())
    if (p == name) return true;
  return false;
}

// Used when --tf is not given: what shows each built-in field best.
TransferFunction default_tf(const SceneOptions& o) {
  const std::string field = o.demo ? kDemoSynthetic : o.synthetic;
  if (field == "sphere" || field == "slab") return TransferFunction::step(0.5, kAnalyticInside);
  if (field == "marschner-lobb")  // shells around the 0.55 level: the signal's rings
    return TransferFunction({{0.0, {0, 0, 0, 0}}, {0.45, {0.2, 0.3, 0.9, 0}}, {0.5, {0.3, 0.5, 1, 0.3}},
                             {0.55, {1, 0.7, 0.3, 0.6}}, {0.6, {1, 0.7, 0.3, 0}}, {1.0, {1, 1, 1, 0}}});
  return TransferFunction::preset("grey-ramp");
}

}  // namespace

TransferFunction transfer_function_for(const SceneOptions& o) {
  if (o.tf.empty()) return default_tf(o);
  if (is_preset(o.tf)) return TransferFunction::preset(o.tf);
  std::error_code ec;
  if (std::filesystem::exists(o.tf, ec)) return TransferFunction::load(o.tf);
  return TransferFunction::preset(o.tf);  // reports the unknown name
}

namespace {

// The turbulence moves this far in its time per step.
constexpr double kTurbulenceTimeStep = 0.125;

bool is_pattern(const std::string& input) { return input.find('%') != std::string::npos; }

std::string step_file(const std::string& pattern, int step) {
  char name[4096];
  std::snprintf(name, sizeof name, pattern.c_str(), step);
  return name;
}

}  // namespace

int count_steps(const SceneOptions& o) {
  if (o.synthetic == "turbulence") return o.time_steps;
  if (o.input.empty() || o.raw) return 1;
  if (!is_pattern(o.input)) return static_cast<int>(std::min<int64_t>(nrrd_time_steps(o.input), 100000));
  constexpr int kMaxSteps = 100000;
  int n = 0;
  std::error_code ec;
  while (n < kMaxSteps && std::filesystem::exists(step_file(o.input, n), ec)) ++n;
  if (n == 0) throw InputError(o.input, "no file for step 0 (" + step_file(o.input, 0) + ")");
  return n;
}

SceneOptions options_for_step(const SceneOptions& o, int step) {
  SceneOptions s = o;
  s.step = step;
  if (is_pattern(o.input)) {
    s.input = step_file(o.input, step);
    s.step = 0;  // the file holds one step
  }
  return s;
}

Volume load_volume(const SceneOptions& o) {
  if (o.demo) return synthetic_volume(kDemoSynthetic, o.synthetic_size);
  if (!o.synthetic.empty()) return synthetic_volume(o.synthetic, o.synthetic_size, o.step * kTurbulenceTimeStep);
  if (o.raw) return read_raw(o.input, *o.raw);
  return read_nrrd(o.input, is_pattern(o.input) ? 0 : o.step);  // a 4-D file holds every step
}

LoadedScene load_scene(const SceneOptions& o) {
  const auto start = Clock::now();
  LoadedScene s{load_volume(o), ValueRange{}, TransferFunction::preset("grey-ramp"), ""};
  s.read_ms = ms_since(start);
  s.description = o.demo ? std::string("demo: ") + kDemoSynthetic
                         : (!o.synthetic.empty() ? "synthetic " + o.synthetic : o.input);
  s.description += " " + dims_text(s.volume.dims) + " " + voxel_type_name(s.volume.source_type);
  // Built-in fields are defined on [0,1] (the sphere's surface is the value
  // 0.5), so their range is fixed rather than taken from the samples.
  const bool built_in = o.demo || !o.synthetic.empty();
  const auto range_start = Clock::now();
  s.range = o.range ? ValueRange{(*o.range)[0], (*o.range)[1]}
                    : (built_in ? ValueRange{0, 1} : value_range_of(s.volume));
  s.range_ms = ms_since(range_start);
  s.tf = transfer_function_for(o);
  return s;
}

}  // namespace volren
