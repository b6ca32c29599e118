#include "classify/transfer_function.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <string_view>

#include "core/error.h"
#include "core/input_file.h"

namespace volren {
namespace {

constexpr std::array<const char*, 5> kFieldNames = {"value", "red", "green", "blue", "alpha"};

std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string_view trim(std::string_view s) {
  const char* ws = " \t\r\n\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

std::vector<std::string_view> split_fields(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    size_t j = i;
    while (j < s.size() && s[j] != ' ' && s[j] != '\t') ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// from_chars is locale-independent (strtod would take "0,5" in some locales).
bool parse_number(std::string_view tok, double& out) {
  if (tok.size() > 1 && tok[0] == '+' && tok[1] != '-' && tok[1] != '+') tok.remove_prefix(1);
  const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return ec == std::errc() && end == tok.data() + tok.size();
}

std::array<double, 5> fields_of(const ControlPoint& p) {
  return {p.value, p.colour.r, p.colour.g, p.colour.b, p.colour.a};
}

// Why point k cannot follow points[0..k), or "" if it can.
std::string point_problem(const std::vector<ControlPoint>& pts, size_t k) {
  const auto f = fields_of(pts[k]);
  for (size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f[i])) return std::string(kFieldNames[i]) + " " + number_text(f[i]) + " is not finite";
    if (f[i] < 0.0 || f[i] > 1.0)
      return std::string(kFieldNames[i]) + " " + number_text(f[i]) + " is outside [0,1]";
  }
  const double v = pts[k].value;
  if (k >= 1 && v < pts[k - 1].value)
    return "value " + number_text(v) + " is below the previous value " + number_text(pts[k - 1].value);
  if (k >= 2 && v == pts[k - 1].value && v == pts[k - 2].value)
    return "value " + number_text(v) + " appears three times (a step uses exactly two points)";
  return {};
}

const char* const kNoPoints = "no control points (expected lines of 'value r g b a')";

// Parses one non-blank, comment-free line; throws with the line's `where`.
ControlPoint parse_point(std::string_view line, const std::string& where) {
  const auto toks = split_fields(line);
  if (toks.size() != 5) throw InputError(where, "expected 'value r g b a', got '" + printable(line) + "'");
  std::array<double, 5> f{};
  for (size_t i = 0; i < 5; ++i)
    if (!parse_number(toks[i], f[i]))
      throw InputError(where, std::string("expected a number for ") + kFieldNames[i] + ", got '" +
                                  printable(toks[i]) + "'");
  return {f[0], {f[1], f[2], f[3], f[4]}};
}

Rgba lerp(const Rgba& a, const Rgba& b, double t) {
  auto mix = [t](double x, double y) { return x + (y - x) * t; };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

struct Preset {
  const char* name;
  std::vector<ControlPoint> points;
};

const std::vector<Preset>& presets() {
  static const std::vector<Preset> table = {
      {"ct-bone", {{0, {0, 0, 0, 0}}, {0.2, {0.9, 0.8, 0.7, 0}}, {0.3, {1, 0.9, 0.8, 0.3}}, {1, {1, 1, 1, 0.8}}}},
      {"ct-soft",
       {{0, {0, 0, 0, 0}},
        {0.04, {0.8, 0.3, 0.2, 0}},
        {0.1, {0.9, 0.5, 0.4, 0.02}},
        {0.2, {1, 0.8, 0.6, 0.05}},
        {0.3, {1, 1, 1, 0.3}},
        {1, {1, 1, 1, 0.6}}}},
      {"grey-ramp", {{0, {0, 0, 0, 0}}, {1, {1, 1, 1, 0.2}}}},
  };
  return table;
}

}  // namespace

TransferFunction::TransferFunction(std::vector<ControlPoint> points, const std::string& where)
    : points_(std::move(points)) {
  if (points_.empty()) throw InputError(where, kNoPoints);
  for (size_t k = 0; k < points_.size(); ++k) {
    const std::string problem = point_problem(points_, k);
    if (!problem.empty()) throw InputError(where, "point " + std::to_string(k + 1) + ": " + problem);
  }
}

Rgba TransferFunction::at(double v) const {
  if (!(v >= points_.front().value)) return points_.front().colour;
  // First point strictly above v, so at a step v == value lands on the right side.
  const auto hi = std::upper_bound(points_.begin(), points_.end(), v,
                                   [](double x, const ControlPoint& p) { return x < p.value; });
  if (hi == points_.end()) return points_.back().colour;
  const auto lo = hi - 1;
  return lerp(lo->colour, hi->colour, (v - lo->value) / (hi->value - lo->value));
}

double TransferFunction::max_alpha(double lo, double hi) const {
  if (std::isnan(lo) || std::isnan(hi)) return max_alpha(-1.0, 2.0);
  if (lo > hi) std::swap(lo, hi);
  // Linear pieces peak at their ends: the interval ends and the points inside.
  // A point at exactly hi counts (the left side of a step is approached from
  // below); one at exactly lo only through at(lo).
  double m = std::max(at(lo).a, at(hi).a);
  for (const ControlPoint& p : points_)
    if (p.value > lo && p.value <= hi) m = std::max(m, p.colour.a);
  return m;
}

TransferFunction TransferFunction::parse(std::istream& in, const std::string& where) {
  std::vector<ControlPoint> pts;
  std::string raw;
  for (int line_no = 1; std::getline(in, raw); ++line_no) {
    const std::string_view line = trim(std::string_view(raw).substr(0, raw.find('#')));
    if (line.empty()) continue;
    const std::string line_where = where + ":" + std::to_string(line_no);
    pts.push_back(parse_point(line, line_where));
    const std::string problem = point_problem(pts, pts.size() - 1);
    if (!problem.empty()) throw InputError(line_where, problem);
  }
  if (in.bad()) throw InputError(where, "read error");
  if (pts.empty()) throw InputError(where, kNoPoints);
  return TransferFunction(std::move(pts), where);
}

TransferFunction TransferFunction::load(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  return parse(in, path);
}

TransferFunction TransferFunction::preset(const std::string& name) {
  for (const Preset& p : presets())
    if (name == p.name) return TransferFunction(p.points, p.name);
  std::string list;
  for (const std::string& n : preset_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("--tf", "unknown preset '" + printable(name) + "' (presets: " + list + ") and no such file");
}

std::vector<std::string> TransferFunction::preset_names() {
  std::vector<std::string> names;
  for (const Preset& p : presets()) names.emplace_back(p.name);
  return names;
}

TransferFunction TransferFunction::step(double threshold, Rgba inside) {
  const Rgba outside{inside.r, inside.g, inside.b, 0.0};
  return TransferFunction({{threshold, outside}, {threshold, inside}}, "step transfer function");
}

}  // namespace volren
