// volren-study: sweeps slices per voxel, target and classification on the
// analytic sphere, Marschner-Lobb and the stent; writes a CSV of time per
// frame and error against the ground truth (plot it with
// bench/study/plot_study.sh).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "app/cli_checks.h"
#include "app/study.h"
#include "core/error.h"
#include "render/gl_context.h"

int main(int argc, char** argv) {
  volren::prefer_exact_texture_filtering();
  volren::StudyOptions o;
  CLI::App app{"volren-study: the speed-for-accuracy study of volren's settings", "volren-study"};
  app.add_option("--scenes", o.scenes, "scenes: sphere, slab, marschner-lobb, turbulence, stent")
      ->delimiter(',')->check(CLI::IsMember({"sphere", "slab", "marschner-lobb", "turbulence", "stent"}))
      ->capture_default_str();
  app.add_option("--stent", o.stent_path, "the stent NRRD (the scene is skipped when absent)");
  app.add_option("--slices-per-voxel", o.slices_per_voxel, "rates to sweep")->delimiter(',')
      ->check(volren::kFinite & CLI::Range(1.0 / 64, 64.0))->capture_default_str();
  app.add_option("--width", o.width, "image width")->check(CLI::Range(1, 4096))->capture_default_str();
  app.add_option("--height", o.height, "image height")->check(CLI::Range(1, 4096))->capture_default_str();
  app.add_option("--frames", o.frames, "timed frames per setting")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--truth-rate", o.truth_rate, "reference samples per voxel for the ground truth")
      ->check(volren::kFinite & CLI::Range(1.0, 256.0))->capture_default_str();
  app.add_option("-o,--csv", o.csv, "where to write the CSV")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    std::string what = e.what();
    std::fprintf(stderr, "volren-study: error: arguments: %s\n", what.c_str());
    return 1;
  }
  try {
    const auto rows = volren::run_study(o);
    volren::write_study_csv(o.csv, rows);
    std::printf("volren-study: %zu settings written to %s\n", rows.size(), o.csv.c_str());
    return 0;
  } catch (const volren::InputError& e) {
    std::fprintf(stderr, "volren-study: error: %s: %s\n", e.where().c_str(), e.what());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "volren-study: error: OpenGL: %s\n", e.what());
  }
  return 1;
}
