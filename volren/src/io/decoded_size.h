// decoded_size.h - how many bytes compressed data decodes to, counted
// without keeping them, so that a header's sizes can be checked before
// anything that large is allocated.
#pragma once

#include <cstdint>
#include <cstdio>

namespace volren {

// Decodes the bzip2 stream at `file`'s position until it ends, is damaged
// or has given `limit` bytes, and returns how many it gave (at most
// `limit`). The file's position is restored.
uint64_t bzip2_decoded_bytes(std::FILE* file, uint64_t limit);

}  // namespace volren
