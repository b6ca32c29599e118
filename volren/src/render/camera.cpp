#include "render/camera.h"

#include <algorithm>
#include <numbers>

namespace volren {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Camera::Camera(const ViewParams& p, const Box& bounds, const Mat3& axes)
    : perspective_(p.fov_deg > 0), width_(p.width), height_(p.height), axes_(axes),
      inverse_t_(axes.inverse_transposed()), placed_(!(axes == Mat3{})) {
  const double az = p.azimuth_deg * kDeg, el = p.elevation_deg * kDeg;
  const Vec3 to_eye{std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
  // The world camera first: about the volume's centre, fitting the sphere
  // around its corners as placed.
  const Vec3 forward = to_eye * -1.0;
  const Vec3 right{std::cos(az), std::sin(az), 0.0};
  const Vec3 up = cross(right, forward);
  // (Without a placement every step below is skipped, not multiplied by
  // the identity, so the numbers are the axis-aligned camera's to the bit.)
  const bool placed = placed_;
  const Vec3 target = placed ? axes_ * bounds.centre() : bounds.centre();
  const double radius = 0.5 * placed_diagonal(bounds, axes_);
  const double aspect = static_cast<double>(width_) / height_;
  // The bounding sphere fits the shorter side of the image at zoom 1.
  const double fit = radius / std::min(1.0, aspect);

  Vec3 eye, pixel_dx, pixel_dy;
  double near_d, far_d;
  if (perspective_) {
    const double tan_half = std::tan(0.5 * p.fov_deg * kDeg);
    const double distance = fit / std::sin(std::atan(tan_half)) / p.zoom;
    eye = target + to_eye * std::max(distance, radius * 1e-3);
    const double half_h = tan_half;  // at depth 1
    pixel_dy = up * (2.0 * half_h / height_);
    pixel_dx = right * (2.0 * half_h * aspect / width_);
    // No depth buffer is used, so the near plane can sit very close: slice
    // planes just in front of an eye inside the volume must not be clipped.
    near_d = std::max(1e-6 * radius, length(eye - target) - radius * 1.01);
    far_d = length(eye - target) + radius * 1.01;
    // (the ray through the corner of pixel (0, 0))
    max_ray_stretch_ = length(forward + (pixel_dx * (0 - 0.5 * width_) + pixel_dy * (0 - 0.5 * height_)));
  } else {
    const double half_h = fit / p.zoom;
    eye = target + to_eye * (radius * 1.01);
    pixel_dy = up * (2.0 * half_h / height_);
    pixel_dx = right * (2.0 * half_h * aspect / width_);
    near_d = 0;
    far_d = radius * 2.02;
  }

  // View matrix: rows right, up, -forward; translation from the eye.
  Mat4 view = Mat4::identity();
  const Vec3 view_axes[3] = {right, up, forward * -1.0};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) view.at(r, c) = view_axes[r][c];
    view.at(r, 3) = -dot(view_axes[r], eye);
  }
  Mat4 proj;
  const double sx = 2.0 / (width_ * length(pixel_dx));
  const double sy = 2.0 / (height_ * length(pixel_dy));
  if (perspective_) {
    proj.at(0, 0) = sx;
    proj.at(1, 1) = sy;
    proj.at(2, 2) = -(far_d + near_d) / (far_d - near_d);
    proj.at(2, 3) = -2.0 * far_d * near_d / (far_d - near_d);
    proj.at(3, 2) = -1.0;
  } else {
    proj.at(0, 0) = sx;
    proj.at(1, 1) = sy;
    proj.at(2, 2) = -2.0 / (far_d - near_d);
    proj.at(2, 3) = -(far_d + near_d) / (far_d - near_d);
    proj.at(3, 3) = 1.0;
  }
  view_projection_ = proj * view;
  if (placed) {
    Mat4 placement = Mat4::identity();  // the volume's frame to the world
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) placement.at(r, c) = axes_.col[size_t(c)][r];
    view_projection_ = view_projection_ * placement;
  }

  // Then the same camera in the volume's frame: points and directions by
  // the inverse, the plane normal and image coordinates by the transpose.
  world_forward_ = forward;
  auto point = [&](Vec3 v) { return placed ? inverse_t_.transposed_times(v) : v; };
  auto covector = [&](Vec3 v) { return placed ? axes_.transposed_times(v) : v; };
  forward_ = point(forward);
  normal_ = covector(forward);
  right_ = covector(right);
  up_ = covector(up);
  eye_ = point(eye);
  target_ = bounds.centre();
  pixel_dx_ = point(pixel_dx);
  pixel_dy_ = point(pixel_dy);
}

Vec3 Camera::point_on_plane(double fx, double fy, double depth) const {
  Vec3 origin, direction;
  pixel_ray(fx, fy, origin, direction);
  if (perspective_) return origin + direction * depth;
  return origin + forward_ * (depth - this->depth(origin));
}

void Camera::pixel_ray(double fx, double fy, Vec3& origin, Vec3& direction) const {
  const Vec3 offset = pixel_dx_ * (fx - 0.5 * width_) + pixel_dy_ * (fy - 0.5 * height_);
  if (perspective_) {
    origin = eye_;
    direction = forward_ + offset;
  } else {
    origin = eye_ + offset;
    direction = forward_;
  }
}

}  // namespace volren
