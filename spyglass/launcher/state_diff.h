// state_diff.h - spyglass --diff A.json B.json: the keys whose values differ between two
// --dump-state-at files.
#pragma once

#include <ostream>
#include <string>

// Writes one line per differing key, "KEY: A's value -> B's value" (a key one file lacks:
// "(absent)"), to `out`; 0 if none differs, 1 if any does, as diff(1) answers. Only what
// the dumps say of the state is compared: the context, the pending errors, the state and
// the indexed state, not which call each was taken before. Throws LauncherError on a file it cannot
// read or that is not a state dump.
int diff_state_dumps(const std::string &a, const std::string &b, std::ostream &out);
