// fbconfigs.h - the GLX framebuffer configurations glremote offers on a display.
//
// The display server may have no GLX, so the table is synthetic (as VirtualGL's is): for
// each X visual of depth 24 or 32 that is TrueColor or DirectColor, configs with and
// without double buffering and depth/stencil buffers, all 8 bits a channel with alpha
// (the 32-bit pixel has the room, as Mesa's own configs on Xvfb do). The back end renders
// each one into framebuffer objects of exactly these sizes.
#pragma once

#include <vector>

#include "glr_types.h"

namespace glr {

// The largest pbuffer side: GL_MAX_RENDERBUFFER_SIZE of llvmpipe, and at most that of GPUs.
constexpr int kMaxPbufferSize = 16384;

struct FBConfig {
    int id = 0;  // GLX_FBCONFIG_ID, unique in the process
    int screen = 0;
    VisualID visual_id = 0;
    int visual_type = 0;  // GLX_TRUE_COLOR or GLX_DIRECT_COLOR
    int x_depth = 24;     // of the X visual
    int red = 8, green = 8, blue = 8, alpha = 8;
    bool double_buffer = true;
    int depth = 24, stencil = 8;
    int buffer_size() const { return red + green + blue + alpha; }
};

// The configs of every visual of `screen` that glremote can draw into.
std::vector<FBConfig> make_fbconfigs(Display *display, int screen, int &next_id);

// GLX 1.3's attribute of a config: Success, or GLX_BAD_ATTRIBUTE for an unknown one.
int fbconfig_attribute(const FBConfig &config, int attribute, int *value);

// glXChooseFBConfig: the configs that match `attributes` (None-terminated pairs, may be
// NULL), best first, by GLX 1.4's table 3.4. Empty on an unknown attribute.
std::vector<const FBConfig *> choose_fbconfigs(const std::vector<FBConfig> &configs, const int *attributes);

// glXChooseVisual (GLX 1.2 list: booleans without values): the best config, or nullptr.
const FBConfig *choose_visual_config(const std::vector<FBConfig> &configs, const int *attributes);

}  // namespace glr
