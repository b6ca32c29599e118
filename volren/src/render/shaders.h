// shaders.h - the slicing shaders, specialized per classification mode.
#pragma once

#include <string>

#include "render/settings.h"

namespace volren {

const char* slice_vertex_shader();
// The fragment shader source with the #defines for this mode;
// stretched_rays: perspective, with per-fragment opacity for the ray length.
std::string slice_fragment_shader(Classification c, bool lighting, bool stretched_rays, bool placed = false);

}  // namespace volren
