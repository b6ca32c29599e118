// The viewer's client messages on any bytes: a request within the bounds
// (which then applies to a state that stays within them) or a
// ProtocolError with a one-line reason that fits a close frame.
#include <cmath>
#include <string_view>

#include "serve/protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using volren::ViewerLimits;
  static const std::vector<std::string> presets = {"default", "ct-bone", "ct-soft", "grey-ramp"};
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const volren::ClientMessage m = volren::parse_client_message(text, presets);
    const volren::ViewState s = volren::apply_request(volren::ViewState{}, m);
    const bool inside = s.azimuth >= 0 && s.azimuth < 360 && s.elevation >= ViewerLimits::min_elevation &&
                        s.elevation <= ViewerLimits::max_elevation && s.zoom >= ViewerLimits::min_zoom &&
                        s.zoom <= ViewerLimits::max_zoom && s.slices_per_voxel >= ViewerLimits::min_slices_per_voxel &&
                        s.slices_per_voxel <= ViewerLimits::max_slices_per_voxel && s.preset >= 0 &&
                        s.preset < static_cast<int>(presets.size());
    if (!inside || size > ViewerLimits::max_message_bytes) __builtin_trap();
  } catch (const volren::ProtocolError& e) {
    const std::string_view why = e.what();
    if (why.empty() || why.size() > 123 || why.find('\n') != std::string_view::npos) __builtin_trap();
  }
  return 0;
}
