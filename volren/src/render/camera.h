// camera.h - orthographic and perspective cameras orbiting the volume.
//
// --view azimuth,elevation (degrees): azimuth turns about the volume's z axis,
// elevation lifts the eye towards +z. View 0,0 looks along +y with z up; 90,0
// looks along -x; elevation 90 looks straight down -z. The right vector depends
// on the azimuth only, so no view is singular.
#pragma once

#include "core/vec.h"

namespace volren {

struct ViewParams {
  double azimuth_deg = 0, elevation_deg = 0;
  double zoom = 1;      // > 1 magnifies
  double fov_deg = 0;   // 0 = orthographic, else the vertical field of view
  int width = 512, height = 512;
};

class Camera {
 public:
  // `bounds` is the whole volume's box (never a brick's), so every brick and
  // every rank gets the same camera and the same slice planes.
  Camera(const ViewParams& p, const Box& bounds);

  bool perspective() const { return perspective_; }
  int width() const { return width_; }
  int height() const { return height_; }
  Vec3 forward() const { return forward_; }  // unit, into the scene
  Vec3 right() const { return right_; }
  Vec3 up() const { return up_; }
  Vec3 eye() const { return eye_; }          // orthographic: on the near plane
  Vec3 target() const { return target_; }

  // World offset between neighbouring pixel centres (orthographic), or the
  // change of the un-normalized ray direction per pixel (perspective).
  Vec3 pixel_dx() const { return pixel_dx_; }
  Vec3 pixel_dy() const { return pixel_dy_; }

  // Where slice planes are measured from: the target (orthographic) or the
  // eye (perspective). depth(p) = dot(p - origin, forward).
  Vec3 slice_origin() const { return perspective_ ? eye_ : target_; }
  double depth(Vec3 p) const { return dot(p - slice_origin(), forward_); }

  // The point on the plane at `depth` seen through pixel coordinate (fx, fy),
  // where pixel centres are at i + 0.5 as in gl_FragCoord.
  Vec3 point_on_plane(double fx, double fy, double depth) const;
  // Ray through a pixel coordinate: origin and un-normalized direction with
  // dot(direction, forward) == 1.
  void pixel_ray(double fx, double fy, Vec3& origin, Vec3& direction) const;

  // The longest ray per unit of depth, at the image's corners: 1 when
  // orthographic, 1/cos of the corner's angle off the axis in perspective.
  double max_ray_stretch() const;

  // World to clip space (GL convention), with near/far planes around bounds.
  const Mat4& view_projection() const { return view_projection_; }

 private:
  bool perspective_;
  int width_, height_;
  Vec3 forward_, right_, up_, eye_, target_, pixel_dx_, pixel_dy_;
  Mat4 view_projection_;
};

}  // namespace volren
