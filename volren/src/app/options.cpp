#include "app/options.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <thread>
#include <cstdio>
#include <vector>

#include "app/cli_checks.h"
#include "core/error.h"

namespace volren {

namespace {

std::array<double, 3> triple(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }



// CLI11's messages usually start with the option ("--size: ..."); otherwise
// the first option they mention is the place ("Could not convert: --view =
// abc"). Either way the message stays on one line.
InputError from_cli11(const CLI::ParseError& e) {
  std::string what = e.what();
  for (char& c : what)
    if (c == '\n') c = ' ';
  const size_t colon = what.find(": ");
  if (!what.empty() && what[0] == '-' && colon != std::string::npos)
    return InputError(what.substr(0, colon), what.substr(colon + 2));
  const size_t dash = what.find("--");
  if (dash != std::string::npos && what.find("not expected") == std::string::npos) {
    const size_t end = what.find_first_of(" =,", dash);
    return InputError(what.substr(dash, end - dash), what);
  }
  return InputError("arguments", what);
}

// The cores of this node shared by the ranks mpirun put on it.
int default_composite_threads() {
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  const int ranks = local ? std::max(1, std::atoi(local)) : 1;
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / ranks);
}

}  // namespace

bool composites_rgba8(CompositePixels p, Target rendered) {
  return p == CompositePixels::follow_target ? rendered == Target::rgba8 : p == CompositePixels::rgba8;
}

std::array<int, 2> parse_size(const std::string& s, const std::string& where) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(s.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 1 || h < 1 || w > 32768 || h > 32768)
    throw InputError(where, "expected WIDTHxHEIGHT with sides in 1..32768, got '" + s + "'");
  // A float target and its read-back take 32 bytes a pixel: stop at 2 GiB.
  constexpr int64_t kMaxPixels = int64_t(1) << 26;
  if (int64_t(w) * h > kMaxPixels)
    throw InputError(where, s + " is " + std::to_string(int64_t(w) * h) + " pixels; at most " +
                                std::to_string(kMaxPixels) + " (8192x8192) are supported");
  return {w, h};
}

