#include "app/serve_loop.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "app/frame_pipeline.h"
#include "app/interrupt.h"
#include "app/rank_volume.h"
#include "app/scene_setup.h"
#include "core/error.h"
#include "core/timing.h"
#include "io/image_writer.h"
#include "serve/page.h"
#include "serve/protocol.h"
#include "serve/steering.h"
#include "web_server.h"

namespace volren {

namespace {

// A drag that holds still this long is refined, as is one whose client left.
constexpr auto kRefineAfter = std::chrono::milliseconds(300);
// How often rank 0 looks for SIGINT/SIGTERM while no request comes.
constexpr auto kPoll = std::chrono::milliseconds(50);

// What every rank renders next; rank 0 broadcasts it.
struct FrameCommand {
  int32_t quit = 0, refined = 1, preset = 0, target = 0, width = 0, height = 0;
  double azimuth = 0, elevation = 0, zoom = 1, slices_per_voxel = 1;
};

// Rank 0's command to every rank (nothing to do on one process).
void broadcast(MpiSession* mpi, FrameCommand& c) {
  if (mpi) mpi->broadcast(&c, sizeof c);
}

// The page's transfer functions: the presets, after the one the command line
// gave when it is not a preset ("file", or the scene's "default").
struct PresetList {
  std::vector<std::string> names;
  std::vector<TransferFunction> tfs;
  int initial = 0;
};

PresetList presets_for(const SceneOptions& s, const TransferFunction& start) {
  PresetList p;
  const std::vector<std::string> names = TransferFunction::preset_names();
  if (std::find(names.begin(), names.end(), s.tf) == names.end()) {
    p.names.push_back(s.tf.empty() ? "default" : "file");
    p.tfs.push_back(start);
  }
  for (const std::string& n : names) {
    if (n == s.tf) p.initial = static_cast<int>(p.names.size());
    p.names.push_back(n);
    p.tfs.push_back(TransferFunction::preset(n));
  }
  return p;
}

// The slowest rank's figure (collective), at rank 0.
double slowest(MpiSession* mpi, double mine) {
  if (!mpi) return mine;
  const std::vector<double> all = mpi->gather(mine);
  return all.empty() ? mine : *std::max_element(all.begin(), all.end());
}

// What the viewer shows of a frame, with the slowest rank's figures (but the
// compositing's, which are rank 0's).
struct ShownFrame {
  Image image;
  double render_ms = 0, readback_ms = 0, composite_ms = 0, setup_ms = 0;
  Target target = Target::rgba32f;
  std::string target_warning;
};

// Collective under mpirun: every rank renders the same command.
ShownFrame render_command(FramePipeline& pipeline, MpiSession* mpi, const Options& o, const FrameCommand& c) {
  ViewParams v = o.view;
  v.azimuth_deg = c.azimuth;
  v.elevation_deg = c.elevation;
  v.zoom = c.zoom;
  v.width = c.width;
  v.height = c.height;
  FrameRequest request = pipeline.request(v);
  request.tf = c.preset;
  request.target = static_cast<Target>(c.target);
  request.slices_per_voxel = c.slices_per_voxel;
  FrameResult r = pipeline.render(request);
  ShownFrame shown;
  shown.image = std::move(r.image);
  shown.composite_ms = r.composite_ms;
  shown.render_ms = slowest(mpi, r.render.geometry_ms + r.render.upload_ms + r.render.draw_ms);
  shown.readback_ms = slowest(mpi, r.render.readback_ms);
  shown.setup_ms = slowest(mpi, r.setup_ms);
  shown.target = r.target;
  shown.target_warning = std::move(r.target_warning);
  return shown;
}

FrameCommand command_for(const ViewState& s, bool refined, const Options& o) {
  FrameCommand c;
  c.refined = refined;
  c.preset = s.preset;
  c.target = static_cast<int32_t>(s.target);
  const double scale = refined ? 1.0 : o.serve.interactive_scale;
  c.width = std::max(1, static_cast<int>(std::lround(o.view.width * scale)));
  c.height = std::max(1, static_cast<int>(std::lround(o.view.height * scale)));
  c.azimuth = s.azimuth;
  c.elevation = s.elevation;
  c.zoom = s.zoom;
  c.slices_per_voxel = s.slices_per_voxel * (refined ? 1.0 : o.serve.interactive_slices);
  return c;
}

// Characters that survive a URL's query unescaped.
bool url_safe(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_' ||
           c == '.' || c == '~';
  });
}

// $VOLREN_TOKEN, or 128 random bits as hex; empty without --token.
std::string serve_token(const ServeOptions& s) {
  if (!s.token) return "";
  if (const char* env = std::getenv("VOLREN_TOKEN")) {
    const std::string t = env;
    if (t.size() < 8 || t.size() > 128 || !url_safe(t))
      throw InputError("VOLREN_TOKEN", "expected 8..128 characters of A-Z a-z 0-9 - _ . ~");
    return t;
  }
  return web::random_token();
}

// The viewer's web server; an address it cannot use is a bad --bind or --port.
std::unique_ptr<web::WebServer> start_server(const web::WebServerConfig& config, const web::WebServerHandlers& handlers) {
  try {
    return std::make_unique<web::WebServer>(config, std::string(viewer_page()), handlers);
  } catch (const web::AddressError& e) {
    throw InputError(e.where(), e.what());
  }
}

