// stats.h - what --stats prints at exit: frames delivered and dropped, and per-stage times.
#pragma once

#include <cstddef>

namespace glr {

double now_ms();  // monotonic

class Stats {
  public:
    // Named in the summary: where GL ran.
    void set_backend(const char *description);
    // A frame shown: the wait for its rendering, the map and copy of its pixels, the transfer
    // to the X server, the time from the swap to the server having it, the bytes sent (with
    // XShmPutImage or not).
    void record_frame(double render_wait_ms, double readback_ms, double transfer_ms, double latency_ms,
                      std::size_t image_bytes, bool shared_memory);
    void record_dropped();
    // The time the program spent inside one glXSwapBuffers.
    void record_swap(double ms);
    // The summary on stderr, once; safe to call from a signal handler that then re-raises.
    void print();
};

Stats &stats();

// With GLREMOTE_STATS=1: the summary at exit and on SIGTERM, SIGINT and SIGHUP.
void install_stats_report();

}  // namespace glr
