// swap_control.cpp - GLX_EXT_swap_control, GLX_MESA_swap_control and GLX_SGI_swap_control.
//
// The display glremote shows frames on has no vertical retrace that the program could wait
// for, so a swap interval N is emulated as VirtualGL does: a drawable's swaps are at least
// N periods of GLREMOTE_REFRESH_RATE (--refresh-rate, 60 Hz by default) apart, the program
// waiting in glXSwapBuffers. The interval starts at 0 (swaps not held back, as glremote's
// frames always were): nothing on such a display refreshes until the program asks.
#include <chrono>
#include <cstdlib>
#include <thread>

#include "contexts.h"
#include "displays.h"
#include "glr_enums.h"
#include "glr_runtime.h"
#include "glx_errors.h"
#include "stats.h"
#include "swap_control.h"

namespace glr {
namespace {

double refresh_period_ms() {
    static const double period = [] {
        const char *value = std::getenv("GLREMOTE_REFRESH_RATE");
        const double hz = value ? std::atof(value) : 0.0;
        return 1000.0 / (hz > 0 ? hz : 60.0);
    }();
    return period;
}

// The current drawable's record, or nullptr. Callers hold registry_lock().
DrawableRecord *current_drawable() {
    const Current &now = current();
    return now.context && now.draw ? find_drawable(now.display, now.draw) : nullptr;
}

void set_interval(DrawableRecord &record, int interval) {
    record.swap_interval = interval < kMaxSwapInterval ? interval : kMaxSwapInterval;
}

}  // namespace

void pace_swap(Display *display, GLXDrawable drawable) {
    double wait_ms = 0;
    {
        std::lock_guard lock(registry_lock());
        DrawableRecord *record = find_drawable(display, drawable);
        if (!record || record->swap_interval == 0) return;
        const double now = now_ms();
        const double due = record->next_swap_ms > now ? record->next_swap_ms : now;
        record->next_swap_ms = due + record->swap_interval * refresh_period_ms();
        wait_ms = due - now;
    }
    if (wait_ms > 0) std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(wait_ms));
}

}  // namespace glr

using namespace glr;

GLR_IMPL void glr_glXSwapIntervalEXT(Display *dpy, GLXDrawable drawable, int interval) {
    std::lock_guard lock(registry_lock());
    if (interval < 0) {
        raise_x_error(dpy, BadValue, static_cast<XID>(interval), X_GLXVendorPrivate);
        return;
    }
    DrawableRecord *record = find_drawable(dpy, drawable);
    if (!record && current().context) record = window_drawable(dpy, drawable, current().context->config);
    if (!record) {
        raise_x_error(dpy, BadWindow, drawable, X_GLXVendorPrivate);
        return;
    }
    set_interval(*record, interval);
}

GLR_IMPL int glr_glXSwapIntervalMESA(unsigned int interval) {
    std::lock_guard lock(registry_lock());
    if (static_cast<int>(interval) < 0) return GLX_BAD_VALUE;
    DrawableRecord *record = current_drawable();
    if (!record) return GLX_BAD_CONTEXT;
    set_interval(*record, static_cast<int>(interval));
    return 0;
}

GLR_IMPL int glr_glXGetSwapIntervalMESA(void) {
    std::lock_guard lock(registry_lock());
    const DrawableRecord *record = current_drawable();
    return record ? record->swap_interval : 0;
}

// SGI's interval is never 0 (GLX_SGI_swap_control: GLX_BAD_VALUE).
GLR_IMPL int glr_glXSwapIntervalSGI(int interval) {
    std::lock_guard lock(registry_lock());
    if (interval <= 0) return GLX_BAD_VALUE;
    DrawableRecord *record = current_drawable();
    if (!record) return GLX_BAD_CONTEXT;
    set_interval(*record, interval);
    return 0;
}
