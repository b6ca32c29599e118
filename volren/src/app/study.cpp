#include "app/study.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/progress.h"
#include "core/timing.h"
#include "app/scene_setup.h"
#include "core/error.h"
#include "core/image_metrics.h"
#include "io/nrrd_reader.h"
#include "reference/ray_caster.h"
#include "render/slice_renderer.h"
#include "render/target_guard.h"
#include "scene/analytic.h"
#include "scene/synthetic.h"

namespace volren {

namespace {

struct StudyScene {
  std::string name;
  Volume volume;
  ValueRange range;
  TransferFunction tf;
  ViewParams view;
  Image truth;
};

StudyScene make_scene(const std::string& name, const StudyOptions& o) {
  ViewParams view;
  view.azimuth_deg = 30;
  view.elevation_deg = 20;
  view.width = o.width;
  view.height = o.height;
  if (name == "sphere") {
    constexpr int n = 64;
    StudyScene s{name, sphere_field(n), {0, 1}, TransferFunction::step(0.5, kAnalyticInside), view, {}};
    s.truth = render_analytic({AnalyticShape::sphere, n, kAnalyticInside},
                              Camera(view, VolumeGeometry::of(s.volume)));
    return s;
  }
  SceneOptions so;
  if (name == "stent") {
    so.input = o.stent_path;
    so.tf = "ct-bone";
  } else {
    so.synthetic = name;
    so.synthetic_size = 64;
  }
  LoadedScene loaded = load_scene(so);
  StudyScene s{name, std::move(loaded.volume), loaded.range, std::move(loaded.tf), view, {}};
  ReferenceSettings rs;
  rs.samples_per_voxel = o.truth_rate;
  const FieldSampler field(s.volume, s.range);
  s.truth = render_reference(field, s.tf, Camera(view, field.geometry()), rs);
  return s;
}

// Times a setting and compares it with the truth; *out: its image.
StudyRow measure(const GlContext& gl, const StudyScene& s, const RenderSettings& rs, int frames, Image* out) {
  const RankScene rank = whole_volume_scene(s.volume, s.range, s.tf);
  RenderSettings settings = rs;
  settings.frame_stretch = rank.whole.frame_stretch();  // a sheared input's ghost
  SliceRenderer r(gl, settings, rank, s.view.width, s.view.height);
  const Camera cam(s.view, rank.whole);
  Image img(s.view.width, s.view.height);
  FrameStats st;
  r.render(cam, img, st);  // warm-up: shader compile and first upload
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    Image frame(s.view.width, s.view.height);
    const auto t = Clock::now();
    r.render(cam, frame, st);
    ms.push_back(ms_since(t));
  }
  const ImageError e = compare_images(img, s.truth);
  StudyRow row{s.name, rs.classification, rs.target, rs.slices_per_voxel, median(ms), e.rms_lsb, e.max_lsb, e.psnr_db};
  *out = std::move(img);
  return row;
}

}  // namespace

void mark_pareto_front(std::vector<StudyRow>& rows) {
  for (StudyRow& a : rows) {
    a.pareto = std::none_of(rows.begin(), rows.end(), [&](const StudyRow& b) {
      return b.scene == a.scene && b.ms_per_frame <= a.ms_per_frame && b.rms_lsb <= a.rms_lsb &&
             (b.ms_per_frame < a.ms_per_frame || b.rms_lsb < a.rms_lsb);
    });
  }
}

std::vector<StudyRow> run_study(const StudyOptions& o) {
  const GlContext gl(ContextPlatform::osmesa);
  const Classification modes[] = {Classification::pre, Classification::post, Classification::preintegrated};
  const Target targets[] = {Target::rgba32f, Target::rgba8, Target::rgba16f};
  std::vector<StudyRow> rows;
  for (const std::string& name : o.scenes) {
    if (name == "stent" && !std::filesystem::exists(o.stent_path)) {
      std::fprintf(stderr, "volren-study: warning: stent: %s, scene skipped\n",
                   o.stent_path.empty() ? "no --stent given" : (o.stent_path + " not found").c_str());
      continue;
    }
    const StudyScene scene = make_scene(name, o);
    const int total = static_cast<int>(std::size(modes) * std::size(targets) * o.slices_per_voxel.size());
    ProgressBar progress(name, total);
    int done = 0;
    const VolumeGeometry geometry = VolumeGeometry::of(scene.volume);
    const Vec3 forward = Camera(scene.view, geometry).forward();
    for (Classification c : modes)
      for (double spv : o.slices_per_voxel) {
        Image exact, img;
        for (Target t : targets) {  // rgba32f first: the others' rounding is measured against it
          RenderSettings rs;
          rs.classification = c;
          rs.target = t;
          rs.slices_per_voxel = spv;
          StudyRow row = measure(gl, scene, rs, o.frames, t == Target::rgba32f ? &exact : &img);
          if (t != Target::rgba32f) {
            const TargetChoice choice = choose_target(scene.tf, rs, longest_ray_slices(geometry, spv, &forward));
            row.predicted_lsb = choice.predicted.lsb;
            row.predicted_longest_lsb = choice.predicted.longest_lsb;
            row.rounding_lsb = compare_images(img, exact).max_lsb;
          }
          rows.push_back(row);
          progress.update(++done);
        }
      }
  }
  mark_pareto_front(rows);
  return rows;
}

void write_study_csv(const std::string& path, const std::vector<StudyRow>& rows) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot write the CSV");
  out << "scene,classification,target,slices_per_voxel,ms_per_frame,rms_lsb,max_lsb,psnr_db,pareto,"
         "predicted_lsb,predicted_longest_lsb,rounding_lsb\n";
  for (const StudyRow& r : rows) {
    char line[320];
    std::snprintf(line, sizeof line, "%s,%s,%s,%g,%.3f,%.4f,%.4f,%.2f,%d,%.4f,%.4f,%.4f\n", r.scene.c_str(),
                  classification_name(r.classification), target_name(r.target), r.slices_per_voxel,
                  r.ms_per_frame, r.rms_lsb, r.max_lsb, r.psnr_db, r.pareto ? 1 : 0, r.predicted_lsb,
                  r.predicted_longest_lsb, r.rounding_lsb);
    out << line;
  }
  if (!out) throw InputError(path, "write failed");
}

}  // namespace volren
