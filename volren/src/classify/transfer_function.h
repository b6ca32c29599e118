// transfer_function.h - a piecewise linear map from normalized value to RGBA.
//
// Values are in [0,1] (data normalized by one global range). Colours are
// straight (not premultiplied); alpha is the opacity of a segment of the
// reference length (one voxel of the smallest spacing).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace volren {

struct Rgba {
  double r, g, b, a;
};

struct ControlPoint {
  double value;
  Rgba colour;
};

class TransferFunction {
 public:
  // Throws InputError(where, ...) unless the points are valid (see parse).
  explicit TransferFunction(std::vector<ControlPoint> points,
                            const std::string& where = "transfer function");

  // Linear between points, clamped outside; at a step (two points with one
  // value) v >= value takes the right side. NaN maps to the first point.
  Rgba at(double v) const;

  // Supremum of at(v).a over v in [lo, hi]; exact, steps included.
  double max_alpha(double lo, double hi) const;

  const std::vector<ControlPoint>& points() const { return points_; }

  // Text: one "value r g b a" per line, '#' comments and blank lines allowed.
  static TransferFunction parse(std::istream& in, const std::string& where);
  static TransferFunction load(const std::string& path);
  static TransferFunction preset(const std::string& name);
  static std::vector<std::string> preset_names();

  // Transparent below threshold, `inside` at and above it.
  static TransferFunction step(double threshold, Rgba inside);

 private:
  std::vector<ControlPoint> points_;
};

}  // namespace volren
