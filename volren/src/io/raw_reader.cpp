#include "io/raw_reader.h"

#include <cstring>

#include <cstdio>

#include <cerrno>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <fstream>

#include "core/error.h"
#include "io/volume_checks.h"

namespace volren {
namespace {

constexpr VoxelType kAllTypes[] = {VoxelType::u8,  VoxelType::i8,  VoxelType::u16, VoxelType::i16,
                                   VoxelType::u32, VoxelType::i32, VoxelType::f32, VoxelType::f64};

template <class T>
void convert_as(const void* data, std::vector<float>& out) {
  const T* in = static_cast<const T*>(data);
  std::transform(in, in + out.size(), out.begin(), [](T v) { return static_cast<float>(v); });
}

void swap_bytes(std::vector<char>& bytes, size_t element_size) {
  for (size_t i = 0; i + element_size <= bytes.size(); i += element_size)
    std::reverse(bytes.begin() + i, bytes.begin() + i + element_size);
}

std::vector<char> read_bytes(const std::string& path, size_t count) {
  std::vector<char> bytes(count);
  std::ifstream in(path, std::ios::binary);
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  if (static_cast<size_t>(in.gcount()) != count)
    throw InputError(path, "read only " + std::to_string(in.gcount()) + " of " +
                               std::to_string(count) + " bytes");
  return bytes;
}

}  // namespace

size_t voxel_type_size(VoxelType type) {
  switch (type) {
    case VoxelType::u8:
    case VoxelType::i8:
      return 1;
    case VoxelType::u16:
    case VoxelType::i16:
      return 2;
    case VoxelType::u32:
    case VoxelType::i32:
    case VoxelType::f32:
      return 4;
    case VoxelType::f64:
      return 8;
  }
  return 1;
}

void convert_to_float(const void* data, VoxelType type, std::vector<float>& out) {
  switch (type) {
    case VoxelType::u8:
      return convert_as<uint8_t>(data, out);
    case VoxelType::i8:
      return convert_as<int8_t>(data, out);
    case VoxelType::u16:
      return convert_as<uint16_t>(data, out);
    case VoxelType::i16:
      return convert_as<int16_t>(data, out);
    case VoxelType::u32:
      return convert_as<uint32_t>(data, out);
    case VoxelType::i32:
      return convert_as<int32_t>(data, out);
    case VoxelType::f32:
      return convert_as<float>(data, out);
    case VoxelType::f64:
      return convert_as<double>(data, out);
  }
}

VoxelType parse_voxel_type(const std::string& s, const std::string& where) {
  std::string names;
  for (VoxelType t : kAllTypes) {
    if (s == voxel_type_name(t)) return t;
    names += (names.empty() ? "" : "|") + std::string(voxel_type_name(t));
  }
  throw InputError(where, "unknown voxel type '" + s + "' (use " + names + ")");
}

bool parse_endian(const std::string& s, const std::string& where) {
  if (s == "little") return false;
  if (s == "big") return true;
  throw InputError(where, "unknown endian '" + s + "' (use little|big)");
}

RawLayout raw_file_layout(const std::string& path, const RawFormat& format) {
  check_dims(format.dims, path);
  check_spacing(format.spacing, path);
  const uint64_t needed = static_cast<uint64_t>(format.dims[0] * format.dims[1] * format.dims[2]) *
                          voxel_type_size(format.type);
  const uint64_t held = check_input_file(path);
  if (held != needed)
    throw InputError(path, "file holds " + std::to_string(held) + " bytes but " + dims_text(format.dims) + " " +
                               voxel_type_name(format.type) + " needs " + std::to_string(needed));
  return {path, 0, format};
}

Volume read_raw_region(const RawLayout& layout, const Index3& lo, const Index3& hi, const std::string& where) {
  const RawFormat& f = layout.format;
  const size_t element = voxel_type_size(f.type);
  Volume v;
  v.dims = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  v.spacing = f.spacing;
  v.axes = f.axes;
  v.source_type = f.type;
  std::FILE* file = std::fopen(layout.path.c_str(), "rb");
  if (!file) throw InputError(where, std::string("cannot open: ") + std::strerror(errno));
  std::vector<char> row(static_cast<size_t>(v.dims[0]) * element);
  std::vector<float> converted;
  v.values.reserve(static_cast<size_t>(v.voxel_count()));
  const bool swap = f.big_endian != (std::endian::native == std::endian::big);
  for (int64_t z = lo[2]; z < hi[2]; ++z)
    for (int64_t y = lo[1]; y < hi[1]; ++y) {
      const uint64_t at = layout.offset + ((static_cast<uint64_t>(z) * f.dims[1] + y) * f.dims[0] + lo[0]) * element;
      if (fseeko(file, static_cast<off_t>(at), SEEK_SET) != 0 || std::fread(row.data(), 1, row.size(), file) != row.size()) {
        std::fclose(file);
        throw InputError(where, "truncated: cannot read the voxels of row y=" + std::to_string(y) + " z=" + std::to_string(z));
      }
      if (swap) swap_bytes(row, element);
      converted.resize(static_cast<size_t>(v.dims[0]));
      convert_to_float(row.data(), f.type, converted);
      v.values.insert(v.values.end(), converted.begin(), converted.end());
    }
  std::fclose(file);
  check_finite(v, where);
  return v;
}

Volume read_raw(const std::string& path, const RawFormat& format) {
  check_dims(format.dims, path);
  check_spacing(format.spacing, path);
  Volume v;
  v.dims = format.dims;
  v.spacing = format.spacing;
  v.axes = format.axes;
  v.source_type = format.type;
  const size_t element = voxel_type_size(format.type);
  const uint64_t needed = static_cast<uint64_t>(v.voxel_count()) * element;
  const uint64_t held = check_input_file(path);
  if (held != needed)
    throw InputError(path, "file holds " + std::to_string(held) + " bytes but " +
                               dims_text(v.dims) + " " + voxel_type_name(format.type) + " needs " +
                               std::to_string(needed));
  std::vector<char> bytes = read_bytes(path, needed);
  if (format.big_endian != (std::endian::native == std::endian::big)) swap_bytes(bytes, element);
  v.values.resize(static_cast<size_t>(v.voxel_count()));
  convert_to_float(bytes.data(), format.type, v.values);
  check_finite(v, path);
  return v;
}

}  // namespace volren
