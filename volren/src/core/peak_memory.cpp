#include "core/peak_memory.h"

#include <fstream>
#include <string>

namespace volren {

namespace {

// The "key: N kB" field of a /proc file, in MB; 0 where it is missing.
double kib_field_mb(const char* path, const std::string& wanted) {
  std::ifstream in(path);
  std::string key;
  while (in >> key) {
    if (key == wanted) {
      double kib = 0;
      in >> kib;
      return kib * 1024 / 1e6;
    }
    in.ignore(1 << 16, '\n');
  }
  return 0;
}

}  // namespace

double peak_resident_mb() { return kib_field_mb("/proc/self/status", "VmHWM:"); }

double huge_page_mb() { return kib_field_mb("/proc/self/smaps_rollup", "AnonHugePages:"); }

}  // namespace volren
