#include "core/volume.h"

#include <algorithm>

namespace volren {

const char* voxel_type_name(VoxelType t) {
  switch (t) {
    case VoxelType::u8: return "uint8";
    case VoxelType::i8: return "int8";
    case VoxelType::u16: return "uint16";
    case VoxelType::i16: return "int16";
    case VoxelType::u32: return "uint32";
    case VoxelType::i32: return "int32";
    case VoxelType::f32: return "float32";
    case VoxelType::f64: return "float64";
  }
  return "unknown";
}

ValueRange value_range_of(const Volume& v) {
  if (v.values.empty()) return {0.0, 0.0};
  auto [lo, hi] = std::minmax_element(v.values.begin(), v.values.end());
  return {*lo, *hi};
}

}  // namespace volren
