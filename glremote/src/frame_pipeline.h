// frame_pipeline.h - glremote's frame thread: it maps the pixel buffer objects the program's
// swaps filled (readback.h), once their fences have signalled, and draws the frames into
// their windows, while the program renders its next frame. A frame still waiting when the
// next one of the same drawable comes is dropped (spoiled), unless --no-spoil; --fps caps the
// frames shown per drawable, the newest always shown once it is due.
#pragma once

#include <memory>

#include "backend.h"
#include "readback.h"

namespace glr {

class Presenter;

// The GL objects of a share group are the program's contexts' and glremote's helper's, a
// context of the same group that the frame thread makes current to map them.
struct ShareGroup {
    std::unique_ptr<BackendContext> helper;
};

struct Frame {
    std::shared_ptr<Presenter> presenter;
    std::shared_ptr<ShareGroup> group;
    PboRing *ring = nullptr;
    int slot = -1;
    StartedReadback pixels;
    double swapped_ms = 0;  // when the program swapped (or flushed)
};

class FramePipeline {
  public:
    virtual ~FramePipeline() = default;
    // Hands a frame over. In the program's thread, its context current (a spoiled frame's
    // fence is deleted there).
    virtual void submit(Frame frame) = 0;
    // Drops the waiting frame of `presenter`, if any; true if there was one.
    virtual bool drop_waiting(const Presenter *presenter) = 0;
    // Returns once every frame of `presenter` submitted so far has been shown (or dropped).
    virtual void drain(const Presenter *presenter) = 0;
};

// The process's pipeline; its thread starts with the first frame and stops at exit.
FramePipeline &pipeline();

}  // namespace glr
