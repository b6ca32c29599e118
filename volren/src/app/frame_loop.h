// frame_loop.h - one volren run: load, render N frames, report, write.
#pragma once

#include "app/options.h"

namespace volren {

// Returns the exit status. Throws InputError / runtime_error.
int run_frames(const Options& o);

}  // namespace volren
