#include "scene/synthetic.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/error.h"

namespace volren {
namespace {

Volume make_cube(int n, const std::string& where) {
  if (n < 1 || n > kMaxFieldSize)
    throw InputError(where, "volume size " + std::to_string(n) + " is outside [1, " +
                                std::to_string(kMaxFieldSize) + "]");
  Volume v;
  v.dims = {n, n, n};
  v.spacing = {1, 1, 1};
  v.source_type = VoxelType::f32;
  v.values = std::vector<float>(static_cast<size_t>(n) * n * n);
  return v;
}

// Fills every voxel with f(x, y, z) at its centre, in voxel units.
template <class F>
Volume field(int n, const std::string& where, F f) {
  Volume v = make_cube(n, where);
  std::vector<float>& values = v.floats();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) values[v.index(x, y, z)] = static_cast<float>(f(x + 0.5, y + 0.5, z + 0.5));
  return v;
}

double ramp(double signed_distance) { return std::clamp(0.5 + signed_distance / kRampWidth, 0.0, 1.0); }

// --- turbulence: value noise on a lattice per octave, blended in time ---

constexpr int kOctaves = 5;
constexpr double kBaseCells = 4.0;  // lattice cells across the volume at octave 0

uint64_t splitmix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

double lattice_value(uint32_t seed, int octave, int64_t gx, int64_t gy, int64_t gz, int64_t gt) {
  uint64_t h = splitmix(seed);
  for (int64_t c : {int64_t{octave}, gx, gy, gz, gt}) h = splitmix(h ^ static_cast<uint64_t>(c));
  return static_cast<double>(h >> 11) * 0x1p-53;
}

// Quintic fade: C2, so the noise is smooth in space and time.
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }

double lerp(double a, double b, double t) { return a + (b - a) * t; }

// One octave's lattice (side l), already blended between its two time slices.
std::vector<double> octave_lattice(uint32_t seed, int octave, int l, double time) {
  const double tt = time * std::ldexp(1.0, octave);
  const double t0 = std::floor(tt);
  const double wt = fade(tt - t0);
  const auto g0 = static_cast<int64_t>(t0);
  std::vector<double> lat(static_cast<size_t>(l) * l * l);
  for (int z = 0; z < l; ++z)
    for (int y = 0; y < l; ++y)
      for (int x = 0; x < l; ++x)
        lat[(static_cast<size_t>(z) * l + y) * l + x] =
            lerp(lattice_value(seed, octave, x, y, z, g0), lattice_value(seed, octave, x, y, z, g0 + 1), wt);
  return lat;
}

// Lattice cell and fade weight of each voxel centre along one axis.
struct AxisSamples {
  std::vector<int> cell;
  std::vector<double> weight;
};

AxisSamples axis_samples(int n, double cells) {
  AxisSamples a{std::vector<int>(n), std::vector<double>(n)};
  for (int i = 0; i < n; ++i) {
    const double u = (i + 0.5) / n * cells;
    a.cell[i] = static_cast<int>(std::floor(u));
    a.weight[i] = fade(u - a.cell[i]);
  }
  return a;
}

double trilinear(const std::vector<double>& lat, int l, const AxisSamples& a, int x, int y, int z) {
  const size_t base = (static_cast<size_t>(a.cell[z]) * l + a.cell[y]) * l + a.cell[x];
  const size_t sy = l, sz = static_cast<size_t>(l) * l;
  auto row = [&](size_t o) { return lerp(lat[o], lat[o + 1], a.weight[x]); };
  const double lo = lerp(row(base), row(base + sy), a.weight[y]);
  const double hi = lerp(row(base + sz), row(base + sz + sy), a.weight[y]);
  return lerp(lo, hi, a.weight[z]);
}

void add_octave(Volume& v, uint32_t seed, int octave, double time, double amplitude) {
  const int n = static_cast<int>(v.dims[0]);
  const double cells = kBaseCells * std::ldexp(1.0, octave);
  const int l = static_cast<int>(cells) + 2;
  const std::vector<double> lat = octave_lattice(seed, octave, l, time);
  const AxisSamples a = axis_samples(n, cells);
  std::vector<float>& values = v.floats();
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        values[v.index(x, y, z)] += static_cast<float>(amplitude * trilinear(lat, l, a, x, y, z));
}

}  // namespace

SphereGeometry sphere_geometry(int n) { return {n / 2.0, 0.35 * n}; }

double sphere_value(const SphereGeometry& g, double x, double y, double z) {
  return ramp(g.radius - std::hypot(x - g.centre, y - g.centre, z - g.centre));
}

Volume sphere_field(int n, const std::string& where) {
  const SphereGeometry g = sphere_geometry(n);
  return field(n, where, [&](double x, double y, double z) { return sphere_value(g, x, y, z); });
}

SlabGeometry slab_geometry(int n) { return {n / 2.0, 0.4 * n}; }

double slab_value(const SlabGeometry& g, double z) { return ramp(g.thickness / 2 - std::abs(z - g.centre)); }

Volume slab_field(int n, const std::string& where) {
  const SlabGeometry g = slab_geometry(n);
  return field(n, where, [&](double, double, double z) { return slab_value(g, z); });
}

double marschner_lobb_value(double x, double y, double z) {
  constexpr double kFm = 6.0, kAlpha = 0.25, pi = std::numbers::pi;
  const double rho_r = std::cos(2 * pi * kFm * std::cos(pi * std::hypot(x, y) / 2));
  return (1 - std::sin(pi * z / 2) + kAlpha * (1 + rho_r)) / (2 * (1 + kAlpha));
}

Volume marschner_lobb(int n, const std::string& where) {
  const double s = 2.0 / n;  // voxel units to [-1,1]
  return field(n, where, [&](double x, double y, double z) {
    return std::clamp(marschner_lobb_value(x * s - 1, y * s - 1, z * s - 1), 0.0, 1.0);
  });
}

Volume turbulence(int n, uint32_t seed, double time, const std::string& where) {
  if (!std::isfinite(time) || std::abs(time) > 1e6)
    throw InputError("turbulence time", "must be finite and within [-1e6, 1e6]");
  Volume v = make_cube(n, where);
  // Amplitudes halve per octave and sum to 1, keeping the sum in [0,1].
  const double total = 2.0 - std::ldexp(1.0, 1 - kOctaves);
  for (int o = 0; o < kOctaves; ++o) add_octave(v, seed, o, time, std::ldexp(1.0, -o) / total);
  for (float& x : v.floats()) x = std::clamp(x, 0.0f, 1.0f);  // float rounding only
  return v;
}

}  // namespace volren
