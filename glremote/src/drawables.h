// drawables.h - the GLX drawables glremote knows: the program's X windows (recorded when a
// context is first made current on one, or by glXCreateWindow), pbuffers and GLX pixmaps.
// Windows and pixmaps are shown through a presenter; pbuffers are never shown.
#pragma once

#include <memory>

#include "fbconfigs.h"
#include "glr_types.h"
#include "presenter.h"

namespace glr {

struct DrawableRecord {
    enum class Kind { kWindow, kPbuffer, kPixmap };
    Kind kind = Kind::kWindow;
    Display *display = nullptr;
    XID id = 0;
    FBConfig config;  // a pixmap's is single-buffered whatever its config says
    int width = 0, height = 0;  // a pbuffer's
    bool preserved = false, largest = false;  // a pbuffer's attributes, as asked
    std::shared_ptr<Presenter> presenter;  // windows and pixmaps (frames in flight share it)
    int swap_interval = 0;     // swap_control.h
    double next_swap_ms = 0;   // when its next swap is due by that interval (now_ms's clock)

    // The size now: a window's or pixmap's from the server, a pbuffer's own.
    bool size(int &out_width, int &out_height) const;
};

// All of these: callers hold registry_lock().

// The record of `id`, or nullptr.
DrawableRecord *find_drawable(Display *display, XID id);

// The record of window `window`, made with `config` if there is none; nullptr if no such window.
DrawableRecord *window_drawable(Display *display, Window window, const FBConfig &config);

// A new pbuffer (under a new XID of the program's display) or GLX pixmap (under the X
// pixmap's XID); None on failure.
XID add_pbuffer(Display *display, const FBConfig &config, int width, int height, bool preserved, bool largest);
XID add_pixmap(Display *display, const FBConfig &config, Pixmap pixmap);

// The program destroyed the drawable (or its display): its record goes.
void forget_drawable(Display *display, XID id);
void forget_drawables(Display *display);

}  // namespace glr
