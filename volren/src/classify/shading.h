// shading.h - the headlight model shared by the shader and the reference.
#pragma once

#include "core/vec.h"

namespace volren {

struct Shading {
  static constexpr double ambient = 0.25, diffuse = 0.75, specular = 0.3, shininess = 24;
  // Gradients shorter than this leave the colour unshaded (homogeneous areas).
  static constexpr double min_gradient = 1e-4;
};

// The factor and additive highlight applied to a straight colour, for the
// light along -forward: colour' = colour * factor + highlight.
inline void headlight(Vec3 gradient, Vec3 forward, double& factor, double& highlight) {
  const double g = length(gradient);
  if (g < Shading::min_gradient) {
    factor = 1;
    highlight = 0;
    return;
  }
  const double ndotl = std::abs(dot(gradient, forward)) / g;
  factor = Shading::ambient + Shading::diffuse * ndotl;
  highlight = Shading::specular * std::pow(ndotl, Shading::shininess);
}

}  // namespace volren
