// glx_drawables.cpp - swaps and front buffers (the frame goes to the window or pixmap), GLX
// windows, pbuffers and pixmaps, drawable queries, and the program's XDestroyWindow.
#include <dlfcn.h>

#include "contexts.h"
#include "displays.h"
#include "gl_real.h"
#include "glr_enums.h"
#include "glr_runtime.h"
#include "glx_errors.h"
#include "log.h"
#include "stats.h"
#include "swap_control.h"

namespace glr {
namespace {

// glremote's context in `context`'s share group, made on first use; false if the back end
// cannot make one (then no frame is shown).
bool ensure_helper(Context &context) {
    if (context.group->helper) return true;
    std::string error;
    context.group->helper = backend().create_context(context.request, context.backend.get(), error);
    if (!context.group->helper) {
        static bool warned = false;
        if (!warned) warn("no context for the frame thread (%s): frames are not shown", error.c_str());
        warned = true;
    }
    return context.group->helper != nullptr;
}

bool can_show(Context &context, const DrawableRecord &record) {
    return record.presenter && record.presenter->format() != 0 && ensure_helper(context);
}

// A swap: the back buffer's renderbuffer, fenced, to the frame thread, which reads it once the
// rendering is done. The swap does not wait for the rendering.
void submit_back_buffer(Context &context, DrawableRecord &record, Framebuffer &framebuffer, double started_ms) {
    if (!can_show(context, record)) return;
    Frame frame;
    frame.presenter = record.presenter;
    frame.group = context.group;
    frame.renderbuffer = framebuffer.back_renderbuffer();
    frame.pixels.fence = gl().FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl().Flush();  // so that the frame thread's wait can see the fence signal
    frame.pixels.width = framebuffer.width();
    frame.pixels.height = framebuffer.height();
    frame.pixels.format = record.presenter->format();
    frame.swapped_ms = started_ms;
    pipeline().submit(std::move(frame));
}

// A front-buffer frame: read into a pixel buffer object now (the program goes on drawing
// into that buffer), handed to the frame thread to map. `started_ms`: when the program's
// call began, for the swap-to-screen latency.
void submit_frame(Context &context, DrawableRecord &record, Framebuffer &framebuffer, GLenum attachment,
                  double started_ms) {
    if (!can_show(context, record)) return;
    PboRing &pbos = framebuffer.pbos();
    int slot = pbos.try_acquire();
    if (slot < 0) {
        pipeline().drop_waiting(record.presenter.get());
        slot = pbos.acquire();
    }
    Frame frame;
    frame.presenter = record.presenter;
    frame.group = context.group;
    frame.ring = &pbos;
    frame.slot = slot;
    frame.pixels = start_readback(framebuffer, attachment, record.presenter->format(), pbos.name(slot));
    frame.swapped_ms = started_ms;
    pipeline().submit(std::move(frame));
}

}  // namespace

void show_front_buffer() {
    const double started = now_ms();
    std::lock_guard lock(registry_lock());
    Current &now = current();
    Framebuffer *framebuffer = now.draw_framebuffer;
    if (!now.context || !framebuffer || !framebuffer->draws_front(framebuffer->draw_buffer)) return;
    if (DrawableRecord *record = find_drawable(now.display, now.draw))
        submit_frame(*now.context, *record, *framebuffer, framebuffer->front_attachment(), started);
}

void finish_frames() {
    std::shared_ptr<Presenter> presenter;
    {
        std::lock_guard lock(registry_lock());
        Current &now = current();
        DrawableRecord *record = now.context ? find_drawable(now.display, now.draw) : nullptr;
        if (record) presenter = record->presenter;
    }
    if (presenter) pipeline().drain(presenter.get());  // without the registry lock: the thread may need it
}

void follow_window_size() {
    std::lock_guard lock(registry_lock());
    Current &now = current();
    auto follow = [&](XID id, Framebuffer *framebuffer) {
        DrawableRecord *record = framebuffer ? find_drawable(now.display, id) : nullptr;
        int width = 0, height = 0;
        if (record && record->size(width, height)) framebuffer->resize(width, height);
    };
    follow(now.draw, now.draw_framebuffer);
    if (now.read_framebuffer != now.draw_framebuffer) follow(now.read, now.read_framebuffer);
}

}  // namespace glr

