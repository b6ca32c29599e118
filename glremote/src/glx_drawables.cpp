// glx_drawables.cpp - swaps (the frame goes to the window), GLX windows, drawable queries.
#include "contexts.h"
#include "displays.h"
#include "gl_real.h"
#include "glr_enums.h"
#include "glr_runtime.h"

using namespace glr;

GLR_IMPL void glr_glXSwapBuffers(Display *dpy, GLXDrawable drawable) {
    std::lock_guard lock(registry_lock());
    Current &now = current();
    if (!now.context) return;
    auto it = now.context->framebuffers.find(drawable);
    DrawableRecord *record = find_drawable(dpy, drawable, nullptr);
    if (it == now.context->framebuffers.end() || !record) return;
    Framebuffer &framebuffer = *it->second;
    if (!framebuffer.double_buffered()) return;  // GLX: no effect on a single-buffered drawable
    record->presenter->present(framebuffer);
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
    if (!record) return;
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

// The rendering is done when glFinish returns; X's requests are the server's to order.
GLR_IMPL void glr_glXWaitGL(void) {
    if (current().context) gl().Finish();
}

GLR_IMPL void glr_glXWaitX(void) {
    if (current().display) XSync(current().display, False);
}
