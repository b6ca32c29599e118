// swap_control.h - swap intervals (GLX_EXT/MESA/SGI_swap_control), emulated: see
// swap_control.cpp.
#pragma once

#include "drawables.h"

namespace glr {

// GLX_MAX_SWAP_INTERVAL_EXT; a larger interval is clamped to it (VirtualGL's figure).
constexpr int kMaxSwapInterval = 8;

// Waits until `drawable`'s next swap is due by its swap interval (none where it is 0).
// Called by glXSwapBuffers without the registry lock held.
void pace_swap(Display *display, GLXDrawable drawable);

}  // namespace glr
