#include "io/decoded_size.h"

#include <bzlib.h>

#include <algorithm>
#include <vector>

namespace volren {

uint64_t bzip2_decoded_bytes(std::FILE* file, uint64_t limit) {
  const long start = std::ftell(file);
  bz_stream stream{};
  if (start < 0 || BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) return 0;
  std::vector<char> in(1 << 16), out(1 << 16);
  uint64_t total = 0;
  int status = BZ_OK;
  while (status == BZ_OK && total < limit) {
    if (stream.avail_in == 0) {
      const size_t got = std::fread(in.data(), 1, in.size(), file);
      if (got == 0) break;  // the data ended before the stream did
      stream.next_in = in.data();
      stream.avail_in = static_cast<unsigned>(got);
    }
    stream.next_out = out.data();
    stream.avail_out = static_cast<unsigned>(out.size());
    status = BZ2_bzDecompress(&stream);  // BZ_STREAM_END, or an error for damaged data, ends the loop
    total += out.size() - stream.avail_out;
  }
  BZ2_bzDecompressEnd(&stream);
  std::clearerr(file);
  std::fseek(file, start, SEEK_SET);
  return std::min(total, limit);
}

}  // namespace volren
