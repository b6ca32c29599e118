// raw_reader.h - headerless volumes: the caller gives sizes, type and endian.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/volume.h"

namespace volren {

struct RawFormat {
  Index3 dims{0, 0, 0};
  VoxelType type = VoxelType::u8;
  bool big_endian = false;
  std::array<double, 3> spacing{1, 1, 1};
  Mat3 axes{};  // world directions of x, y, z (a NRRD header's)
};

// The file must hold exactly dims product x type size bytes, x fastest.
Volume read_raw(const std::string& path, const RawFormat& format);

// Where raw voxels lie: a file, the byte offset of voxel 0, their format.
struct RawLayout {
  std::string path;
  uint64_t offset = 0;
  RawFormat format;
};

// The layout of a headerless file (checking its size, as read_raw does).
RawLayout raw_file_layout(const std::string& path, const RawFormat& format);

// Reads only the voxels [lo, hi) of the volume `layout` describes (rows that
// follow each other in the file together), so that a rank reads its brick and
// nothing else. Errors name `where`.
Volume read_raw_region(const RawLayout& layout, const Index3& lo, const Index3& hi, const std::string& where);

// "uint8|int8|uint16|int16|uint32|int32|float32|float64"; anything else is an
// InputError(where, ...) that lists the accepted names.
VoxelType parse_voxel_type(const std::string& s, const std::string& where);

// "little" -> false, "big" -> true.
bool parse_endian(const std::string& s, const std::string& where);

// Bytes per voxel of `type` on disk.
size_t voxel_type_size(VoxelType type);

// Stores `count` host-endian voxels of `type` at `data` into `out` from index
// `at`: as they are where `out` holds their width, converted to float where
// it holds float (values_for).
void store_voxels(const void* data, VoxelType type, size_t count, VoxelValues& out, size_t at);

}  // namespace volren
