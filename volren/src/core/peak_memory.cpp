#include "core/peak_memory.h"

#include <fstream>
#include <string>

namespace volren {

double peak_resident_mb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      double kib = 0;
      status >> kib;
      return kib * 1024 / 1e6;
    }
    status.ignore(1 << 16, '\n');
  }
  return 0;
}

}  // namespace volren
