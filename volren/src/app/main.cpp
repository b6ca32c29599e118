// volren: renders a volume on one rank by 3D-texture slicing (or with the
// reference ray caster), and writes PNG / NRRD images and timing statistics.
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>

#include "app/frame_loop.h"
#include "app/options.h"
#include "core/error.h"

int main(int argc, char** argv) {
  try {
    const auto options = volren::parse_options(argc, argv);
    if (!options) return 0;
    return volren::run_frames(*options);
  } catch (const volren::InputError& e) {
    std::fprintf(stderr, "volren: error: %s: %s\n", e.where().c_str(), e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "volren: error: memory: out of memory (a smaller volume, --size or --texture-budget may fit)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "volren: error: OpenGL: %s\n", e.what());
  }
  return 1;
}
