// serve_loop.h - `volren --serve`: the browser viewer's render loop.
//
// Rank 0 runs the web server (serve/web_server) and turns the steering
// client's newest request into the next frame; it broadcasts each frame's
// view and settings, every rank renders its brick, and the ranks composite
// as in batch mode. While the user drags, frames are smaller
// (--interactive-scale, upscaled by the page) and have fewer slices
// (--interactive-slices); when the user lets go, or holds still for a
// moment, the same view is rendered at full quality ("refined").
#pragma once

#include "app/options.h"
#include "parallel/mpi_transport.h"

namespace volren {

// mpi: null for one process started without mpirun. Runs until SIGINT or
// SIGTERM and returns the exit status (0).
int run_serve(const Options& o, MpiSession* mpi);

}  // namespace volren
