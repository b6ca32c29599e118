// render_fixture.h - one OSMesa context for all GL rendering tests, and the
// few helpers they share.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "classify/transfer_function.h"
#include "core/image_metrics.h"
#include "reference/ray_caster.h"
#include "render/gl_context.h"
#include "render/slice_renderer.h"

namespace volren::testing {

class RenderTest : public ::testing::Test {
 public:
  static void SetUpTestSuite() { gl_ = std::make_unique<GlContext>(ContextPlatform::osmesa); }
  static void TearDownTestSuite() { gl_.reset(); }
  static GlContext& gl() { return *gl_; }

  static RankScene whole(const Volume& v, const ValueRange& r, const TransferFunction& tf) {
    return whole_volume_scene(v, r, tf);
  }

  static Image render(const Volume& v, const TransferFunction& tf, const RenderSettings& rs,
                      const ViewParams& view, ValueRange r = {0, 1}, FrameStats* stats = nullptr) {
    RenderSettings settings = rs;
    const Camera cam(view, VolumeGeometry::of(v));  // where the volume's axes place it
    settings.max_ray_stretch = cam.max_ray_stretch();
    settings.frame_stretch = VolumeGeometry::of(v).frame_stretch();
    SliceRenderer renderer(gl(), settings, whole(v, r, tf), view.width, view.height);
    renderer.set_count_samples(stats != nullptr);
    Image img(view.width, view.height);
    FrameStats st;
    renderer.render(cam, img, st);
    if (stats) *stats = st;
    return img;
  }

  static Image reference(const Volume& v, const TransferFunction& tf, const ViewParams& view,
                         double samples_per_voxel, bool lighting = false, ValueRange r = {0, 1}) {
    const FieldSampler field(v, r);
    ReferenceSettings s;
    s.samples_per_voxel = samples_per_voxel;
    s.lighting = lighting;
    return render_reference(field, tf, Camera(view, field.geometry()), s);
  }

 private:
  static inline std::unique_ptr<GlContext> gl_;
};

inline ViewParams view_of(double az, double el, int w = 96, int h = 96, double fov = 0) {
  ViewParams v;
  v.azimuth_deg = az;
  v.elevation_deg = el;
  v.width = w;
  v.height = h;
  v.fov_deg = fov;
  return v;
}

}  // namespace volren::testing