// Rank 0: the web server, the steering client's requests, the frames.
int lead(const Options& o, FramePipeline& pipeline, MpiSession* mpi, const PresetList& presets,
         const InterruptGuard& interrupt) {
  const ViewState initial{o.view.azimuth_deg, o.view.elevation_deg, o.view.zoom, presets.initial,
                          o.render.slices_per_voxel, o.render.target};
  SteeringInbox inbox(initial);
  web::WebServerHandlers handlers;
  handlers.hello = [&](bool steering) {
    return hello_message(steering, presets.names, inbox.snapshot().state, o.serve.format, o.view.width,
                         o.view.height);
  };
  handlers.role = [](bool steering) { return role_message(steering); };
  using web::ClientReply;
  handlers.message = [&](const std::string& text, bool steering) -> ClientReply {
    ClientMessage m;
    try {
      m = parse_client_message(text, presets.names);
    } catch (const ProtocolError& e) {
      return {ClientReply::Action::close, e.what()};
    }
    if (!steering) return {ClientReply::Action::notice, notice_message("another client steers; this one watches")};
    inbox.post(m);
    return {};
  };
  web::WebServerConfig config;
  config.name = "volren";
  config.bind = o.serve.bind;
  config.port = static_cast<uint16_t>(o.serve.port);
  config.token = serve_token(o.serve);
  config.max_message_bytes = ViewerLimits::max_message_bytes;
  const std::unique_ptr<web::WebServer> server = start_server(config, handlers);
  const RankVolume& rv = pipeline.volume();
  std::printf("volren: serving %s on %d rank%s at %s%s (SIGINT or SIGTERM stops)\n", rv.scene.description.c_str(),
              pipeline.ranks(), pipeline.ranks() > 1 ? "s" : "", web::page_url(o.serve.bind, server->port(), config.token).c_str(),
              o.serve.bind == "0.0.0.0" || o.serve.bind == "::" ? ", every interface" : "");
  std::fflush(stdout);

  long long seq = 0;
  uint64_t rendered_version = 0;
  bool shown_refined = false, first = true;
  while (!interrupt.interrupted()) {
    const SteeringInbox::Snapshot snap = first ? inbox.snapshot() : inbox.wait_for_change(rendered_version, kPoll);
    const bool changed = first || snap.version != rendered_version;
    const bool still = !snap.interacting || SteeringInbox::Clock::now() - snap.changed >= kRefineAfter;
    if (!changed && (shown_refined || !still)) continue;
    const bool refined = !snap.interacting || (!changed && still);
    first = false;
    const auto start = Clock::now();
    FrameCommand c = command_for(snap.state, refined, o);
    broadcast(mpi, c);
    ShownFrame r = render_command(pipeline, mpi, o, c);
    const auto encode_start = Clock::now();
    add_background(r.image, o.output.background);
    const std::vector<uint8_t> bytes =
        o.serve.format == "png" ? encode_png(r.image, 8) : encode_jpeg(r.image, o.serve.jpeg_quality);
    FrameReport report;
    report.seq = seq++;
    report.refined = refined;
    report.width = c.width;
    report.height = c.height;
    report.ranks = pipeline.ranks();
    report.format = o.serve.format;
    report.bytes = bytes.size();
    report.state = snap.state;
    report.slices_per_voxel = c.slices_per_voxel;
    report.target = target_name(r.target);
    report.warning = r.target_warning;
    report.render_ms = r.render_ms;
    report.readback_ms = r.readback_ms;
    report.composite_ms = r.composite_ms;
    report.setup_ms = r.setup_ms;
    report.encode_ms = ms_since(encode_start);
    report.frame_ms = ms_since(start);
    server->publish(frame_message(report, presets.names), std::string(bytes.begin(), bytes.end()));
    rendered_version = snap.version;
    shown_refined = refined;
  }
  FrameCommand quit;
  quit.quit = 1;
  broadcast(mpi, quit);
  std::fprintf(stderr, "volren: stopped serving after %lld frames\n", seq);
  return 0;
}

}  // namespace

int run_serve(const Options& o, MpiSession* mpi) {
  // Pre-integration reads further beyond a brick with fewer slices: cut the
  // bricks for the fewest the viewer can ask for.
  Options loading = o;
  loading.render.slices_per_voxel =
      std::min(o.render.slices_per_voxel, ViewerLimits::min_slices_per_voxel) * o.serve.interactive_slices;
  RankVolume rv = mpi ? load_rank_volume(loading, *mpi) : load_whole_volume(loading);
  const PresetList presets = presets_for(o.scene, rv.scene.tf);
  FramePipeline pipeline(o, mpi, std::move(rv), presets.tfs);
  // Every rank: mpirun passes the signal on, and rank 0 ends the loop.
  const InterruptGuard interrupt;
  if (pipeline.rank() == 0) return lead(o, pipeline, mpi, presets, interrupt);
  for (;;) {  // the other ranks render what rank 0 sends until it says quit
    FrameCommand c;
    broadcast(mpi, c);
    if (c.quit) return 0;
    render_command(pipeline, mpi, o, c);
  }
}

}  // namespace volren
