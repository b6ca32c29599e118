#include "render/camera.h"

#include <algorithm>
#include <numbers>

namespace volren {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

Camera::Camera(const ViewParams& p, const Box& bounds)
    : perspective_(p.fov_deg > 0), width_(p.width), height_(p.height) {
  const double az = p.azimuth_deg * kDeg, el = p.elevation_deg * kDeg;
  const Vec3 to_eye{std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)};
  forward_ = to_eye * -1.0;
  right_ = {std::cos(az), std::sin(az), 0.0};
  up_ = cross(right_, forward_);
  target_ = bounds.centre();
  const double radius = 0.5 * length(bounds.hi - bounds.lo);
  const double aspect = static_cast<double>(width_) / height_;
  // The bounding sphere fits the shorter side of the image at zoom 1.
  const double fit = radius / std::min(1.0, aspect);

  double near_d, far_d;
  if (perspective_) {
    const double tan_half = std::tan(0.5 * p.fov_deg * kDeg);
    const double distance = fit / std::sin(std::atan(tan_half)) / p.zoom;
    eye_ = target_ + to_eye * std::max(distance, radius * 1e-3);
    const double half_h = tan_half;  // at depth 1
    pixel_dy_ = up_ * (2.0 * half_h / height_);
    pixel_dx_ = right_ * (2.0 * half_h * aspect / width_);
    // No depth buffer is used, so the near plane can sit very close: slice
    // planes just in front of an eye inside the volume must not be clipped.
    near_d = std::max(1e-6 * radius, length(eye_ - target_) - radius * 1.01);
    far_d = length(eye_ - target_) + radius * 1.01;
  } else {
    const double half_h = fit / p.zoom;
    eye_ = target_ + to_eye * (radius * 1.01);
    pixel_dy_ = up_ * (2.0 * half_h / height_);
    pixel_dx_ = right_ * (2.0 * half_h * aspect / width_);
    near_d = 0;
    far_d = radius * 2.02;
  }

  // View matrix: rows right, up, -forward; translation from the eye.
  Mat4 view = Mat4::identity();
  const Vec3 axes[3] = {right_, up_, forward_ * -1.0};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) view.at(r, c) = axes[r][c];
    view.at(r, 3) = -dot(axes[r], eye_);
  }
  Mat4 proj;
  const double sx = 2.0 / (width_ * length(pixel_dx_));
  const double sy = 2.0 / (height_ * length(pixel_dy_));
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
}

Vec3 Camera::point_on_plane(double fx, double fy, double depth) const {
  Vec3 origin, direction;
  pixel_ray(fx, fy, origin, direction);
  if (perspective_) return origin + direction * depth;
  return origin + forward_ * (depth - this->depth(origin));
}

double Camera::max_ray_stretch() const {
  if (!perspective_) return 1;
  Vec3 origin, direction;
  pixel_ray(0, 0, origin, direction);
  return length(direction);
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
