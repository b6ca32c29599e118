// vec.h - the small amount of 3D math volren needs, in double precision.
#pragma once

#include <array>
#include <cmath>

namespace volren {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline Vec3 operator*(double s, Vec3 a) { return a * s; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalize(Vec3 a) { return a * (1.0 / length(a)); }

// A 3x3 matrix by its columns: M * v = col[0] v.x + col[1] v.y + col[2] v.z.
struct Mat3 {
  std::array<Vec3, 3> col{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
  Vec3 operator*(Vec3 v) const { return col[0] * v.x + col[1] * v.y + col[2] * v.z; }
  // The transpose's product: (dot(col[0], v), dot(col[1], v), dot(col[2], v)).
  Vec3 transposed_times(Vec3 v) const { return {dot(col[0], v), dot(col[1], v), dot(col[2], v)}; }
  double determinant() const { return dot(col[0], cross(col[1], col[2])); }
  // The inverse's transpose (its columns are the inverse's rows), so that
  // M^-1 v = inverse_transposed().transposed_times(v).
  Mat3 inverse_transposed() const {
    const double det = determinant();
    return {{cross(col[1], col[2]) * (1 / det), cross(col[2], col[0]) * (1 / det), cross(col[0], col[1]) * (1 / det)}};
  }
  bool operator==(const Mat3& o) const {
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r)
        if (col[c][r] != o.col[c][r]) return false;
    return true;
  }
};

// Column-major 4x4, as GL expects it: m[col * 4 + row].
struct Mat4 {
  std::array<double, 16> m{};
  static Mat4 identity() {
    Mat4 r;
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1;
    return r;
  }
  double& at(int row, int col) { return m[col * 4 + row]; }
  double at(int row, int col) const { return m[col * 4 + row]; }
};

inline Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a.at(i, k) * b.at(k, j);
      r.at(i, j) = s;
    }
  return r;
}

// An axis-aligned box in world units.
struct Box {
  Vec3 lo, hi;
  Vec3 centre() const { return (lo + hi) * 0.5; }
  Vec3 corner(int i) const { return {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}; }
  // Half-open, so that neighbouring boxes never both own a point.
  bool contains(Vec3 p) const {
    return p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y && p.z >= lo.z && p.z < hi.z;
  }
};

}  // namespace volren
