// presenter.h - the X side of a frame: pixels drawn into an X window or pixmap on glremote's
// own connection to the program's X server (displays.h), whose errors (a window already
// destroyed) never reach the program. Only the rows that changed since the frame shown last
// are sent, with XShmPutImage where the server shares memory with us (MIT-SHM on this
// machine), else with XPutImage into a pixmap of the server's and one XCopyArea from it, so
// that a window never shows half a frame while the rows travel (across a network).
#pragma once

#include <X11/Xlib.h>
#include <X11/extensions/XShm.h>

#include <memory>
#include <mutex>
#include <vector>

#include "glr_types.h"

namespace glr {

// glremote's connection to a program's X server, locked by whoever uses it (the program's
// threads ask sizes, the frame thread draws); closed when the last user lets go.
struct PresentationConnection {
    explicit PresentationConnection(Display *opened) : display(opened) {}
    ~PresentationConnection() { XCloseDisplay(display); }
    Display *display;
    std::mutex lock;
    bool shm_failed = false;  // an XShmAttach failed once: the server is not on this machine
};

class Presenter {
  public:
    // A window's pixel layout is its visual's; a pixmap's is `visual`'s (its config's).
    Presenter(std::shared_ptr<PresentationConnection> connection, Drawable target, VisualID visual);
    ~Presenter();
    Presenter(const Presenter &) = delete;
    Presenter &operator=(const Presenter &) = delete;

    // Whether the target existed when the presenter was made.
    bool valid() const { return gc_ != nullptr; }
    // The target's size now; false when it is gone.
    bool size(int &width, int &height);
    // The GL format of the target's pixels in memory: GL_BGRA or GL_RGBA (0: neither).
    GLenum format() const { return format_; }

    // The frame thread's two steps: copy GL's rows (bottom up, `format()`) into the image,
    // noting the rows that differ from the frame shown last; then send those rows and wait
    // until the server has them.
    void load(const unsigned char *rows, int width, int height);
    struct Sent {
        std::size_t bytes = 0;       // the image bytes passed to X
        bool shared_memory = false;  // with XShmPutImage (else XPutImage)
    };
    Sent send();

  private:
    bool ensure_image(int width, int height);
    bool make_shm_image(int width, int height);
    void free_image();

    std::shared_ptr<PresentationConnection> connection_;
    Display *display_;
    Drawable target_;
    GC gc_ = nullptr;
    Visual *visual_ = nullptr;
    int depth_ = 0;
    GLenum format_ = 0;
    XImage *image_ = nullptr;
    XShmSegmentInfo shm_{};
    bool shm_image_ = false;
    Pixmap staging_ = None;  // without MIT-SHM: where XPutImage puts the rows
    std::vector<unsigned char> own_pixels_;  // the image's data without MIT-SHM
    std::vector<bool> changed_;              // per row of the image, since the last send
};

}  // namespace glr
