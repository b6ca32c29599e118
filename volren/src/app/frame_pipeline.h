// frame_pipeline.h - one frame of volren: a view in, the composited image
// and what each stage cost (the thesis's Table 9.1) out.
//
// The batch run, the MPI run and the viewer's server all render through one
// FramePipeline. It owns the GL context, this rank's renderers (one per
// setting asked for; the two used last are kept, so the viewer's switch
// between interactive and refined frames costs nothing), the time step in
// their textures, and the compositing. The loops only choose which views to
// ask for and what to do with the images.
#pragma once

#include <list>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/options.h"
#include "app/rank_volume.h"
#include "composite/strategies.h"
#include "core/image.h"
#include "parallel/mpi_transport.h"
#include "render/gl_context.h"
#include "render/slice_renderer.h"
#include "render/target_guard.h"

namespace volren {

// What to render. Everything but the view picks a renderer.
struct FrameRequest {
  ViewParams view;  // camera and image size
  int step = 0;     // of a time series
  int tf = 0;       // which of the pipeline's transfer functions
  Target target = Target::rgba8;
  double slices_per_voxel = 1;
};

// One frame, as this rank saw it.
struct FrameResult {
  Image image;                // the whole composite at rank 0 (the one rank's image without mpirun)
  ScreenRect rect;            // the rectangle this rank read back
  FrameStats render;          // this rank's rendering
  Target target = Target::rgba32f;  // what it rendered to (the request's, or the guard's promotion)
  std::string target_warning;       // the guard's, when the request's target is predicted over 1/255
  CompositeStats composite;   // this rank's part of the compositing
  double step_upload_ms = 0;  // reading and uploading a new time step's voxels
  double setup_ms = 0;        // building a renderer for settings not used lately
  double sync_wait_ms = 0;    // waiting for the slowest renderer, before compositing
  double composite_ms = 0;    // the compositing, wall clock
  double frame_ms = 0;        // rendering to composite, wall clock (no step upload, no setup)
};

// This rank's part of a frame before compositing.
struct RankLayer {
  Image image;                     // the whole viewport, empty outside rect
  ScreenRect rect;                 // what it read back
  std::vector<int> front_to_back;  // every rank, in visibility order
};

class FramePipeline {
 public:
  // mpi: null for one process, which then renders rv as its one brick.
  // tfs: what FrameRequest::tf picks from.
  FramePipeline(const Options& o, MpiSession* mpi, RankVolume&& rv, std::vector<TransferFunction> tfs);
  ~FramePipeline();

  // The command line's settings for this view and step.
  FrameRequest request(const ViewParams& view, int step = 0) const;

  // Collective under mpirun: every rank asks for the same frame.
  FrameResult render(const FrameRequest& r);

  // This rank's image of a frame and the visibility order, not composited
  // (bench/composite times every strategy on the stent's real layers).
  RankLayer render_layer(const FrameRequest& r, FrameStats* stats = nullptr);

  // The renderer of a request, built when new, with the target the guard
  // chose (rank 0 prints its warning, each text once). Adds the time taken
  // to *setup_ms.
  SliceRenderer& renderer(const FrameRequest& r, double* setup_ms = nullptr);
  // The guard's choice for a request's renderer (built when new).
  const TargetChoice& target_choice(const FrameRequest& r);

  // Count fragments and samples (FrameStats) from now on.
  void set_count_samples(bool on);

  int rank() const { return mpi_ ? mpi_->transport().rank() : 0; }
  int ranks() const { return mpi_ ? mpi_->transport().size() : 1; }
  const RankVolume& volume() const { return rv_; }
  const GlContext& gl() const { return gl_; }

 private:
  struct Key {
    int tf, width, height;
    Target target;
    double slices_per_voxel;
    bool operator==(const Key&) const = default;
  };
  struct Built {
    Key key;
    TargetChoice target;
    std::unique_ptr<SliceRenderer> renderer;
  };
  static Key key_of(const FrameRequest& r);
  Built& built(const FrameRequest& r, double* setup_ms);
  int longest_ray_slices(double slices_per_voxel) const;
  double show_step(int step);
  // The layer of a request with its renderer, the step already shown.
  RankLayer draw_layer(SliceRenderer& renderer, const FrameRequest& r, FrameStats& stats);

  const Options& o_;
  MpiSession* mpi_;
  RankVolume rv_;
  const std::vector<TransferFunction> tfs_;
  const GlContext gl_;  // before the renderers, which it outlives
  std::list<Built> renderers_;  // used last first
  std::set<std::string> warned_;
  const Blender blend_;
  int shown_step_ = 0;
  bool count_samples_ = false;
};

// One frame's composite (the whole image at rank 0), in the pixels
// --composite-pixels asks for given the target the frame rendered to: 8-bit
// pixels are rounded once from this rank's image and blended exactly.
Image composite_frame(const Options& o, Target rendered, Transport& t, const Image& img, const ScreenRect& rect,
                      const std::vector<int>& order, const Blender& blend, CompositeStats* cs);

}  // namespace volren