using namespace glr;

namespace {

// The config handle's record, or a GLXBadFBConfig error of `request`.
const FBConfig *config_or_error(Display *dpy, GLXFBConfig config, int request) {
    const FBConfig *found = find_config(dpy, config);
    if (!found) raise_glx_error(dpy, GLXBadFBConfig, 0, request);
    return found;
}

void destroy_drawable(Display *dpy, XID id, DrawableRecord::Kind kind, int error, int request) {
    std::lock_guard lock(registry_lock());
    DrawableRecord *record = find_drawable(dpy, id);
    if (!record || record->kind != kind) {
        raise_glx_error(dpy, error, id, request);
        return;
    }
    forget_drawable(dpy, id);
    drop_forgotten_framebuffers();
}

}  // namespace

GLR_IMPL void glr_glXSwapBuffers(Display *dpy, GLXDrawable drawable) {
    const double started = now_ms();
    pace_swap(dpy, drawable);
    std::lock_guard lock(registry_lock());
    DrawableRecord *record = find_drawable(dpy, drawable);
    if (!record && current().context) record = window_drawable(dpy, drawable, current().context->config);
    if (!record) {
        raise_glx_error(dpy, GLXBadDrawable, drawable, X_GLXSwapBuffers);
        return;
    }
    Current &now = current();
    if (!now.context) return;
    auto it = now.context->framebuffers.find(drawable);
    if (it == now.context->framebuffers.end()) return;  // not drawn in this thread's context
    Framebuffer &framebuffer = *it->second;
    if (!framebuffer.double_buffered()) return;  // GLX: no effect on a single-buffered drawable
    submit_back_buffer(*now.context, *record, framebuffer, started);
    framebuffer.swap_buffers();
    int width = 0, height = 0;
    if (record->size(width, height)) framebuffer.resize(width, height);
    stats().record_swap(now_ms() - started);
}

GLR_IMPL GLXWindow glr_glXCreateWindow(Display *dpy, GLXFBConfig config, Window win, const int *) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = config_or_error(dpy, config, X_GLXCreateWindow);
    if (!found) return None;
    // The GLX window is the X window itself: one record, whichever name the program uses.
    if (window_drawable(dpy, win, *found)) return win;
    raise_x_error(dpy, BadWindow, win, X_GLXCreateWindow);
    return None;
}

GLR_IMPL void glr_glXDestroyWindow(Display *dpy, GLXWindow win) {
    destroy_drawable(dpy, win, DrawableRecord::Kind::kWindow, GLXBadWindow, X_GLXDestroyWindow);
}

GLR_IMPL GLXPbuffer glr_glXCreatePbuffer(Display *dpy, GLXFBConfig config, const int *attrib_list) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = config_or_error(dpy, config, X_GLXCreatePbuffer);
    if (!found) return None;
    int width = 0, height = 0;
    bool preserved = true, largest = false;
    for (const int *p = attrib_list; p != nullptr && *p != None; p += 2) {
        switch (p[0]) {
        case GLX_PBUFFER_WIDTH: width = p[1]; break;
        case GLX_PBUFFER_HEIGHT: height = p[1]; break;
        case GLX_PRESERVED_CONTENTS: preserved = p[1] != 0; break;
        case GLX_LARGEST_PBUFFER: largest = p[1] != 0; break;
        default: raise_x_error(dpy, BadValue, static_cast<XID>(p[0]), X_GLXCreatePbuffer); return None;
        }
    }
    if (largest) {
        width = std::min(width, kMaxPbufferSize);
        height = std::min(height, kMaxPbufferSize);
    }
    if (width < 0 || height < 0 || width > kMaxPbufferSize || height > kMaxPbufferSize) {
        raise_x_error(dpy, BadAlloc, 0, X_GLXCreatePbuffer);
        return None;
    }
    // GLX's default size is 0x0; a framebuffer object needs at least one pixel.
    return add_pbuffer(dpy, *found, std::max(width, 1), std::max(height, 1), preserved, largest);
}

