// protocol.h - the browser viewer's messages (docs/viewer.md): what a client
// may send, validated, and what the server sends, as JSON text.
//
// Nothing here knows about sockets or rendering: the web server hands the
// text over, the serve loop acts on the parsed request.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "render/settings.h"

namespace volren {

// Bounds of what a client may ask for. Wider ones would let one message
// stall the renderer (64 slices per voxel) or lose the volume (zoom 1e-3).
struct ViewerLimits {
  static constexpr size_t max_message_bytes = 1024;
  static constexpr double max_abs_azimuth = 1e6;  // degrees; reduced modulo 360
  static constexpr double min_elevation = -90, max_elevation = 90;
  static constexpr double min_zoom = 0.05, max_zoom = 20;
  static constexpr double min_slices_per_voxel = 0.125, max_slices_per_voxel = 8;
};

// What the renderer shows: the camera and the knobs the page offers.
struct ViewState {
  double azimuth = 0, elevation = 0, zoom = 1;
  int preset = 0;  // index into the server's preset names
  double slices_per_voxel = 1;
  Target target = Target::rgba32f;
};

// {"type": "view", ...}: the steering client's camera; interacting is true
// while the user drags or turns the wheel.
struct ViewRequest {
  double azimuth, elevation, zoom;
  bool interacting;
};

// {"type": "settings", ...}: any of the three, at least one.
struct SettingsRequest {
  std::optional<int> preset;
  std::optional<double> slices_per_voxel;
  std::optional<Target> target;
};

using ClientMessage = std::variant<ViewRequest, SettingsRequest>;

// A message the server refuses; what() is one line, short enough for a
// WebSocket close reason (123 bytes).
class ProtocolError : public std::runtime_error {
 public:
  explicit ProtocolError(const std::string& what);
};

// Throws ProtocolError for anything but a valid view or settings message:
// not JSON, too long, unknown type or field, wrong types, out of bounds,
// unknown preset or target.
ClientMessage parse_client_message(std::string_view text, const std::vector<std::string>& presets);

// The state after a request (azimuth reduced to [0, 360)).
ViewState apply_request(ViewState s, const ClientMessage& m);

// Server messages. The role is "steer" or "watch".
// width x height: the refined frames' size, the page's canvas.
std::string hello_message(bool steering, const std::vector<std::string>& presets, const ViewState& s,
                          const std::string& format, int width, int height);
std::string role_message(bool steering);
std::string notice_message(const std::string& text);

// What one frame cost, sent just before its image.
struct FrameReport {
  long long seq = 0;
  bool refined = false;
  int width = 0, height = 0, ranks = 1;
  std::string format;  // "jpeg" or "png"
  size_t bytes = 0;
  ViewState state;
  double slices_per_voxel = 1;  // rendered: fewer than the state's while interacting
  std::string target;           // rendered to: the state's, or the target guard's promotion
  std::string warning;          // the target guard's, empty when the state's target is within 1/255
  // Slowest rank's render and read-back, then compositing, encoding, and
  // the whole frame at rank 0; setup: renderers built for this frame.
  double render_ms = 0, readback_ms = 0, composite_ms = 0, encode_ms = 0, frame_ms = 0, setup_ms = 0;
};
std::string frame_message(const FrameReport& r, const std::vector<std::string>& presets);

}  // namespace volren
