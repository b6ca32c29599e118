// The raw reader: the first 6 bytes choose dims (1..16 each), the voxel type
// and the byte order, the first 12 a brick; the rest is the file. A volume,
// a brick, or an InputError (the size must match), never a crash.
#include "core/error.h"
#include "fuzz_input.h"
#include "io/raw_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 12) return 0;
  volren::RawFormat format;
  format.dims = {1 + data[0] % 16, 1 + data[1] % 16, 1 + data[2] % 16};
  format.type = static_cast<volren::VoxelType>(data[3] % 8);
  format.big_endian = data[4] & 1;
  const std::string& path = fuzz::as_file(data + 12, size - 12, ".raw");
  try {
    (void)volren::read_raw(path, format);
    const volren::RawLayout layout = volren::raw_file_layout(path, format);
    volren::Index3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = data[6 + a] % format.dims[a];
      hi[a] = lo[a] + 1 + data[9 + a] % (format.dims[a] - lo[a]);
    }
    (void)volren::read_raw_region(layout, lo, hi, path);
  } catch (const volren::InputError&) {
  }
  return 0;
}
