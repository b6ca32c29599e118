// frame_pipeline.cpp - one thread for every drawable of the process: frames in order of
// arrival, at most one waiting per drawable, each shown within its drawable's --fps period.
#include "frame_pipeline.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "gl_real.h"
#include "glr_enums.h"
#include "log.h"
#include "presenter.h"
#include "stats.h"

namespace glr {
namespace {

// GLREMOTE_SPOIL=0: never drop a frame (the program waits for the display instead).
bool spoiling() {
    const char *value = std::getenv("GLREMOTE_SPOIL");
    return value == nullptr || std::string(value) != "0";
}

// GLREMOTE_FPS=N: at most N frames a second per drawable (0: no cap).
double min_period_ms() {
    const char *value = std::getenv("GLREMOTE_FPS");
    const double fps = value ? std::atof(value) : 0.0;
    return fps > 0 ? 1000.0 / fps : 0.0;
}

class Pipeline : public FramePipeline {
  public:
    Pipeline() : spoil_(spoiling()), period_ms_(min_period_ms()) {}

    void submit(Frame frame) override {
        std::unique_lock lock(lock_);
        if (stopping_ || getpid() != owner_) {  // after the exit's stop, or in a forked child
            gl().DeleteSync(frame.pixels.fence);
            if (frame.ring) frame.ring->release(frame.slot);
            return;
        }
        start_thread();
        const Presenter *presenter = frame.presenter.get();
        if (spoil_) {
            drop_waiting_locked(presenter);
        } else {
            changed_.wait(lock, [&] { return !waiting(presenter); });
        }
        queue_.push_back(std::move(frame));
        changed_.notify_all();
    }

    bool drop_waiting(const Presenter *presenter) override {
        std::lock_guard lock(lock_);
        return drop_waiting_locked(presenter);
    }

    void drain(const Presenter *presenter) override {
        std::unique_lock lock(lock_);
        if (getpid() != owner_) return;  // a forked child: the thread is the parent's
        changed_.wait(lock, [&] { return !waiting(presenter) && showing_ != presenter; });
    }

    void release_renderbuffers(const ShareGroup *group, const GLuint *renderbuffers, int count) override {
        wait_for_renderbuffers(group, renderbuffers, count, spoil_);
    }

    void finish_renderbuffers(const ShareGroup *group, const GLuint *renderbuffers, int count) override {
        wait_for_renderbuffers(group, renderbuffers, count, false);
    }

    // At exit, before the GL libraries' own handlers: the waiting frames are shown (the last
    // frame of a program is always shown), and the thread ends.
    void stop() {
        if (getpid() != owner_) return;  // a forked child's exit: the thread (and its lock) are the parent's
        {
            std::unique_lock lock(lock_);
            if (!thread_.joinable()) return;
            stopping_ = true;
            changed_.notify_all();
        }
        if (thread_.get_id() == std::this_thread::get_id()) {
            thread_.detach();  // exit() called on the frame thread itself (an X error handler's)
            return;
        }
        thread_.join();
    }

  private:
    // Waits until no frame reads `renderbuffers` of `group`, the waiting ones dropped first
    // if `drop_waiting`.
    void wait_for_renderbuffers(const ShareGroup *group, const GLuint *renderbuffers, int count, bool drop_waiting) {
        // Nobody would end the wait in a forked child (the thread is the parent's) or on the
        // frame thread itself (exit() called there runs the program's exit handlers on it).
        if (getpid() != owner_ || std::this_thread::get_id() == frame_thread_) return;
        auto uses = [&](const Frame &f) {
            return f.renderbuffer != 0 && f.group.get() == group &&
                   std::find(renderbuffers, renderbuffers + count, f.renderbuffer) != renderbuffers + count;
        };
        std::unique_lock lock(lock_);
        if (drop_waiting) {
            for (auto it = queue_.begin(); it != queue_.end();) {
                if (!uses(*it)) {
                    ++it;
                    continue;
                }
                gl().DeleteSync(it->pixels.fence);
                it = queue_.erase(it);
                stats().record_dropped();
            }
        }
        changed_.wait(lock, [&] {
            return std::none_of(queue_.begin(), queue_.end(), uses) && !(showing_frame_ && uses(*showing_frame_));
        });
    }

    bool waiting(const Presenter *presenter) const {
        return std::any_of(queue_.begin(), queue_.end(), [&](const Frame &f) { return f.presenter.get() == presenter; });
    }

    // In the program's thread with its context current (the fence is deleted there).
    bool drop_waiting_locked(const Presenter *presenter) {
        auto it = std::find_if(queue_.begin(), queue_.end(),
                               [&](const Frame &f) { return f.presenter.get() == presenter; });
        if (it == queue_.end()) return false;
        gl().DeleteSync(it->pixels.fence);
        if (it->ring) it->ring->release(it->slot);
        queue_.erase(it);
        stats().record_dropped();
        changed_.notify_all();
        return true;
    }

    void start_thread() {
        if (thread_.joinable()) return;
        owner_ = getpid();
        thread_ = std::thread([this] { run(); });
        static Pipeline *self = this;
        std::atexit([] { self->stop(); });
    }

