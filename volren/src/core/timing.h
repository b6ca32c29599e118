// timing.h - wall-clock milliseconds and medians, for stats and the study.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace volren {

using Clock = std::chrono::steady_clock;

// When the program started (its static initialization), for setup times
// that count from the start of main.
inline const Clock::time_point kProgramStart = Clock::now();

inline double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

// The upper median; 0 for no samples.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace volren
