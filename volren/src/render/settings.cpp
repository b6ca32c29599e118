#include "render/settings.h"

#include <cmath>

#include "core/error.h"

namespace volren {

Classification parse_classification(const std::string& s) {
  if (s == "pre") return Classification::pre;
  if (s == "post") return Classification::post;
  if (s == "preintegrated") return Classification::preintegrated;
  throw InputError("--classify", "unknown mode '" + s + "' (expected pre, post, preintegrated)");
}

Target parse_target(const std::string& s) {
  if (s == "rgba8") return Target::rgba8;
  if (s == "rgba16f") return Target::rgba16f;
  if (s == "rgba32f") return Target::rgba32f;
  throw InputError("--target", "unknown target '" + s + "' (expected rgba8, rgba16f, rgba32f)");
}

TextureFormat parse_texture_format(const std::string& s) {
  if (s == "native") return TextureFormat::native;
  if (s == "float") return TextureFormat::float32;
  throw InputError("--texture-format", "unknown format '" + s + "' (expected native, float)");
}

const char* texture_format_name(TextureFormat f) { return f == TextureFormat::native ? "native" : "float"; }

const char* classification_name(Classification c) {
  switch (c) {
    case Classification::pre: return "pre";
    case Classification::post: return "post";
    case Classification::preintegrated: return "preintegrated";
  }
  return "unknown";
}

const char* target_name(Target t) {
  switch (t) {
    case Target::rgba8: return "rgba8";
    case Target::rgba16f: return "rgba16f";
    case Target::rgba32f: return "rgba32f";
  }
  return "unknown";
}

int RenderSettings::ghost_voxels() const {
  int g = 1 + (lighting ? 1 : 0);
  // The front and back samples lie half a plane spacing along the ray: at
  // most stretch / (2 * slices_per_voxel) voxels of the smallest spacing.
  if (classification == Classification::preintegrated)
    g += static_cast<int>(std::ceil(0.5 * max_ray_stretch * frame_stretch / slices_per_voxel));
  return g;
}

}  // namespace volren
