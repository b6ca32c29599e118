// volume.h - a scalar volume (or one brick of it) in memory.
//
// Voxels are cell-centred: voxel (i,j,k) covers [i,i+1]x[j,j+1]x[k,k+1] in
// voxel units, so a volume of N voxels along an axis spans N * spacing in
// world units. This keeps a 1x1x1 volume a real (one-voxel) box.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "core/vec.h"

namespace volren {

using Index3 = std::array<int64_t, 3>;

// The element type the data had on disk.
enum class VoxelType { u8, i8, u16, i16, u32, i32, f32, f64 };

const char* voxel_type_name(VoxelType t);

// Voxels as they are held in memory: 8- and 16-bit integers at their own
// width (a texture takes them as they are, and a volume of bytes costs bytes),
// every other type as float (raw units either way).
using VoxelValues = std::variant<std::vector<float>, std::vector<uint8_t>, std::vector<int8_t>,
                                 std::vector<uint16_t>, std::vector<int16_t>>;

// Room for `count` voxels of `type` on disk, zeroed, at the width they are held in.
VoxelValues values_for(VoxelType type, size_t count);

struct Volume {
  Index3 dims{0, 0, 0};                 // voxels along x, y, z (x fastest)
  std::array<double, 3> spacing{1, 1, 1};  // world units per voxel, > 0
  Mat3 axes{};                             // world directions of x, y, z (unit; NRRD space directions)
  VoxelType source_type = VoxelType::f32;
  VoxelValues values;                      // dims[0]*dims[1]*dims[2], raw units, x fastest

  int64_t voxel_count() const { return dims[0] * dims[1] * dims[2]; }
  size_t index(int64_t x, int64_t y, int64_t z) const {
    return static_cast<size_t>((z * dims[1] + y) * dims[0] + x);
  }
  size_t value_count() const {
    return std::visit([](const auto& v) { return v.size(); }, values);
  }
  size_t bytes() const {
    return std::visit([](const auto& v) { return v.size() * sizeof(v[0]); }, values);
  }
  float at(int64_t x, int64_t y, int64_t z) const {
    return std::visit([i = index(x, y, z)](const auto& v) { return static_cast<float>(v[i]); }, values);
  }
  // The values of a volume held as float (synthetic fields, float data, the
  // tests'); std::logic_error for one held at another width.
  std::vector<float>& floats();
  const std::vector<float>& floats() const;
};

// Every value in raw units, as float: a copy, for checks and small volumes.
std::vector<float> values_as_float(const Volume& v);

// The one global mapping from data values to [0,1]: (v - lo) / (hi - lo).
struct ValueRange {
  double lo = 0.0, hi = 1.0;
  double normalize(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.0; }
};

// Minimum and maximum over all voxels (lo == hi for a constant volume).
ValueRange value_range_of(const Volume& v);

}  // namespace volren
