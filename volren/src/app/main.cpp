// volren: renders a volume on one rank by 3D-texture slicing (or with the
// reference ray caster), and writes PNG / NRRD images and timing statistics.
#include <cmath>
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "app/frame_loop.h"
#include "app/options.h"
#include "core/error.h"

namespace {

// One line, whatever a path or message holds.
std::string one_line(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const auto options = volren::parse_options(argc, argv);
    if (!options) return 0;
    return volren::run_frames(*options);
  } catch (const volren::InputError& e) {
    std::fprintf(stderr, "volren: error: %s: %s\n", one_line(e.where()).c_str(), one_line(e.what()).c_str());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "volren: error: memory: out of memory (a smaller volume, --size or --texture-budget may fit)\n");
  } catch (const std::exception& e) {
    // GL setup and drawing throw runtime_error with their own context first.
    std::fprintf(stderr, "volren: error: rendering: %s\n", one_line(e.what()).c_str());
  }
  return 1;
}
