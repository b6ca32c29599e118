// glx_drawables.cpp - swaps (the frame goes to the window), GLX windows, drawable queries.
#include "contexts.h"
#include "displays.h"
#include "gl_real.h"
#include "glr_enums.h"
#include "glr_runtime.h"
#include "glx_errors.h"

namespace glr {

void show_front_buffer() {
    std::lock_guard lock(registry_lock());
    Current &now = current();
    Framebuffer *framebuffer = now.draw_framebuffer;
    if (!now.context || !framebuffer || !framebuffer->draws_front(framebuffer->draw_buffer)) return;
    if (DrawableRecord *record = find_drawable(now.display, now.draw, nullptr))
        record->presenter->present(*framebuffer, framebuffer->front_attachment());
}

void follow_window_size() {
    std::lock_guard lock(registry_lock());
    Current &now = current();
    auto follow = [&](XID id, Framebuffer *framebuffer) {
        DrawableRecord *record = framebuffer ? find_drawable(now.display, id, nullptr) : nullptr;
        int width = 0, height = 0;
        if (record && record->presenter->window_size(width, height)) framebuffer->resize(width, height);
    };
    follow(now.draw, now.draw_framebuffer);
    if (now.read_framebuffer != now.draw_framebuffer) follow(now.read, now.read_framebuffer);
}

}  // namespace glr

using namespace glr;

GLR_IMPL void glr_glXSwapBuffers(Display *dpy, GLXDrawable drawable) {
    std::lock_guard lock(registry_lock());
    DrawableRecord *record = find_drawable(dpy, drawable, nullptr);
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
    record->presenter->present(framebuffer, framebuffer.back_attachment());
    framebuffer.swap_buffers();
    int width = 0, height = 0;
    if (record->presenter->window_size(width, height)) framebuffer.resize(width, height);
}

GLR_IMPL GLXWindow glr_glXCreateWindow(Display *dpy, GLXFBConfig config, Window win, const int *) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = find_config(dpy, config);
    // The GLX window is the X window itself: one record, whichever name the program uses.
    return found && find_drawable(dpy, win, found) ? win : None;
}

GLR_IMPL void glr_glXDestroyWindow(Display *, GLXWindow) {}

GLR_IMPL void glr_glXQueryDrawable(Display *dpy, GLXDrawable draw, int attribute, unsigned int *value) {
    std::lock_guard lock(registry_lock());
    DrawableRecord *record = find_drawable(dpy, draw, nullptr);
    if (!record) {
        raise_glx_error(dpy, GLXBadDrawable, draw, X_GLXGetDrawableAttributes);
        return;
    }
    int width = 0, height = 0;
    record->presenter->window_size(width, height);
    switch (attribute) {
    case GLX_WIDTH: *value = static_cast<unsigned>(width); break;
    case GLX_HEIGHT: *value = static_cast<unsigned>(height); break;
    case GLX_FBCONFIG_ID: *value = static_cast<unsigned>(record->config->id); break;
    case GLX_PRESERVED_CONTENTS:
    case GLX_LARGEST_PBUFFER: *value = 0; break;
    default: break;
    }
}

// The rendering is done when glFinish returns, and the front buffer shown if drawn;
// X's requests are the server's to order.
GLR_IMPL void glr_glXWaitGL(void) {
    if (!current().context) return;
    gl().Finish();
    show_front_buffer();
}

GLR_IMPL void glr_glXWaitX(void) {
    if (current().display) XSync(current().display, False);
}
