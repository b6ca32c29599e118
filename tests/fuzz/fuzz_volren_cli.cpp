// volren's command line (CLI11 and our checks) on any argv: Options, help,
// or an InputError.
#include "app/options.h"
#include "core/error.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Argv args("volren", data, size);
  try {
    (void)volren::parse_options(args.argc(), args.argv());
  } catch (const volren::InputError&) {
  }
  return 0;
}
