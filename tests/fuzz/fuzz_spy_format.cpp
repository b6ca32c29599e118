// The spyglass argument formatter: any command of the model with any
// argument values (wild string pointers included) formats into a line,
// without a crash or a read out of bounds.
#include <cstring>

#include "spy_internal.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const unsigned command = (data[0] | data[1] << 8) % spy_command_count;
  spy_arg args[32] = {};
  std::memcpy(args, data + 2, std::min(size - 2, sizeof args));
  // Some string arguments point at real (not NUL-terminated) memory: the input itself.
  for (auto& a : args)
    if ((a.u & 0xFF) == 0x5A) a.u = reinterpret_cast<uintptr_t>(data) + (a.u >> 8) % size;
  spy::Line line;
  spy::format_call(line, command, args);
  spy::format_result(line, command, args[0]);
  return 0;
}
