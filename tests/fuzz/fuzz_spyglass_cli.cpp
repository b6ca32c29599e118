// The spyglass launcher's command line on any argv: Options, help, or a
// LauncherError (never an exit or a crash inside the parser).
#include "fuzz_input.h"
#include "options.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  fuzz::Argv args("spyglass", data, size);
  try {
    (void)parse_options(args.argc(), args.argv());
  } catch (const LauncherError&) {
  }
  return 0;
}
