// study.h - the speed-for-accuracy study: time and error of every setting.
//
// For each scene the ground truth is rendered once: the closed-form integral
// for the analytic sphere, the reference ray caster at a high sampling rate
// for the others. Every combination of slices per voxel, target and
// classification is then timed and compared with it.
#pragma once

#include <string>
#include <vector>

#include "render/settings.h"

namespace volren {

struct StudyOptions {
  std::vector<std::string> scenes{"sphere", "marschner-lobb", "stent"};
  std::string stent_path;                 // the stent scene is skipped if absent
  std::vector<double> slices_per_voxel{0.25, 0.5, 1, 2, 4, 8};
  int width = 256, height = 256;
  int frames = 3;                         // timed frames per setting, after one warm-up
  double truth_rate = 16;                 // reference samples per voxel
  std::string csv = "study.csv";
};

struct StudyRow {
  std::string scene;
  Classification classification;
  Target target;
  double slices_per_voxel;
  double ms_per_frame, rms_lsb, max_lsb, psnr_db;
  bool pareto = false;  // no other setting of the scene is both faster and more accurate
  // rgba8 and rgba16f: the target guard's predicted error (on rays of any
  // length up to the longest, and on the longest) and the largest
  // |image - the rgba32f image at the same settings| (the rounding alone,
  // without the slicing error), in 1/255. Zero for rgba32f.
  double predicted_lsb = 0, predicted_longest_lsb = 0, rounding_lsb = 0;
};

std::vector<StudyRow> run_study(const StudyOptions& o);
void write_study_csv(const std::string& path, const std::vector<StudyRow>& rows);
// Marks the rows on each scene's Pareto front of (time, RMS error).
void mark_pareto_front(std::vector<StudyRow>& rows);

}  // namespace volren
