// frame_pipeline.h - glremote's frame thread: it reads each frame once the fence after its
// rendering has signalled and draws it into its window, while the program renders its next
// frame. A swapped frame is read by the thread itself from the renderbuffer that is now the
// front (renderbuffers are shared in the share group), so the swap never waits for the
// rendering; a front-buffer frame (glFlush), whose buffer the program goes on drawing into,
// is read into a pixel buffer object by the program's context first (readback.h) and only
// mapped here. A frame still waiting when the next one of the same drawable comes is dropped
// (spoiled), unless --no-spoil; --fps caps the frames shown per drawable, the newest always
// shown once it is due.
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
    GLuint read_framebuffer = 0;  // the helper's, for reading renderbuffers (the frame thread's)
};

struct Frame {
    std::shared_ptr<Presenter> presenter;
    std::shared_ptr<ShareGroup> group;
    // Either the frame is in a renderbuffer (a swap) ...
    GLuint renderbuffer = 0;
    // ... or in a slot of a ring of pixel buffer objects (a front-buffer frame).
    PboRing *ring = nullptr;
    int slot = -1;
    StartedReadback pixels;  // the fence, size and format; pixels.pbo for the second kind
    double swapped_ms = 0;   // when the program swapped (or flushed)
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
    // Returns once no frame reads `renderbuffers` of `group`: the waiting ones are dropped
    // (or, with --no-spoil, shown), the one being read is finished. Before the program
    // draws into them again or they are resized or deleted.
    virtual void release_renderbuffers(const ShareGroup *group, const GLuint *renderbuffers, int count) = 0;
    // Returns once every frame that reads `renderbuffers` of `group` has been shown: before
    // the context that drew them goes, whose driver state a read may still touch.
    virtual void finish_renderbuffers(const ShareGroup *group, const GLuint *renderbuffers, int count) = 0;
};

// The process's pipeline; its thread starts with the first frame and stops at exit.
FramePipeline &pipeline();

}  // namespace glr
