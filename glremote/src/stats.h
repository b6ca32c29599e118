// stats.h - what --stats prints at exit: frames delivered and dropped, and per-stage times.
#pragma once

#include <cstddef>

namespace glr {

double now_ms();  // monotonic

class Stats {
  public:
    // Named in the summary: where GL ran.
    void set_backend(const char *description);
    void record_frame(double readback_ms, double transfer_ms, std::size_t image_bytes);
    // The summary on stderr, once; safe to call from a signal handler that then re-raises.
    void print();
};

Stats &stats();

// With GLREMOTE_STATS=1: the summary at exit and on SIGTERM, SIGINT and SIGHUP.
void install_stats_report();

}  // namespace glr
