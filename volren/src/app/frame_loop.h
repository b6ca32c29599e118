// frame_loop.h - one volren run: load, render N frames, report, write.
#pragma once

#include "app/options.h"
#include "core/image.h"

namespace volren {

// Returns the exit status. Throws InputError / runtime_error.
int run_frames(const Options& o);

// The view of frame f: an orbit (turned by 360 * f / frames) when the data
// has one time step; a time series plays from the requested view.
ViewParams frame_view(const Options& o, int frame, int steps);
// Writes the NRRD (premultiplied) and the PNG (over the background) asked
// for; a printf pattern in a name (frame_%03d.png) gets the frame number.
void write_outputs(const Options& o, Image img, int frame = 0);
// After SIGINT or SIGTERM: says how many frames finished and were written,
// and returns the exit status (128 + the signal).
int report_interrupt(const Options& o, int finished, int signal_number);
// True when an output name is such a pattern: every frame is written.
bool writes_every_frame(const Options& o);

}  // namespace volren
