#include "core/volume.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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

VoxelValues values_for(VoxelType type, size_t count) {
  switch (type) {
    case VoxelType::u8: return std::vector<uint8_t>(count);
    case VoxelType::i8: return std::vector<int8_t>(count);
    case VoxelType::u16: return std::vector<uint16_t>(count);
    case VoxelType::i16: return std::vector<int16_t>(count);
    case VoxelType::u32:
    case VoxelType::i32:
    case VoxelType::f32:
    case VoxelType::f64: break;
  }
  return std::vector<float>(count);
}

std::vector<float>& Volume::floats() {
  if (auto* f = std::get_if<std::vector<float>>(&values)) return *f;
  throw std::logic_error("Volume::floats: the voxels are held as " + std::string(voxel_type_name(source_type)));
}

const std::vector<float>& Volume::floats() const { return const_cast<Volume*>(this)->floats(); }

std::vector<float> values_as_float(const Volume& v) {
  return std::visit([](const auto& in) { return std::vector<float>(in.begin(), in.end()); }, v.values);
}

ValueRange value_range_of(const Volume& v) {
  return std::visit(
      [](const auto& in) -> ValueRange {
        if (in.empty()) return {0.0, 0.0};
        // A plain loop, which the compiler vectorizes (std::minmax_element,
        // which tracks positions, ran at 0.4 GB/s on 8-bit voxels).
        auto lo = in[0], hi = in[0];
        for (const auto x : in) {
          lo = std::min(lo, x);
          hi = std::max(hi, x);
        }
        return {double(lo), double(hi)};
      },
      v.values);
}

}  // namespace volren
