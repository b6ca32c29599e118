// peak_memory.h - the process's peak resident memory, and what of it is on
// huge pages, for --stats and the scale benchmark.
#pragma once

namespace volren {

// VmHWM of /proc/self/status in MB (10^6 bytes); 0 where it cannot be read.
double peak_resident_mb();

// AnonHugePages of /proc/self/smaps_rollup in MB: the anonymous memory the
// kernel holds on transparent huge pages now; 0 where it cannot be read.
double huge_page_mb();

}  // namespace volren