GLR_IMPL void glr_glXDestroyPbuffer(Display *dpy, GLXPbuffer pbuf) {
    destroy_drawable(dpy, pbuf, DrawableRecord::Kind::kPbuffer, GLXBadPbuffer, X_GLXDestroyPbuffer);
}

GLR_IMPL GLXPixmap glr_glXCreatePixmap(Display *dpy, GLXFBConfig config, Pixmap pixmap, const int *) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = config_or_error(dpy, config, X_GLXCreatePixmap);
    if (!found) return None;
    const XID id = add_pixmap(dpy, *found, pixmap);
    if (id == None) raise_x_error(dpy, BadPixmap, pixmap, X_GLXCreatePixmap);
    return id;
}

GLR_IMPL GLXPixmap glr_glXCreateGLXPixmap(Display *dpy, XVisualInfo *visual, Pixmap pixmap) {
    std::lock_guard lock(registry_lock());
    const FBConfig *config = visual ? visual_config(dpy, visual->visualid) : nullptr;
    if (!config) {
        raise_x_error(dpy, BadValue, visual ? visual->visualid : 0, X_GLXCreateGLXPixmap);
        return None;
    }
    const XID id = add_pixmap(dpy, *config, pixmap);
    if (id == None) raise_x_error(dpy, BadPixmap, pixmap, X_GLXCreateGLXPixmap);
    return id;
}

GLR_IMPL void glr_glXDestroyPixmap(Display *dpy, GLXPixmap pixmap) {
    destroy_drawable(dpy, pixmap, DrawableRecord::Kind::kPixmap, GLXBadPixmap, X_GLXDestroyPixmap);
}

GLR_IMPL void glr_glXDestroyGLXPixmap(Display *dpy, GLXPixmap pixmap) {
    destroy_drawable(dpy, pixmap, DrawableRecord::Kind::kPixmap, GLXBadPixmap, X_GLXDestroyGLXPixmap);
}

GLR_IMPL void glr_glXQueryDrawable(Display *dpy, GLXDrawable draw, int attribute, unsigned int *value) {
    std::lock_guard lock(registry_lock());
    DrawableRecord *record = find_drawable(dpy, draw);
    if (!record) {
        raise_glx_error(dpy, GLXBadDrawable, draw, X_GLXGetDrawableAttributes);
        return;
    }
    int width = 0, height = 0;
    record->size(width, height);
    switch (attribute) {
    case GLX_WIDTH: *value = static_cast<unsigned>(width); break;
    case GLX_HEIGHT: *value = static_cast<unsigned>(height); break;
    case GLX_FBCONFIG_ID: *value = static_cast<unsigned>(record->config.id); break;
    case GLX_PRESERVED_CONTENTS: *value = record->preserved; break;
    case GLX_LARGEST_PBUFFER: *value = record->largest; break;
    case GLX_SWAP_INTERVAL_EXT: *value = static_cast<unsigned>(record->swap_interval); break;
    case GLX_MAX_SWAP_INTERVAL_EXT: *value = kMaxSwapInterval; break;
    default: break;
    }
}

// The rendering is done when glFinish returns, and the front buffer shown if drawn;
// X's requests are the server's to order.
GLR_IMPL void glr_glXWaitGL(void) {
    if (!current().context) return;
    gl().Finish();
    show_front_buffer();
    finish_frames();
}

GLR_IMPL void glr_glXWaitX(void) {
    if (current().display) XSync(current().display, False);
}

// A destroyed window's record (its presenter's GC on glremote's connection) goes with it, so
// a program that opens and closes windows in turn holds no more than one of its own.
extern "C" GLR_EXPORT int XDestroyWindow(Display *display, Window window) {
    using Real = int (*)(Display *, Window);
    static Real real = reinterpret_cast<Real>(dlsym(RTLD_NEXT, "XDestroyWindow"));
    if (!real) fatal("XDestroyWindow: not found in libX11");
    {
        std::lock_guard lock(registry_lock());
        forget_drawable(display, window);
        drop_forgotten_framebuffers();
    }
    return real(display, window);
}