std::optional<Options> parse_options(int argc, char** argv) {
  Options o;
  CLI::App app{"volren: texture-slicing volume renderer (one rank; see mpirun for several)", "volren"};
  app.set_version_flag("--version", "volren 0.1.0");
  std::string size = "512x512", classify = "post", target = "rgba32f", context = "osmesa", texture_format = "native";
  std::vector<double> view, background, range, spacing;
  std::vector<int64_t> dims;
  std::string type = "uint8", endian = "little";

  auto* in = app.add_option("-i,--input", o.scene.input,
                            "volume file: NRRD (.nrrd/.nhdr), or raw with --dims; a printf pattern such as "
                            "jet_%03d.nrrd plays the files from 0 on as a time series, one step per frame");
  auto* raw_dims = app.add_option("--dims", dims, "raw input: voxels X,Y,Z")->delimiter(',')->expected(3)->needs(in)
      ->check(CLI::Range(int64_t(1), int64_t(1) << 20));
  app.add_option("--type", type, "raw input: uint8|int8|uint16|int16|uint32|int32|float32|float64")
      ->capture_default_str()->needs(raw_dims);
  app.add_option("--endian", endian, "raw input: little|big")->capture_default_str()->needs(raw_dims);
  app.add_option("--spacing", spacing, "raw input: voxel spacing X,Y,Z")->delimiter(',')->expected(3)
      ->check(kPositive)->needs(raw_dims);
  auto* synth = app.add_option("--synthetic", o.scene.synthetic, "built-in field instead of a file")
                    ->check(CLI::IsMember({"sphere", "slab", "marschner-lobb", "turbulence"}))->excludes(in);
  app.add_option("--synthetic-size", o.scene.synthetic_size, "voxels per side of the built-in field")
      ->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_option("--time-steps", o.scene.time_steps,
                 "--synthetic turbulence: steps of its evolution, played one per frame")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_flag("--demo", o.scene.demo, "render the built-in demo: Marschner-Lobb, lit, view 30,25 (no file needed)")->excludes(in)->excludes(synth);
  app.add_option("--range", range,
                 "data values mapped to 0 and 1 (default: the volume's min,max; 0,1 for built-in fields)")
      ->delimiter(',')->expected(2)->check(kFinite);
  app.add_option("--tf", o.scene.tf, "transfer function: ct-bone|ct-soft|grey-ramp or a file of 'value r g b a' lines "
                 "(default: grey-ramp for files, a matching one for built-in fields)");

  app.add_option("--classify", classify, "pre|post|preintegrated")->capture_default_str();
  app.add_option("--target", target, "render target: rgba8|rgba16f|rgba32f")->capture_default_str();
  app.add_option("--texture-format", texture_format,
                 "the volume's 3D texture: native (8- and 16-bit data at its own width) or float")
      ->capture_default_str();
  app.add_flag("!--keep-target", o.render.promote_target,
               "render to --target even when its rounding is predicted to move the image by more than 1/255 "
               "(default: warn and render to the first of rgba16f, rgba32f within it)");
  app.add_option("--slices-per-voxel", o.render.slices_per_voxel, "slice planes per voxel")
      ->check(kFinite & CLI::Range(1.0 / 64, 64.0))->capture_default_str();
  app.add_flag("--lighting", o.render.lighting, "shade with gradients (central differences)");
  app.add_flag("!--no-skip-empty", o.render.skip_empty, "draw blocks the transfer function makes invisible too");
  app.add_option("--block-size", o.render.block_size, "voxels per empty-space block edge")
      ->check(CLI::Range(2, 1024))->capture_default_str();
  app.add_option("--texture-budget", o.render.texture_budget_mb, "MB of 3D texture per brick; larger volumes are bricked (0 = no limit)")
      ->check(CLI::Range(int64_t(0), int64_t(1) << 20))->capture_default_str();

  app.add_option("--size", size, "image WIDTHxHEIGHT")->capture_default_str();
  app.add_option("--view", view, "camera azimuth,elevation in degrees: azimuth about the world's z, elevation "
                               "towards +z (a NRRD's space directions place the volume in the world)")->delimiter(',')->expected(2)
      ->check(kFinite);
  app.add_option("--zoom", o.view.zoom,
                 "magnification (perspective: the eye moves in, and may enter the volume)")
      ->check(kFinite & CLI::Range(1e-3, 1e3))->capture_default_str();
  app.add_option("--fov", o.view.fov_deg, "perspective vertical field of view in degrees (0 = orthographic)")
      ->check(kFinite & CLI::Range(0.0, 170.0))->capture_default_str();
  app.add_option("--background", background, "background r,g,b in [0,1], added once at the end")
      ->delimiter(',')->expected(3)->check(kFinite & CLI::Range(0.0, 1.0));
  app.add_option("--context", context, "GL context: osmesa|egl|egl-device")->capture_default_str();
  std::string composite = "direct";
  std::string composite_help = "under mpirun, how the ranks composite:";
  for (const CompositeStrategyInfo& s : composite_strategies())
    composite_help += std::string("\n  ") + s.name + ": " + s.summary;
  app.add_option("--composite", composite, composite_help)->capture_default_str();
  std::string partition = "work";
  app.add_option("--partition", partition,
                 "under mpirun, how the ranks divide the volume: work (a k-d tree of bricks holding equal shares "
                 "of the voxels the transfer function can show; the viewer's other transfer functions and later "
                 "time steps keep these bricks; without empty-space skipping, the grid) or grid (an x*y*z grid of "
                 "equal bricks); the same image either way")
      ->capture_default_str();
  int radix = 0;
  app.add_option("--radix", radix,
                 "with --composite radixk: the most ranks in one round's group (default: 8, IceT's)")
      ->check(CLI::Range(2, 1 << 20));
  o.composite_threads = default_composite_threads();
  app.add_option("--composite-threads", o.composite_threads,
                 "under mpirun: threads that blend on each rank (default: the cores per rank on this node)")
      ->check(CLI::Range(1, 256))->capture_default_str();
  std::string composite_sparse = "auto";
  app.add_option("--composite-sparse", composite_sparse,
                 "under mpirun: send layers as runs of empty and active pixels (on), every pixel (off), or runs "
                 "when few enough pixels are active (auto); the same image either way")
      ->check(CLI::IsMember({"auto", "on", "off"}))->capture_default_str();
  std::string composite_pixels;
  app.add_option("--composite-pixels", composite_pixels,
                 "under mpirun: pixels the ranks exchange and blend, rgba8 (4 bytes, exact x/255 over) or "
                 "rgba32f (16 bytes) (default: rgba8 when the frames render to rgba8, else rgba32f)")
      ->check(CLI::IsMember({"rgba8", "rgba32f"}));
  app.add_option("--stats-json", o.stats_json,
                 "under mpirun: write the partition (grid or work, volume, the rank grid where it is one, ghost, "
                 "each rank's brick and texture region), huge pages, each rank's setup, partition time, visible voxels "
                 "and peak memory, and each frame's render, readback, sync wait, transport, blend, collect times, "
                 "bytes sent and read-back rectangle, per rank, as JSON");

  app.add_option("-o,--output", o.output.png, "write the image as PNG (a printf pattern such as f_%03d.png: every frame)");
  app.add_option("--png-bits", o.output.png_bits, "PNG bits per channel: 8|16")
      ->check(CLI::IsMember({8, 16}))->capture_default_str();
  app.add_option("--nrrd", o.output.nrrd, "write the float image (premultiplied RGBA) as NRRD (a pattern: every frame)");
  app.add_flag("--stats", o.output.stats,
               "print where setup's time went, whether large allocations are on transparent huge pages (volren "
               "runs itself once more with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 where the kernel gives them on "
               "request; a GLIBC_TUNABLES naming it is kept, =0 turns it off), the time breakdown per frame and "
               "the peak memory");
  app.add_option("--frames", o.output.frames,
                 "render N frames: an orbit (benchmarks), or for a time series one step per frame")
      ->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_flag("--reference", o.output.reference,
               "render one frame with the CPU double-precision ray caster (post-classification, "
               "exact TF; --classify, --target and --frames do not apply)");
  app.add_option("--reference-rate", o.output.reference_rate, "reference samples per voxel (0 = --slices-per-voxel)")
      ->check(kFinite & CLI::Range(0.0, 1024.0));

  auto* serve = app.add_flag("--serve", o.serve.enabled,
                             "keep running and serve a browser viewer (drag to rotate, wheel to zoom) until "
                             "SIGINT/SIGTERM; see docs/viewer.md");
  app.add_option("--bind", o.serve.bind, "--serve: the address to listen on (0.0.0.0 exposes it to the network)")
      ->capture_default_str()->needs(serve);
  app.add_option("--port", o.serve.port, "--serve: the TCP port (0: any free one, printed)")
      ->check(CLI::Range(0, 65535))->capture_default_str()->needs(serve);
  app.add_flag("--token", o.serve.token,
               "--serve: require a secret on the URL and the socket: $VOLREN_TOKEN, or a random one (printed)")
      ->needs(serve);
  for (const char* batch_only : {"--reference", "--frames", "--output", "--nrrd", "--stats-json"}) serve->excludes(batch_only);
  app.add_option("--stream-format", o.serve.format, "--serve: frames as jpeg|png")
      ->check(CLI::IsMember({"jpeg", "png"}))->capture_default_str()->needs(serve);
  app.add_option("--jpeg-quality", o.serve.jpeg_quality, "--serve: JPEG quality 1..100")
      ->check(CLI::Range(1, 100))->capture_default_str()->needs(serve);
  app.add_option("--interactive-scale", o.serve.interactive_scale,
                 "--serve: image side while the user drags, as a share of --size (the page upscales)")
      ->check(kFinite & CLI::Range(0.05, 1.0))->capture_default_str()->needs(serve);
  app.add_option("--interactive-slices", o.serve.interactive_slices,
                 "--serve: slices per voxel while the user drags, as a share of the refined ones")
      ->check(kFinite & CLI::Range(0.05, 1.0))->capture_default_str()->needs(serve);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    app.exit(e);
    return std::nullopt;
  } catch (const CLI::CallForVersion& e) {
    app.exit(e);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw from_cli11(e);
  }

  if (!dims.empty()) {
    RawFormat raw;
    raw.dims = {dims[0], dims[1], dims[2]};
    raw.type = parse_voxel_type(type, "--type");
    raw.big_endian = parse_endian(endian, "--endian");
    if (!spacing.empty()) raw.spacing = triple(spacing);
    o.scene.raw = raw;
  }
  if (!range.empty()) {
    if (!(range[1] > range[0])) throw InputError("--range", "expected lo,hi with lo < hi");
    o.scene.range = std::array<double, 2>{range[0], range[1]};
  }
  if (o.scene.input.empty() && o.scene.synthetic.empty() && !o.scene.demo)
    throw InputError("arguments", "no volume: give --input FILE, --synthetic NAME or --demo (see --help)");
  o.render.classification = parse_classification(classify);
  o.render.target = parse_target(target);
  o.render.texture_format = parse_texture_format(texture_format);
  o.context = parse_context_platform(context);
  o.partition = parse_partition(partition);
  o.composite = parse_composite_strategy(composite, radix);
  o.composite_format = parse_layer_format(composite_sparse);
  o.composite_pixels = composite_pixels.empty()     ? CompositePixels::follow_target
                       : composite_pixels == "rgba8" ? CompositePixels::rgba8
                                                     : CompositePixels::rgba32f;
  const auto wh = parse_size(size, "--size");
  o.view.width = wh[0];
  o.view.height = wh[1];
  if (!view.empty()) {
    o.view.azimuth_deg = view[0];
    o.view.elevation_deg = view[1];
  } else if (o.scene.demo) {
    o.view.azimuth_deg = 30;
    o.view.elevation_deg = 25;
  }
  if (o.scene.demo) o.render.lighting = true;
  if (!background.empty()) o.output.background = triple(background);
  return o;
}

}  // namespace volren
