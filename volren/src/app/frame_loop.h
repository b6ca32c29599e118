// frame_loop.h - one volren run: load, render N frames, report, write.
#pragma once

#include "app/options.h"
#include "core/image.h"

namespace volren {

// Returns the exit status. Throws InputError / runtime_error.
int run_frames(const Options& o);

// Frame f of an orbit: the requested view turned by 360 * f / frames.
ViewParams orbit_view(const Options& o, int frame);
// Writes the NRRD (premultiplied) and the PNG (over the background) asked for.
void write_outputs(const Options& o, Image img);

}  // namespace volren
