// displays.h - what glremote keeps per X display the application opens: its config table
// per screen, which config each visual stands for, and the GLX extension's codes.
//
// The record lives until the application closes the display (an Xlib close hook), so a
// new Display at the same address never sees an old one's configs.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "fbconfigs.h"
#include "glr_types.h"
#include "presenter.h"

namespace glr {

struct DisplayRecord {
    XExtCodes *codes = nullptr;  // glremote's extension entry in Xlib (close hook, errors)
    // glremote's own connection to the same server, for frames: its X errors (a window the
    // program destroyed) are dropped, the program's handler never sees them. Opened on
    // first use; let go when the program closes its display (frames in flight hold it).
    std::shared_ptr<PresentationConnection> presentation;
    // GLX's numbers on this display, above every extension the server has: the major
    // opcode its errors name, its first error and first event.
    int major_opcode = 0, error_base = 0, event_base = 0;
    std::map<int, std::vector<FBConfig>> screens;
    // The config a visual stands for: the one glXChooseVisual or glXGetVisualFromFBConfig
    // picked last, else the visual's first (double-buffered, depth and stencil).
    std::map<VisualID, const FBConfig *> visual_config;
};

// The process-wide lock of every record here, of contexts and of drawables.
std::recursive_mutex &registry_lock();

// The record of `display` (made on first use). Callers hold registry_lock().
DisplayRecord &display_record(Display *display);

// glremote's own connection to `display`'s server; nullptr if it cannot be opened.
// Callers hold registry_lock().
std::shared_ptr<PresentationConnection> presentation_connection(Display *display);

// At start: a lost connection to the X server ends the process with one `glremote: error:`
// line, where the program keeps Xlib's default I/O error handler (glremote's own
// connections always do).
void take_over_default_io_errors();

// X errors dropped on glremote's connections so far: a request failed if it grew.
unsigned long dropped_errors();

// The configs of one screen (made on first use). Callers hold registry_lock().
const std::vector<FBConfig> &screen_configs(Display *display, int screen);

// A config handed out as a GLXFBConfig, if it is one of `display`'s; else nullptr.
const FBConfig *find_config(Display *display, GLXFBConfig handle);

// The config `visual` stands for, or nullptr if glremote offers none on that visual.
const FBConfig *visual_config(Display *display, VisualID visual);

// An XVisualInfo of the config's visual, for the application to XFree; nullptr if gone.
XVisualInfo *visual_info(Display *display, const FBConfig &config);

}  // namespace glr
