// presenter.h - shows frames in an X window: the framebuffer's back buffer read with
// glReadPixels and drawn with XPutImage on the application's own display connection.
//
// Synchronous for now (the swap returns once the image is in Xlib's queue); the pipelined
// readback through a ring of pixel buffers, on a thread of its own, is the next step.
#pragma once

#include <vector>

#include "framebuffers.h"
#include "glr_types.h"

namespace glr {

class WindowPresenter {
  public:
    WindowPresenter(Display *display, Window window);
    ~WindowPresenter();
    WindowPresenter(const WindowPresenter &) = delete;
    WindowPresenter &operator=(const WindowPresenter &) = delete;

    // The window's size now; false when it is no window (destroyed, or never one).
    bool window_size(int &width, int &height);
    // Reads the back buffer of `framebuffer` (current in this thread's context) and
    // draws it into the window at its top left.
    void present(const Framebuffer &framebuffer);

  private:
    bool ensure_image(int width, int height);

    Display *display_;
    Window window_;
    GC gc_ = nullptr;
    Visual *visual_ = nullptr;
    int depth_ = 0;
    GLenum format_ = 0;  // GL_BGRA or GL_RGBA: the window's pixel layout in memory
    XImage *image_ = nullptr;
    std::vector<unsigned char> rows_;    // GL's rows, bottom up
    std::vector<unsigned char> pixels_;  // the XImage's, top down
};

}  // namespace glr
