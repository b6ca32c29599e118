// synthetic.h - analytic test volumes (cubes of n^3 voxels, spacing 1, f32).
//
// Voxels are cell-centred: voxel (i,j,k) is sampled at (i+0.5, j+0.5, k+0.5)
// in voxel units. The *_value functions are the fields themselves, so
// analytic reference code and tests use exactly the renderer's numbers.
// n < 1 or n > kMaxFieldSize throws InputError(where, ...).
#pragma once

#include <cstdint>
#include <string>

#include "core/volume.h"

namespace volren {

constexpr int kMaxFieldSize = 1024;
// W: voxels over which the distance fields ramp from 0 to 1. With
// TransferFunction::step(0.5, ...) their 0.5 level is the exact surface.
constexpr double kRampWidth = 8.0;

struct SphereGeometry {
  double centre, radius;  // voxel units; the centre is the same on all axes
};
SphereGeometry sphere_geometry(int n);  // centre n/2, radius 0.35 n
double sphere_value(const SphereGeometry& g, double x, double y, double z);
Volume sphere_field(int n, const std::string& where = "--synthetic-size");

struct SlabGeometry {
  double centre, thickness;  // along z, voxel units; constant in x and y
};
SlabGeometry slab_geometry(int n);  // centre n/2, thickness 0.4 n
double slab_value(const SlabGeometry& g, double z);
Volume slab_field(int n, const std::string& where = "--synthetic-size");

// The Marschner-Lobb signal (fM = 6, alpha = 0.25) at (x,y,z) in [-1,1]^3;
// its values lie in [0,1].
double marschner_lobb_value(double x, double y, double z);
Volume marschner_lobb(int n, const std::string& where = "--synthetic-size");

// Fractal value noise in [0,1], smooth in space and in time (|time| <= 1e6);
// the same (n, seed, time) gives identical values.
Volume turbulence(int n, uint32_t seed, double time = 0, const std::string& where = "--synthetic-size");

}  // namespace volren
