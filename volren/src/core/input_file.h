// input_file.h - the one check every input file passes before it is opened.
#pragma once

#include <cstdint>
#include <string>

namespace volren {

// Throws InputError(path, ...) unless path is a readable regular file (a
// FIFO or device would block or never end); returns its size in bytes.
uint64_t check_input_file(const std::string& path);

}  // namespace volren
