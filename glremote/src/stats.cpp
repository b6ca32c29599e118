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

#include "backend.h"

namespace glr {
namespace {

constexpr std::size_t kSamples = 1 << 14;  // the last 16 k frames' times

struct Record {
    std::mutex lock;
    unsigned long frames = 0;
    unsigned long long bytes = 0;
    float readback[kSamples];
    float transfer[kSamples];
    float sorted[kSamples];
    std::atomic<bool> printed{false};
    char backend[64] = "none (no GL was used)";
};

Record &record() {
    static Record *r = new Record;  // never destroyed: exit handlers may print after statics die
    return *r;
}

double percentile(const float *samples, std::size_t count, float *scratch, double p) {
    if (count == 0) return 0;
    std::copy(samples, samples + count, scratch);
    std::size_t k = std::min(count - 1, static_cast<std::size_t>(p * (count - 1) + 0.5));
    std::nth_element(scratch, scratch + k, scratch + count);
    return scratch[k];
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

void Stats::record_frame(double readback_ms, double transfer_ms, std::size_t image_bytes) {
    Record &r = record();
    std::lock_guard lock(r.lock);
    const std::size_t slot = r.frames % kSamples;
    r.readback[slot] = static_cast<float>(readback_ms);
    r.transfer[slot] = static_cast<float>(transfer_ms);
    ++r.frames;
    r.bytes += image_bytes;
}

void Stats::print() {
    Record &r = record();
    if (r.printed.exchange(true)) return;
    // try_lock: a signal may arrive while a frame is being recorded on this very thread
    const bool locked = r.lock.try_lock();
    const std::size_t n = std::min<std::size_t>(r.frames, kSamples);
    char line[512];
    const int length = std::snprintf(
        line, sizeof line,
        "glremote: stats: back end %s; %lu frames delivered, 0 dropped; readback p50 %.2f ms, p99 %.2f ms; "
        "transfer to the X server p50 %.2f ms, p99 %.2f ms; %llu image bytes (%llu per frame)\n",
        r.backend, r.frames, percentile(r.readback, n, r.sorted, 0.5), percentile(r.readback, n, r.sorted, 0.99),
        percentile(r.transfer, n, r.sorted, 0.5), percentile(r.transfer, n, r.sorted, 0.99), r.bytes,
        r.frames ? r.bytes / r.frames : 0ULL);
    if (locked) r.lock.unlock();
    ssize_t ignored = write(STDERR_FILENO, line, static_cast<std::size_t>(std::max(length, 0)));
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
