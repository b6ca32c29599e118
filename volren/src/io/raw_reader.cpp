#include "io/raw_reader.h"

#include <cstring>

#include <cstdio>

#include <cerrno>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include "core/error.h"
#include "io/volume_checks.h"

namespace volren {
namespace {

constexpr VoxelType kAllTypes[] = {VoxelType::u8,  VoxelType::i8,  VoxelType::u16, VoxelType::i16,
                                   VoxelType::u32, VoxelType::i32, VoxelType::f32, VoxelType::f64};

// Bytes a file read gathers before they are stored: contiguous rows are
// read together, and memory past the volume's own stays this small.
constexpr size_t kChunkBytes = size_t(8) << 20;

template <class T>
constexpr VoxelType type_of() {
  if constexpr (std::is_same_v<T, uint8_t>) return VoxelType::u8;
  if constexpr (std::is_same_v<T, int8_t>) return VoxelType::i8;
  if constexpr (std::is_same_v<T, uint16_t>) return VoxelType::u16;
  if constexpr (std::is_same_v<T, int16_t>) return VoxelType::i16;
  return VoxelType::f32;
}

template <class From, class To>
void convert_as(const void* data, size_t count, To* out) {
  const From* in = static_cast<const From*>(data);
  std::transform(in, in + count, out, [](From v) { return static_cast<To>(v); });
}

template <class To>
void convert_from(const void* data, VoxelType type, size_t count, To* out) {
  switch (type) {
    case VoxelType::u8: return convert_as<uint8_t>(data, count, out);
    case VoxelType::i8: return convert_as<int8_t>(data, count, out);
    case VoxelType::u16: return convert_as<uint16_t>(data, count, out);
    case VoxelType::i16: return convert_as<int16_t>(data, count, out);
    case VoxelType::u32: return convert_as<uint32_t>(data, count, out);
    case VoxelType::i32: return convert_as<int32_t>(data, count, out);
    case VoxelType::f32: return convert_as<float>(data, count, out);
    case VoxelType::f64: return convert_as<double>(data, count, out);
  }
}

void swap_bytes(char* bytes, size_t count, size_t element_size) {
  for (size_t i = 0; i < count; ++i) std::reverse(bytes + i * element_size, bytes + (i + 1) * element_size);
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

void store_voxels(const void* data, VoxelType type, size_t count, VoxelValues& out, size_t at) {
  std::visit(
      [&](auto& held) {
        using T = typename std::decay_t<decltype(held)>::value_type;
        if (at + count > held.size()) throw std::logic_error("store_voxels: past the end of the volume");
        if (type == type_of<T>())
          std::memcpy(held.data() + at, data, count * sizeof(T));
        else
          convert_from(data, type, count, held.data() + at);
      },
      out);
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
  v.values = values_for(f.type, static_cast<size_t>(v.voxel_count()));
  std::FILE* file = std::fopen(layout.path.c_str(), "rb");
  if (!file) throw InputError(where, std::string("cannot open: ") + std::strerror(errno));
  const bool swap = element > 1 && f.big_endian != (std::endian::native == std::endian::big);
  const size_t row_voxels = static_cast<size_t>(v.dims[0]);
  // Rows that follow each other in the file are read as one chunk.
  const size_t rows_per_chunk = std::max<size_t>(1, kChunkBytes / std::max<size_t>(1, row_voxels * element));
  // Voxels held as they are stored, in the host's byte order, are read
  // straight into the volume; the rest through a chunk, converted.
  char* direct = nullptr;
  std::visit(
      [&](auto& held) {
        using T = typename std::decay_t<decltype(held)>::value_type;
        if (type_of<T>() == f.type && !swap) direct = reinterpret_cast<char*>(held.data());
      },
      v.values);
  std::vector<char> chunk;
  size_t stored = 0;
  for (int64_t z = lo[2]; z < hi[2]; ++z)
    for (int64_t y = lo[1]; y < hi[1];) {
      const bool whole_rows = lo[0] == 0 && hi[0] == f.dims[0];
      const int64_t rows = whole_rows ? std::min<int64_t>(hi[1] - y, int64_t(rows_per_chunk)) : 1;
      const size_t voxels = row_voxels * static_cast<size_t>(rows);
      if (!direct) chunk.resize(voxels * element);
      char* into = direct ? direct + stored * element : chunk.data();
      const uint64_t at = layout.offset + ((static_cast<uint64_t>(z) * f.dims[1] + y) * f.dims[0] + lo[0]) * element;
      if (fseeko(file, static_cast<off_t>(at), SEEK_SET) != 0 ||
          std::fread(into, 1, voxels * element, file) != voxels * element) {
        std::fclose(file);
        throw InputError(where, "truncated: cannot read the voxels of row y=" + std::to_string(y) + " z=" + std::to_string(z));
      }
      if (!direct) {
        if (swap) swap_bytes(chunk.data(), voxels, element);
        store_voxels(chunk.data(), f.type, voxels, v.values, stored);
      }
      stored += voxels;
      y += rows;
    }
  std::fclose(file);
  check_finite(v, where);
  return v;
}

Volume read_raw(const std::string& path, const RawFormat& format) {
  return read_raw_region(raw_file_layout(path, format), {0, 0, 0}, format.dims, path);
}

}  // namespace volren
