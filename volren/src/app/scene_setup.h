// scene_setup.h - the volume, value range and transfer function a run asks for.
#pragma once

#include "app/options.h"
#include "classify/transfer_function.h"
#include "core/volume.h"

namespace volren {

struct LoadedScene {
  Volume volume;
  ValueRange range;
  TransferFunction tf;
  std::string description;  // for --stats, e.g. "stent.nrrd 128x128x256 int16"
  double read_ms = 0, range_ms = 0;  // reading the volume, finding its value range
};

// The demo: a Marschner-Lobb field, coloured, so no file is needed.
constexpr const char* kDemoSynthetic = "marschner-lobb";
// The constant region of the analytic sphere and slab: a faint orange, so
// the integral stays far from saturation and every slice matters.
constexpr Rgba kAnalyticInside{1.0, 0.7, 0.4, 0.016};

LoadedScene load_scene(const SceneOptions& o);  // throws InputError

// Time series: a printf pattern of files (steps 0, 1, ... while they exist)
// or the evolving turbulence (--time-steps); everything else has one step.
int count_steps(const SceneOptions& o);
// The options of one step: the pattern's file, or the turbulence's time.
SceneOptions options_for_step(const SceneOptions& o, int step);
// The voxels of one step only (for later steps: same range and TF).
Volume load_volume(const SceneOptions& o);

// --tf: a preset, a file, or (empty) the default for the scene.
TransferFunction transfer_function_for(const SceneOptions& o);

// The built-in fields by name (sphere, slab, marschner-lobb, turbulence).
Volume synthetic_volume(const std::string& name, int size, double time = 0);

}  // namespace volren
