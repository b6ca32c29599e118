// peak_memory.h - the process's peak resident memory, for --stats and the
// scale benchmark.
#pragma once

namespace volren {

// VmHWM of /proc/self/status in MB (10^6 bytes); 0 where it cannot be read.
double peak_resident_mb();

}  // namespace volren
