// readback.h - the program's side of a frame: a color buffer read into a pixel buffer object
// with glReadPixels, fenced, in the program's own context and thread, so the swap returns at
// once and the pixels are mapped later, on glremote's frame thread (frame_pipeline.h).
#pragma once

#include <algorithm>
#include <array>
#include <condition_variable>
#include <mutex>

#include "glr_types.h"

namespace glr {

class Framebuffer;

// The pixel buffer objects of one framebuffer: one being read into by the program's context,
// one waiting for the frame thread, one being mapped there.
class PboRing {
  public:
    static constexpr int kSize = 3;
    explicit PboRing();  // in the program's context
    ~PboRing();          // in the program's context; waits until the frame thread gave all back
    PboRing(const PboRing &) = delete;
    PboRing &operator=(const PboRing &) = delete;

    // A free slot, or -1 when all are busy.
    int try_acquire();
    // A free slot, waiting until the frame thread gives one back.
    int acquire();
    void release(int slot);
    GLuint name(int slot) const { return names_[slot]; }
    bool holds(GLuint name) const { return std::find(names_.begin(), names_.end(), name) != names_.end(); }
    // The objects die with the context's share group instead (the context is gone).
    void abandon() { abandoned_ = true; }

  private:
    std::array<GLuint, kSize> names_{};
    std::array<bool, kSize> busy_{};
    std::mutex lock_;
    std::condition_variable freed_;
    bool abandoned_ = false;
};

// What a readback started: the pixels are in `pbo` once `fence` has signalled.
struct StartedReadback {
    GLuint pbo = 0;
    GLsync fence = nullptr;
    int width = 0, height = 0;
    GLenum format = 0;
};

// glReadPixels of `attachment` of `framebuffer` into `pbo` in `format` (GL_BGRA or GL_RGBA),
// with every pixel-pack and binding state of the program's put back; a fence after it, flushed.
StartedReadback start_readback(const Framebuffer &framebuffer, GLenum attachment, GLenum format, GLuint pbo);

}  // namespace glr
