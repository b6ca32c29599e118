// parallel_frames.h - one volren run as one of N MPI ranks.
//
// Every rank renders its brick of the x*y*z grid (parallel/partition) with
// the single-rank renderer into the full viewport; the strategy chosen with
// --composite blends the ranks' images in visibility order; rank 0 writes
// the outputs and prints the statistics (min/mean/max over ranks).
#pragma once

#include "app/options.h"
#include "parallel/mpi_transport.h"

namespace volren {

int run_parallel_frames(const Options& o, MpiSession& mpi);

}  // namespace volren
