#include "serve/protocol.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace volren {

using nlohmann::json;

ProtocolError::ProtocolError(const std::string& what) : std::runtime_error(what.substr(0, 123)) {}

namespace {

// The first character that would break a one-line reason is cut off.
std::string shown(std::string s) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return s.size() > 24 ? s.substr(0, 24) + "..." : s;
}

double number_in(const json& m, const char* key, double lo, double hi) {
  const json& v = m.at(key);
  if (!v.is_number()) throw ProtocolError(std::string(key) + ": expected a number");
  const double d = v.get<double>();
  if (!(d >= lo && d <= hi))
    throw ProtocolError(std::string(key) + ": " + shown(v.dump()) + " is outside [" + shown(json(lo).dump()) + ", " +
                        shown(json(hi).dump()) + "]");
  return d;
}

void only_fields(const json& m, const std::set<std::string>& allowed, bool all_required) {
  for (const auto& [key, value] : m.items())
    if (!allowed.count(key)) throw ProtocolError("unknown field '" + shown(key) + "'");
  if (all_required)
    for (const std::string& key : allowed)
      if (!m.contains(key)) throw ProtocolError("missing field '" + key + "'");
}

ViewRequest parse_view(const json& m) {
  using L = ViewerLimits;
  only_fields(m, {"type", "azimuth", "elevation", "zoom", "interacting"}, true);
  if (!m["interacting"].is_boolean()) throw ProtocolError("interacting: expected true or false");
  return {number_in(m, "azimuth", -L::max_abs_azimuth, L::max_abs_azimuth),
          number_in(m, "elevation", L::min_elevation, L::max_elevation),
          number_in(m, "zoom", L::min_zoom, L::max_zoom), m["interacting"].get<bool>()};
}

std::string string_field(const json& m, const char* key) {
  if (!m[key].is_string()) throw ProtocolError(std::string(key) + ": expected a string");
  return m[key].get<std::string>();
}

SettingsRequest parse_settings(const json& m, const std::vector<std::string>& presets) {
  using L = ViewerLimits;
  only_fields(m, {"type", "preset", "slices_per_voxel", "target"}, false);
  SettingsRequest r;
  if (m.contains("preset")) {
    const std::string name = string_field(m, "preset");
    for (size_t i = 0; i < presets.size(); ++i)
      if (presets[i] == name) r.preset = static_cast<int>(i);
    if (!r.preset) throw ProtocolError("preset: unknown '" + shown(name) + "'");
  }
  if (m.contains("slices_per_voxel"))
    r.slices_per_voxel = number_in(m, "slices_per_voxel", L::min_slices_per_voxel, L::max_slices_per_voxel);
  if (m.contains("target")) {
    const std::string name = string_field(m, "target");
    for (Target t : {Target::rgba8, Target::rgba16f, Target::rgba32f})
      if (name == target_name(t)) r.target = t;
    if (!r.target) throw ProtocolError("target: unknown '" + shown(name) + "'");
  }
  if (!r.preset && !r.slices_per_voxel && !r.target)
    throw ProtocolError("settings: give preset, slices_per_voxel or target");
  return r;
}

json state_json(const ViewState& s, const std::vector<std::string>& presets) {
  return {{"azimuth", s.azimuth},
          {"elevation", s.elevation},
          {"zoom", s.zoom},
          {"preset", presets.at(static_cast<size_t>(s.preset))},
          {"slices_per_voxel", s.slices_per_voxel},
          {"target", target_name(s.target)}};
}

}  // namespace

ClientMessage parse_client_message(std::string_view text, const std::vector<std::string>& presets) {
  if (text.size() > ViewerLimits::max_message_bytes)
    throw ProtocolError("message of " + std::to_string(text.size()) + " bytes; at most " +
                        std::to_string(ViewerLimits::max_message_bytes));
  const json m = json::parse(text.begin(), text.end(), nullptr, false);
  if (m.is_discarded()) throw ProtocolError("not JSON");
  if (!m.is_object()) throw ProtocolError("expected a JSON object");
  if (!m.contains("type") || !m["type"].is_string()) throw ProtocolError("missing string field 'type'");
  const std::string type = m["type"].get<std::string>();
  if (type == "view") return parse_view(m);
  if (type == "settings") return parse_settings(m, presets);
  throw ProtocolError("unknown type '" + shown(type) + "'");
}

ViewState apply_request(ViewState s, const ClientMessage& m) {
  if (const auto* v = std::get_if<ViewRequest>(&m)) {
    s.azimuth = std::fmod(v->azimuth, 360.0);
    if (s.azimuth < 0) s.azimuth += 360.0;
    s.elevation = v->elevation;
    s.zoom = v->zoom;
  } else {
    const auto& r = std::get<SettingsRequest>(m);
    if (r.preset) s.preset = *r.preset;
    if (r.slices_per_voxel) s.slices_per_voxel = *r.slices_per_voxel;
    if (r.target) s.target = *r.target;
  }
  return s;
}

std::string hello_message(bool steering, const std::vector<std::string>& presets, const ViewState& s,
                          const std::string& format, int width, int height) {
  using L = ViewerLimits;
  const json limits = {{"elevation", {L::min_elevation, L::max_elevation}},
                       {"zoom", {L::min_zoom, L::max_zoom}},
                       {"slices_per_voxel", {L::min_slices_per_voxel, L::max_slices_per_voxel}},
                       {"max_message_bytes", L::max_message_bytes}};
  return json{{"type", "hello"},
              {"role", steering ? "steer" : "watch"},
              {"presets", presets},
              {"targets", {"rgba8", "rgba16f", "rgba32f"}},
              {"limits", limits},
              {"format", format},
              {"width", width},
              {"height", height},
              {"state", state_json(s, presets)}}
      .dump();
}

std::string role_message(bool steering) { return json{{"type", "role"}, {"role", steering ? "steer" : "watch"}}.dump(); }

std::string notice_message(const std::string& text) { return json{{"type", "notice"}, {"text", text}}.dump(); }

std::string frame_message(const FrameReport& r, const std::vector<std::string>& presets) {
  const json stats = {{"render_ms", r.render_ms},   {"readback_ms", r.readback_ms}, {"composite_ms", r.composite_ms},
                      {"encode_ms", r.encode_ms},   {"frame_ms", r.frame_ms},       {"setup_ms", r.setup_ms}};
  return json{{"type", "frame"},
              {"seq", r.seq},
              {"quality", r.refined ? "refined" : "interactive"},
              {"width", r.width},
              {"height", r.height},
              {"ranks", r.ranks},
              {"format", r.format},
              {"bytes", r.bytes},
              {"slices_per_voxel", r.slices_per_voxel},
              {"target", r.target},
              {"warning", r.warning},
              {"state", state_json(r.state, presets)},
              {"stats", stats}}
      .dump();
}

}  // namespace volren
