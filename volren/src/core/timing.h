// timing.h - wall-clock milliseconds and medians, for stats and the study.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

namespace volren {

using Clock = std::chrono::steady_clock;

// Where a process that executes itself again (app/huge_pages.h) passes on
// when it started, as the steady clock's nanoseconds; read once, then unset
// so that no program it starts inherits it.
constexpr const char* kProgramStartVariable = "VOLREN_PROGRAM_START_NS";

inline Clock::time_point program_start() {
  const Clock::time_point now = Clock::now();
  const char* passed = std::getenv(kProgramStartVariable);
  if (!passed) return now;
  char* end = nullptr;
  const long long ns = std::strtoll(passed, &end, 10);
  const bool number = end != passed && *end == '\0';
  unsetenv(kProgramStartVariable);
  const Clock::time_point then{std::chrono::nanoseconds(ns)};
  // Only a start before now and within the last hour is taken.
  return number && then <= now && now - then < std::chrono::hours(1) ? then : now;
}

// When the program started (its static initialization), for setup times
// that count from the start of main.
inline const Clock::time_point kProgramStart = program_start();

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
