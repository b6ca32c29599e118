// nrrd_reader.h - NRRD volumes through Teem.
#pragma once

#include <optional>
#include <string>

#include "core/volume.h"
#include "io/raw_reader.h"

namespace volren {

// Reads a 1-, 2- or 3-D scalar NRRD (attached or detached header; raw, gzip,
// bzip2 or ascii; any 8- to 32-bit integer type, float or double). Spacing
// comes from "spacings" or the norms of "space directions" (1 when absent).
// Every problem is an InputError(path, one line).
// A 4-D file is a time series (time the last axis): `step` picks the volume.
Volume read_nrrd(const std::string& path, int64_t step = 0);

// The size of the time axis of a 4-D file; 1 for 1- to 3-D files.
int64_t nrrd_time_steps(const std::string& path);

// Where the voxels of `step` lie when the data is raw-encoded in one file
// (attached or detached), so a rank can read just its brick; nullopt for
// compressed, ascii or multi-file data, which must be read whole.
std::optional<RawLayout> nrrd_raw_layout(const std::string& path, int64_t step = 0);

// Takes and frees Teem's pending NRRD biff error, condensed to one line.
std::string take_nrrd_error();

// Condenses a multi-line biff text to its most specific line, without the
// "[nrrd] " tags and function-name prefixes.
std::string condense_biff(const std::string& text);

}  // namespace volren
