// parallel_frames.h - one volren run as one of N MPI ranks.
//
// Every rank renders its brick of the x*y*z grid (parallel/partition) with
// the single-rank renderer into the full viewport; the strategy chosen with
// --composite blends the ranks' images in visibility order; rank 0 writes
// the outputs and prints the statistics (min/mean/max over ranks).
#pragma once

#include <vector>

#include "app/options.h"
#include "composite/strategies.h"
#include "parallel/mpi_transport.h"

namespace volren {

int run_parallel_frames(const Options& o, MpiSession& mpi);

// One frame's composite (the whole image at rank 0), in the pixels
// --composite-pixels asks for: 8-bit pixels are rounded once from this
// rank's image and blended exactly.
Image composite_frame(const Options& o, Transport& t, const Image& img, const ScreenRect& rect,
                      const std::vector<int>& order, const Blender& blend, CompositeStats* cs);

}  // namespace volren