    // The next frame whose drawable is due, or the time the first one will be.
    std::deque<Frame>::iterator next_due(double now, double &wake_at) {
        wake_at = 0;
        for (auto it = queue_.begin(); it != queue_.end(); ++it) {
            const double due = last_shown_[it->presenter.get()] + period_ms_;
            if (period_ms_ == 0 || stopping_ || due <= now) return it;
            if (wake_at == 0 || due < wake_at) wake_at = due;
        }
        return queue_.end();
    }

    void run() {
        mark_own_thread();
        frame_thread_ = std::this_thread::get_id();
        std::shared_ptr<ShareGroup> current_group;
        std::unique_lock lock(lock_);
        for (;;) {
            double wake_at = 0;
            auto it = next_due(now_ms(), wake_at);
            if (stopping_ && queue_.empty()) break;
            if (it == queue_.end()) {
                if (queue_.empty() && current_group) {  // idle: let the helper go
                    lock.unlock();
                    backend().make_current(nullptr);
                    current_group.reset();
                    lock.lock();
                    continue;
                }
                if (wake_at > 0)
                    changed_.wait_for(lock, std::chrono::duration<double, std::milli>(wake_at - now_ms()));
                else
                    changed_.wait(lock);
                continue;
            }
            Frame frame = std::move(*it);
            queue_.erase(it);
            showing_ = frame.presenter.get();
            showing_frame_ = &frame;
            lock.unlock();
            if (current_group != frame.group) {
                current_group = frame.group;
                backend().make_current(current_group->helper.get());
            }
            show(frame);
            lock.lock();
            last_shown_[showing_] = now_ms();
            if (frame.presenter.use_count() == 1) last_shown_.erase(showing_);  // the drawable is gone
            showing_ = nullptr;
            showing_frame_ = nullptr;
            frame = Frame{};  // the presenter may go here, with the lock held
            changed_.notify_all();
        }
        lock.unlock();
        if (current_group) backend().make_current(nullptr);
    }

    // The frame's pixels, bottom up: read from its renderbuffer through the helper's own
    // framebuffer object, or mapped from its pixel buffer object; `done` when they are no
    // longer needed.
    template <typename Use>
    static void with_pixels(Frame &frame, Use use) {
        const int width = frame.pixels.width, height = frame.pixels.height;
        if (frame.renderbuffer) {
            thread_local std::vector<unsigned char> rows;
            rows.resize(static_cast<std::size_t>(width) * height * 4);
            if (frame.group->read_framebuffer == 0) gl().GenFramebuffers(1, &frame.group->read_framebuffer);
            gl().BindFramebuffer(GL_READ_FRAMEBUFFER, frame.group->read_framebuffer);
            gl().FramebufferRenderbuffer(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, frame.renderbuffer);
            gl().ReadBuffer(GL_COLOR_ATTACHMENT0);
            gl().ReadPixels(0, 0, width, height, frame.pixels.format, GL_UNSIGNED_BYTE, rows.data());
            gl().FramebufferRenderbuffer(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
            use(rows.data());
            return;
        }
        gl().BindBuffer(GL_PIXEL_PACK_BUFFER, frame.pixels.pbo);
        const auto bytes = static_cast<GLsizeiptr>(width) * height * 4;
        const void *mapped = gl().MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, bytes, GL_MAP_READ_BIT);
        if (mapped) use(static_cast<const unsigned char *>(mapped));
        gl().UnmapBuffer(GL_PIXEL_PACK_BUFFER);
        gl().BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        frame.ring->release(frame.slot);
    }

    // The frame being shown no longer needs its buffer.
    void read_done() {
        std::lock_guard lock(lock_);
        showing_frame_ = nullptr;
        changed_.notify_all();
    }

    void show(Frame &frame) {
        const double start = now_ms();
        // Bounded, so that a frame whose context died can never hang the thread (or the exit).
        GLenum state = GL_TIMEOUT_EXPIRED;
        for (int tries = 0; state == GL_TIMEOUT_EXPIRED && tries < 50; ++tries)
            state = gl().ClientWaitSync(frame.pixels.fence, 0, 100'000'000);
        gl().DeleteSync(frame.pixels.fence);
        const double rendered = now_ms();
        if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) {
            warn("a frame's rendering did not finish within 5 s; it is not shown");
            if (frame.ring) frame.ring->release(frame.slot);
            return;
        }
        with_pixels(frame, [&](const unsigned char *rows) {
            frame.presenter->load(rows, frame.pixels.width, frame.pixels.height);
        });
        read_done();  // its renderbuffer is free for the program before the X transfer
        const double read = now_ms();
        const Presenter::Sent sent = frame.presenter->send();
        const double done = now_ms();
        stats().record_frame(rendered - start, read - rendered, done - read, done - frame.swapped_ms, sent.bytes,
                             sent.shared_memory);
    }

    const bool spoil_;
    const double period_ms_;
    std::mutex lock_;
    std::condition_variable changed_;
    std::deque<Frame> queue_;
    std::map<const Presenter *, double> last_shown_;
    const Presenter *showing_ = nullptr;
    const Frame *showing_frame_ = nullptr;  // the frame thread's, while it is read and sent
    bool stopping_ = false;
    pid_t owner_ = getpid();  // the process whose thread this is
    std::thread thread_;
    std::atomic<std::thread::id> frame_thread_{};  // thread_'s id, which its detach at exit forgets
};

}  // namespace

FramePipeline &pipeline() {
    static auto *instance = new Pipeline;  // never destroyed: its thread stops at exit
    return *instance;
}

}  // namespace glr
