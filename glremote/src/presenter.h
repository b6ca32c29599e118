// presenter.h - shows frames in an X window or pixmap: a color buffer of the framebuffer read with
// glReadPixels and drawn with XPutImage on glremote's own connection to the program's X
// server (displays.h), whose errors (a window already destroyed) never reach the program.
//
// Synchronous for now (the swap returns once the image is in Xlib's queue); the pipelined
// readback through a ring of pixel buffers, on a thread of its own, is the next step.
#pragma once

#include <vector>

#include "framebuffers.h"
#include "glr_types.h"

namespace glr {

class Presenter {
  public:
    // `display`: glremote's connection (presentation_display), not the program's. A
    // window's pixel layout is its visual's; a pixmap's is `visual`'s (its config's).
    Presenter(Display *display, Drawable target, VisualID visual);
    ~Presenter();
    Presenter(const Presenter &) = delete;
    Presenter &operator=(const Presenter &) = delete;

    // Whether the target existed when the presenter was made.
    bool valid() const { return gc_ != nullptr; }
    // The target's size now; false when it is gone.
    bool size(int &width, int &height);
    // Reads the color buffer at `attachment` of `framebuffer` (current in this thread's
    // context) and draws it into the target at its top left.
    void present(const Framebuffer &framebuffer, GLenum attachment);

  private:
    bool ensure_image(int width, int height);

    Display *display_;
    Drawable target_;
    GC gc_ = nullptr;
    Visual *visual_ = nullptr;
    int depth_ = 0;
    GLenum format_ = 0;  // GL_BGRA or GL_RGBA: the window's pixel layout in memory
    XImage *image_ = nullptr;
    std::vector<unsigned char> rows_;    // GL's rows, bottom up
    std::vector<unsigned char> pixels_;  // the XImage's, top down
};

}  // namespace glr
