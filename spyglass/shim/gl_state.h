// gl_state.h - the state table's values, asked of the program's current context on the
// program's own thread, for --dump-state-at and for a stop of the --ui debugger. Only real
// GL functions are called (gl_calls.h), and nothing is left behind: the program's errors
// are held for it first, and debug output is off while asking.
#pragma once

#include <nlohmann/json.hpp>

namespace spy {

// {"context": {version, renderer, vendor}, "pending_errors", "state", "indexed" and, where a
// driver wrote another count than the table's, "count_mismatches"}; or {"context": null,
// "why": ...} without a context, or inside glBegin/glEnd, where GL answers no query.
nlohmann::ordered_json ask_context_state();

}  // namespace spy
