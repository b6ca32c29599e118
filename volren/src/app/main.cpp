// volren: renders a volume by 3D-texture slicing (or with the reference ray
// caster) on one rank, or on N ranks under mpirun, and writes PNG / NRRD
// images and timing statistics.
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <new>
#include <string>
#include <thread>

#include "app/frame_loop.h"
#include "app/huge_pages.h"
#include "app/options.h"
#include "app/parallel_frames.h"
#include "app/serve_loop.h"
#include "core/error.h"
#include "parallel/mpi_transport.h"
#include "render/gl_context.h"

namespace {

// One line, whatever a path or message holds.
std::string one_line(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return s;
}

int run(int argc, char** argv, volren::MpiSession* mpi) {
  const auto options = volren::parse_options(argc, argv);
  if (!options) return 0;
  if (options->serve.enabled) return volren::run_serve(*options, mpi);
  // --stats-json is the per-rank breakdown, so one rank under mpirun gives it too.
  if (mpi && (mpi->transport().size() > 1 || !options->stats_json.empty()))
    return volren::run_parallel_frames(*options, *mpi);
  if (!options->stats_json.empty())
    throw volren::InputError("--stats-json", "the per-rank breakdown needs mpirun (one process: --stats)");
  return volren::run_frames(*options);
}

}  // namespace

int main(int argc, char** argv) {
  volren::reexec_with_huge_pages(argv);
  volren::prefer_exact_texture_filtering();
  // Past a file-size limit a write should fail with EFBIG and be reported,
  // not kill the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  std::unique_ptr<volren::MpiSession> mpi;
  if (volren::launched_by_mpirun()) mpi = std::make_unique<volren::MpiSession>(&argc, &argv);
  // Input errors are usually the same on every rank: rank 0 reports them (see below).
  const bool reports = !mpi || mpi->transport().rank() == 0;
  const std::string rank = mpi && mpi->transport().size() > 1 ? "rank " + std::to_string(mpi->transport().rank()) + ": " : "";
  try {
    return run(argc, argv, mpi.get());
  } catch (const volren::InputError& e) {
    // Another rank may abort the job before rank 0 has printed the error they
    // share; an error only this rank sees is printed after a grace period
    // in which rank 0, seeing it too, would have ended the job.
    if (!reports) std::this_thread::sleep_for(std::chrono::seconds(2));
    std::fprintf(stderr, "volren: error: %s%s: %s\n", reports ? "" : rank.c_str(), one_line(e.where()).c_str(),
                 one_line(e.what()).c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "volren: error: %smemory: out of memory (a smaller volume, --size or --texture-budget may fit)\n",
                 rank.c_str());
  } catch (const std::exception& e) {
    // GL setup and drawing throw runtime_error with their own context first.
    std::fprintf(stderr, "volren: error: %srendering: %s\n", rank.c_str(), one_line(e.what()).c_str());
  }
  // The other ranks may be waiting for this one in a collective.
  if (mpi) mpi->abort(1);
  return 1;
}
