// The NRRD reader (Teem underneath) on any bytes: a volume or an InputError,
// never a crash, a hang or an unbounded allocation.
#include "core/error.h"
#include "fuzz_input.h"
#include "io/nrrd_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = fuzz::as_file(data, size, ".nrrd");
  try {
    (void)volren::nrrd_time_steps(path);
    (void)volren::nrrd_raw_layout(path);
    (void)volren::read_nrrd(path);
  } catch (const volren::InputError&) {
  }
  return 0;
}
