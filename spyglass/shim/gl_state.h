// gl_state.h - what the shim asks the program's current context, on the program's own
// thread, for --dump-state-at and for a stop of the --ui debugger. Only real GL functions are
// called (never the wrappers), so nothing of it is traced, and nothing is left behind: the
// program's errors are held for it first, debug output is off while asking, and the pixel
// store is put back after reading.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace spy {

// {"context": {version, renderer, vendor}, "pending_errors", "state", "indexed" and, where a
// driver wrote another count than the table's, "count_mismatches"}; or {"context": null,
// "why": ...} without a context, or inside glBegin/glEnd, where GL answers no query.
nlohmann::ordered_json ask_context_state();

// The colour buffer GL_READ_BUFFER names, of the default framebuffer, as RGBA8 rows from
// the bottom one up; `error` says why there is none.
struct ColourImage {
  int width = 0, height = 0;
  std::string pixels;
  std::string buffer;  // GL_READ_BUFFER's name
  std::string error;
};
ColourImage read_colour_image();

}  // namespace spy
