// volume_checks.h - checks shared by the volume readers.
//
// Each failure is an InputError(where, what) with a one-line `what`.
#pragma once

#include "core/input_file.h"  // check_input_file, shared with the TF reader

#include <cstdint>
#include <string>

#include "core/volume.h"

namespace volren {

// The most voxels a reader accepts, so that a hostile header cannot make us
// allocate terabytes.
inline constexpr int64_t kMaxVoxels = int64_t{1} << 32;

// NaN or Inf anywhere is an error naming the first bad voxel and the count.
void check_finite(const Volume& v, const std::string& where);

// Every size at least 1 and the product at most kMaxVoxels.
void check_dims(const Index3& dims, const std::string& where);

// Every spacing finite and positive.
void check_spacing(const std::array<double, 3>& spacing, const std::string& where);


// "64x64x64", for messages.
std::string dims_text(const Index3& dims);

}  // namespace volren
