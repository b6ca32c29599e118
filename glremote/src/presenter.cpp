#include "presenter.h"

#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <cstring>

#include "displays.h"
#include "glr_enums.h"
#include "log.h"

namespace glr {

Presenter::Presenter(std::shared_ptr<PresentationConnection> connection, Drawable target, VisualID visual)
    : connection_(std::move(connection)), display_(connection_->display), target_(target) {
    std::lock_guard lock(connection_->lock);
    Window root;
    int x, y;
    unsigned w, h, border, depth;
    if (!XGetGeometry(display_, target_, &root, &x, &y, &w, &h, &border, &depth)) return;  // no such drawable
    depth_ = static_cast<int>(depth);
    XWindowAttributes attributes{};
    XVisualInfo pattern{};
    pattern.visualid = visual;
    int count = 0;
    XVisualInfo *found = nullptr;
    if (XGetWindowAttributes(display_, target_, &attributes)) {
        visual_ = attributes.visual;  // a window: its own visual
    } else if ((found = XGetVisualInfo(display_, VisualIDMask, &pattern, &count)) != nullptr) {
        visual_ = found->visual;  // a pixmap: its config's
        XFree(found);
    } else {
        return;
    }
    if (visual_->red_mask == 0xff0000 && visual_->blue_mask == 0xff) format_ = GL_BGRA;
    if (visual_->red_mask == 0xff && visual_->blue_mask == 0xff0000) format_ = GL_RGBA;
    // Rows are copied 4 bytes a pixel: a server that packs depth 24 in 24 bits gets none.
    int formats = 0;
    XPixmapFormatValues *pixmap_formats = XListPixmapFormats(display_, &formats);
    for (int i = 0; i < formats; ++i)
        if (pixmap_formats[i].depth == depth_ && pixmap_formats[i].bits_per_pixel != 32) format_ = 0;
    if (pixmap_formats) XFree(pixmap_formats);
    if (format_ == 0) warn("a drawable's pixels are not 8-bit RGB in 32 bits; its frames are not shown");
    gc_ = XCreateGC(display_, target_, 0, nullptr);
}

Presenter::~Presenter() {
    std::lock_guard lock(connection_->lock);
    free_image();
    if (gc_) XFreeGC(display_, gc_);
}

bool Presenter::size(int &width, int &height) {
    if (!gc_) return false;
    std::lock_guard lock(connection_->lock);
    Window root;
    int x, y;
    unsigned w = 0, h = 0, border, depth;
    if (!XGetGeometry(display_, target_, &root, &x, &y, &w, &h, &border, &depth)) return false;
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return true;
}

void Presenter::free_image() {
    if (!image_) return;
    if (shm_image_) {
        XShmDetach(display_, &shm_);
        XSync(display_, False);
        shmdt(shm_.shmaddr);
    }
    image_->data = nullptr;  // own_pixels_ or the segment: not Xlib's to free
    XDestroyImage(image_);
    image_ = nullptr;
    shm_image_ = false;
    if (staging_ != None) XFreePixmap(display_, staging_);
    staging_ = None;
}

bool Presenter::make_shm_image(int width, int height) {
    if (connection_->shm_failed || !XShmQueryExtension(display_)) return false;
    image_ = XShmCreateImage(display_, visual_, depth_, ZPixmap, nullptr, &shm_, width, height);
    if (!image_) return false;
    shm_.shmid = shmget(IPC_PRIVATE, static_cast<std::size_t>(image_->bytes_per_line) * height, IPC_CREAT | 0600);
    void *address = shm_.shmid >= 0 ? shmat(shm_.shmid, nullptr, 0) : reinterpret_cast<void *>(-1);
    if (address == reinterpret_cast<void *>(-1)) {
        if (shm_.shmid >= 0) shmctl(shm_.shmid, IPC_RMID, nullptr);
        XDestroyImage(image_);
        image_ = nullptr;
        return false;
    }
    shm_.shmaddr = image_->data = static_cast<char *>(address);
    shm_.readOnly = False;
    const unsigned long errors = dropped_errors();
    XShmAttach(display_, &shm_);
    XSync(display_, False);
    shmctl(shm_.shmid, IPC_RMID, nullptr);  // freed once both sides detach
    if (dropped_errors() != errors) {  // the server cannot attach: it is not on this machine
        connection_->shm_failed = true;
        shmdt(shm_.shmaddr);
        image_->data = nullptr;
        XDestroyImage(image_);
        image_ = nullptr;
        return false;
    }
    shm_image_ = true;
    return true;
}

bool Presenter::ensure_image(int width, int height) {
    if (image_ && image_->width == width && image_->height == height) return true;
    free_image();
    if (!make_shm_image(width, height)) {
        image_ = XCreateImage(display_, visual_, depth_, ZPixmap, 0, nullptr, width, height, 32, 0);
        if (!image_) return false;
        staging_ = XCreatePixmap(display_, target_, static_cast<unsigned>(width), static_cast<unsigned>(height),
                                 static_cast<unsigned>(depth_));
        own_pixels_.assign(static_cast<std::size_t>(image_->bytes_per_line) * height, 0);
        image_->data = reinterpret_cast<char *>(own_pixels_.data());
    }
    image_->byte_order = LSBFirst;  // our bytes are in this machine's order; Xlib swaps if need be
    image_->bitmap_bit_order = LSBFirst;
    changed_.assign(height, true);  // a new image: every row is news
    return true;
}

void Presenter::load(const unsigned char *rows, int width, int height) {
    std::lock_guard lock(connection_->lock);
    if (!gc_ || format_ == 0 || !ensure_image(width, height)) return;
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y) {  // GL's rows run bottom up, X's top down
        const unsigned char *from = rows + static_cast<std::size_t>(height - 1 - y) * row_bytes;
        char *to = image_->data + static_cast<std::size_t>(y) * image_->bytes_per_line;
        if (std::memcmp(to, from, row_bytes) == 0) continue;
        std::memcpy(to, from, row_bytes);
        changed_[y] = true;
    }
}

Presenter::Sent Presenter::send() {
    std::lock_guard lock(connection_->lock);
    Sent sent;
    if (!image_) return sent;
    sent.shared_memory = shm_image_;
    int first = image_->height, last = 0;  // the rows sent: [first, last)
    for (int y = 0; y < image_->height;) {
        if (!changed_[y]) {
            ++y;
            continue;
        }
        int end = y;
        while (end < image_->height && changed_[end]) changed_[end++] = false;
        const unsigned rows = static_cast<unsigned>(end - y);
        if (shm_image_)
            XShmPutImage(display_, target_, gc_, image_, 0, y, 0, y, image_->width, rows, False);
        else
            XPutImage(display_, staging_, gc_, image_, 0, y, 0, y, image_->width, rows);
        sent.bytes += static_cast<std::size_t>(image_->bytes_per_line) * rows;
        first = std::min(first, y);
        last = end;
        y = end;
    }
    if (!shm_image_ && sent.bytes > 0)
        XCopyArea(display_, staging_, target_, gc_, 0, first, static_cast<unsigned>(image_->width),
                  static_cast<unsigned>(last - first), 0, first);
    // The server has the rows (and is done with the shared segment) once this returns.
    if (sent.bytes > 0) XSync(display_, False);
    return sent;
}

}  // namespace glr
