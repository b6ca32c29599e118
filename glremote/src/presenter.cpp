#include "presenter.h"

#include <cstring>

#include "gl_real.h"
#include "log.h"
#include "stats.h"

namespace glr {
namespace {

// The application's pixel-pack state, set to GL's defaults for our read and put back after.
class PackStateGuard {
  public:
    PackStateGuard() {
        for (std::size_t i = 0; i < kCount; ++i) gl().GetIntegerv(kNames[i], &saved_[i]);
        gl().GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_buffer_);
        gl().GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
        for (std::size_t i = 0; i < kCount; ++i) gl().PixelStorei(kNames[i], kDefaults[i]);
        if (pack_buffer_) gl().BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    }
    ~PackStateGuard() {
        for (std::size_t i = 0; i < kCount; ++i) gl().PixelStorei(kNames[i], saved_[i]);
        if (pack_buffer_) gl().BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(pack_buffer_));
        gl().BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer_));
    }

  private:
    static constexpr std::size_t kCount = 8;
    static constexpr GLenum kNames[kCount] = {GL_PACK_ALIGNMENT,  GL_PACK_ROW_LENGTH,  GL_PACK_SKIP_PIXELS,
                                              GL_PACK_SKIP_ROWS,  GL_PACK_SWAP_BYTES,  GL_PACK_LSB_FIRST,
                                              GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES};
    static constexpr GLint kDefaults[kCount] = {4, 0, 0, 0, 0, 0, 0, 0};
    GLint saved_[kCount] = {};
    GLint pack_buffer_ = 0, read_framebuffer_ = 0;
};

}  // namespace

Presenter::Presenter(Display *display, Drawable target, VisualID visual) : display_(display), target_(target) {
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
    gc_ = XCreateGC(display_, target_, 0, nullptr);
}

Presenter::~Presenter() {
    if (image_) {
        image_->data = nullptr;  // pixels_, not Xlib's to free
        XDestroyImage(image_);
    }
    if (gc_) XFreeGC(display_, gc_);
}

bool Presenter::size(int &width, int &height) {
    if (!gc_) return false;
    Window root;
    int x, y;
    unsigned w = 0, h = 0, border, depth;
    if (!XGetGeometry(display_, target_, &root, &x, &y, &w, &h, &border, &depth)) return false;
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return true;
}

bool Presenter::ensure_image(int width, int height) {
    if (image_ && image_->width == width && image_->height == height) return true;
    if (image_) {
        image_->data = nullptr;
        XDestroyImage(image_);
        image_ = nullptr;
    }
    image_ = XCreateImage(display_, visual_, depth_, ZPixmap, 0, nullptr, width, height, 32, 0);
    if (!image_) return false;
    image_->byte_order = LSBFirst;  // our bytes are in this machine's order; Xlib swaps if need be
    image_->bitmap_bit_order = LSBFirst;
    pixels_.assign(static_cast<std::size_t>(image_->bytes_per_line) * height, 0);
    image_->data = reinterpret_cast<char *>(pixels_.data());
    return true;
}

void Presenter::present(const Framebuffer &framebuffer, GLenum attachment) {
    if (!gc_ || format_ == 0) {
        static bool warned = false;
        if (!warned) warn("a drawable's visual is not 24-bit RGB; its frames are not shown");
        warned = true;
        return;
    }
    const int width = framebuffer.width(), height = framebuffer.height();
    if (!ensure_image(width, height)) return;
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
    rows_.resize(row_bytes * height);

    const double start = now_ms();
    {
        PackStateGuard guard;
        gl().BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer.name());
        gl().ReadBuffer(attachment);
        gl().ReadPixels(0, 0, width, height, format_, GL_UNSIGNED_BYTE, rows_.data());
        GLenum names[2];  // the application's read buffer back
        if (framebuffer.attachments(framebuffer.read_buffer, names) > 0) gl().ReadBuffer(names[0]);
    }
    // GL's rows run bottom up, X's top down.
    for (int y = 0; y < height; ++y)
        std::memcpy(pixels_.data() + static_cast<std::size_t>(y) * image_->bytes_per_line,
                    rows_.data() + static_cast<std::size_t>(height - 1 - y) * row_bytes, row_bytes);
    const double read = now_ms();
    XPutImage(display_, target_, gc_, image_, 0, 0, 0, 0, width, height);
    // Synchronous for now: once the swap returns, the program's own requests see the frame.
    XSync(display_, False);
    stats().record_frame(read - start, now_ms() - read, static_cast<std::size_t>(image_->bytes_per_line) * height);
}

}  // namespace glr
