// stats.cpp - fixed-size records (no allocation), so the summary can be written from the
// handler of a terminating signal, where glxgears and its kind end.
#include "stats.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <mutex>

namespace glr {
namespace {

constexpr std::size_t kSamples = 1 << 14;  // the last 16 k of each

// The last kSamples values of one measure, and their percentiles.
struct Series {
    float values[kSamples];
    unsigned long count = 0;

    void add(double value) { values[count++ % kSamples] = static_cast<float>(value); }
    double percentile(float *scratch, double p) const {
        const std::size_t n = std::min<std::size_t>(count, kSamples);
        if (n == 0) return 0;
        std::copy(values, values + n, scratch);
        const std::size_t k = std::min(n - 1, static_cast<std::size_t>(p * (n - 1) + 0.5));
        std::nth_element(scratch, scratch + k, scratch + n);
        return scratch[k];
    }
};

struct Record {
    std::mutex lock;
    unsigned long frames = 0, dropped = 0;
    unsigned long long bytes = 0;
    unsigned long long put_image_bytes = 0;  // of them, with XPutImage (no MIT-SHM)
    Series render_wait, readback, transfer, latency, swap;
    float scratch[kSamples];
    std::atomic<bool> printed{false};
    char backend[64] = "none (no GL was used)";
};

Record &record() {
    static Record *r = new Record;  // never destroyed: exit handlers may print after statics die
    return *r;
}

void print_at_exit() { stats().print(); }

void print_on_signal(int signal_number) {
    stats().print();
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
}

}  // namespace

double now_ms() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

Stats &stats() {
    static Stats s;
    return s;
}

void Stats::set_backend(const char *description) {
    std::snprintf(record().backend, sizeof record().backend, "%s", description);
}

void Stats::record_frame(double render_wait_ms, double readback_ms, double transfer_ms, double latency_ms,
                         std::size_t image_bytes, bool shared_memory) {
    Record &r = record();
    std::lock_guard lock(r.lock);
    r.render_wait.add(render_wait_ms);
    r.readback.add(readback_ms);
    r.transfer.add(transfer_ms);
    r.latency.add(latency_ms);
    ++r.frames;
    r.bytes += image_bytes;
    if (!shared_memory) r.put_image_bytes += image_bytes;
}

void Stats::record_dropped() {
    Record &r = record();
    std::lock_guard lock(r.lock);
    ++r.dropped;
}

void Stats::record_swap(double ms) {
    Record &r = record();
    std::lock_guard lock(r.lock);
    r.swap.add(ms);
}

void Stats::print() {
    Record &r = record();
    if (r.printed.exchange(true)) return;
    // try_lock: a signal may arrive while a frame is being recorded on this very thread
    const bool locked = r.lock.try_lock();
    float *s = r.scratch;
    char line[1024];
    const int length = std::snprintf(
        line, sizeof line,
        "glremote: stats: back end %s; %lu frames delivered, %lu dropped; p50/p99 ms: render wait %.2f/%.2f, "
        "readback %.2f/%.2f, transfer to the X server %.2f/%.2f, swap to screen %.2f/%.2f, inside glXSwapBuffers "
        "%.3f/%.3f; %llu image bytes to XPutImage/XShmPutImage (%llu per frame, %llu of them with XPutImage)\n",
        r.backend, r.frames, r.dropped, r.render_wait.percentile(s, 0.5), r.render_wait.percentile(s, 0.99),
        r.readback.percentile(s, 0.5), r.readback.percentile(s, 0.99), r.transfer.percentile(s, 0.5),
        r.transfer.percentile(s, 0.99), r.latency.percentile(s, 0.5), r.latency.percentile(s, 0.99),
        r.swap.percentile(s, 0.5), r.swap.percentile(s, 0.99), r.bytes, r.frames ? r.bytes / r.frames : 0ULL,
        r.put_image_bytes);
    if (locked) r.lock.unlock();
    ssize_t ignored = write(STDERR_FILENO, line, static_cast<std::size_t>(std::clamp(length, 0, 1023)));
    (void)ignored;
}

void install_stats_report() {
    const char *flag = std::getenv("GLREMOTE_STATS");
    if (flag == nullptr || std::strcmp(flag, "1") != 0) return;
    record();
    std::atexit(print_at_exit);
    for (int signal_number : {SIGTERM, SIGINT, SIGHUP}) {
        struct sigaction old{};
        if (sigaction(signal_number, nullptr, &old) == 0 && old.sa_handler == SIG_DFL)
            ::signal(signal_number, print_on_signal);
    }
}

}  // namespace glr
