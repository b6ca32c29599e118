#include "readback.h"

#include "framebuffers.h"
#include "gl_real.h"
#include "glr_enums.h"

namespace glr {
namespace {

// The program's pixel-pack state, set to GL's defaults for our read and put back after.
class PixelPackGuard {
  public:
    PixelPackGuard() {
        for (std::size_t i = 0; i < kCount; ++i) gl().GetIntegerv(kNames[i], &saved_[i]);
        gl().GetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &pack_buffer_);
        gl().GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &read_framebuffer_);
        for (std::size_t i = 0; i < kCount; ++i) gl().PixelStorei(kNames[i], kDefaults[i]);
    }
    ~PixelPackGuard() {
        for (std::size_t i = 0; i < kCount; ++i) gl().PixelStorei(kNames[i], saved_[i]);
        gl().BindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(pack_buffer_));
        gl().BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(read_framebuffer_));
    }
    PixelPackGuard(const PixelPackGuard &) = delete;
    PixelPackGuard &operator=(const PixelPackGuard &) = delete;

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

PboRing::PboRing() { gl().GenBuffers(kSize, names_.data()); }

PboRing::~PboRing() {
    std::unique_lock lock(lock_);
    freed_.wait(lock, [this] {
        for (bool b : busy_)
            if (b) return false;
        return true;
    });
    if (!abandoned_) gl().DeleteBuffers(kSize, names_.data());
}

int PboRing::try_acquire() {
    std::lock_guard lock(lock_);
    for (int i = 0; i < kSize; ++i) {
        if (!busy_[i]) {
            busy_[i] = true;
            return i;
        }
    }
    return -1;
}

int PboRing::acquire() {
    std::unique_lock lock(lock_);
    for (;;) {
        for (int i = 0; i < kSize; ++i) {
            if (!busy_[i]) {
                busy_[i] = true;
                return i;
            }
        }
        freed_.wait(lock);
    }
}

void PboRing::release(int slot) {
    // Notified with the lock held: the ring's destructor may free it the moment it sees
    // every slot free.
    std::lock_guard lock(lock_);
    busy_[slot] = false;
    freed_.notify_all();
}

StartedReadback start_readback(const Framebuffer &framebuffer, GLenum attachment, GLenum format, GLuint pbo) {
    StartedReadback started{pbo, nullptr, framebuffer.width(), framebuffer.height(), format};
    PixelPackGuard guard;
    gl().BindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer.name());
    gl().ReadBuffer(attachment);
    gl().BindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    gl().BufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(started.width) * started.height * 4, nullptr,
                    GL_STREAM_READ);
    gl().ReadPixels(0, 0, started.width, started.height, format, GL_UNSIGNED_BYTE, nullptr);
    GLenum names[2];  // the program's read buffer back
    if (framebuffer.attachments(framebuffer.read_buffer, names) > 0) gl().ReadBuffer(names[0]);
    started.fence = gl().FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl().Flush();  // so that the frame thread's wait can see the fence signal
    return started;
}

}  // namespace glr
