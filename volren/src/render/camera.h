// camera.h - orthographic and perspective cameras orbiting the volume.
//
// --view azimuth,elevation (degrees): azimuth turns about the world's z axis,
// elevation lifts the eye towards +z. View 0,0 looks along +y with z up; 90,0
// looks along -x; elevation 90 looks straight down -z. The right vector depends
// on the azimuth only, so no view is singular.
//
// The volume may sit rotated, sheared or mirrored in the world (its NRRD
// header's space directions: `axes`, world = axes * p). The camera is set up
// in the world and then expressed in the volume's own frame, where slicing,
// bricking, skipping, visibility and the ray caster all work unchanged: its
// planes are still the world's view planes, so depth(p) is world distance
// along the view.
#pragma once

#include "core/bricks.h"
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
  Camera(const ViewParams& p, const Box& bounds, const Mat3& axes = {});
  // The whole volume's box and placement.
  Camera(const ViewParams& p, const VolumeGeometry& g) : Camera(p, g.bounds(), g.axes) {}

  bool perspective() const { return perspective_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // In the volume's frame. forward: the rays' direction per unit of depth
  // (dot with the plane normal is 1; unit unless the axes shear). right and
  // up: image-plane coordinates of an offset d are dot(d, right), dot(d, up).
  Vec3 forward() const { return forward_; }
  Vec3 right() const { return right_; }
  Vec3 up() const { return up_; }
  Vec3 eye() const { return eye_; }          // orthographic: on the near plane
  Vec3 target() const { return target_; }

  // The world: the unit view direction, the length of a direction of the
  // volume's frame, and a gradient of the volume's frame as the world's.
  Vec3 world_forward() const { return world_forward_; }
  double world_length(Vec3 d) const { return length(placed_ ? axes_ * d : d); }
  Vec3 world_gradient(Vec3 g) const { return placed_ ? inverse_t_ * g : g; }
  const Mat3& axes() const { return axes_; }
  const Mat3& axes_inverse_transposed() const { return inverse_t_; }
  // Whether the volume's axes are not the world's (axes not the identity).
  bool placed() const { return placed_; }

  // World offset between neighbouring pixel centres (orthographic), or the
  // change of the un-normalized ray direction per pixel (perspective).
  Vec3 pixel_dx() const { return pixel_dx_; }
  Vec3 pixel_dy() const { return pixel_dy_; }

  // Where slice planes are measured from: the target (orthographic) or the
  // eye (perspective). depth(p) = dot(p - origin, plane normal).
  Vec3 slice_origin() const { return perspective_ ? eye_ : target_; }
  double depth(Vec3 p) const { return dot(p - slice_origin(), normal_); }

  // The point on the plane at `depth` seen through pixel coordinate (fx, fy),
  // where pixel centres are at i + 0.5 as in gl_FragCoord.
  Vec3 point_on_plane(double fx, double fy, double depth) const;
  // Ray through a pixel coordinate: origin and un-normalized direction with
  // dot(direction, forward) == 1.
  void pixel_ray(double fx, double fy, Vec3& origin, Vec3& direction) const;

  // The longest ray per unit of depth, at the image's corners: 1 when
  // orthographic, 1/cos of the corner's angle off the axis in perspective
  // (world lengths).
  double max_ray_stretch() const { return max_ray_stretch_; }

  // World to clip space (GL convention), with near/far planes around bounds.
  const Mat4& view_projection() const { return view_projection_; }

 private:
  bool perspective_;
  int width_, height_;
  Mat3 axes_, inverse_t_;  // the volume's frame to the world, and its inverse's transpose
  bool placed_;
  Vec3 forward_, normal_, right_, up_, eye_, target_, pixel_dx_, pixel_dy_, world_forward_;
  double max_ray_stretch_ = 1;
  Mat4 view_projection_;
};

}  // namespace volren
