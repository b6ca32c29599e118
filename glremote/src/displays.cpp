#include "displays.h"

#include "drawables.h"
#include "glx_errors.h"
#include "log.h"

#include <algorithm>
#include <atomic>

namespace glr {
namespace {

std::map<Display *, DisplayRecord> &records() {
    static auto *map = new std::map<Display *, DisplayRecord>;  // outlives static destructors
    return *map;
}

int forget_display(Display *display, XExtCodes *) {
    std::lock_guard lock(registry_lock());
    forget_drawables(display);
    records().erase(display);
    return 0;
}

std::atomic<unsigned long> errors_dropped{0};

// Every X error on glremote's own connection is dropped (False: not for the handler).
Bool drop_error(Display *, XErrorEvent *, xError *) {
    ++errors_dropped;
    return False;
}

// Numbers above every extension the server has, so that glremote's GLX codes never
// collide with a real extension's (the server has no GLX to give us any).
void pick_codes(Display *display, DisplayRecord &record) {
    int major_opcode = 0, first_error = 0, first_event = 0;
    int count = 0;
    char **names = XListExtensions(display, &count);
    for (int i = 0; i < count; ++i) {
        int opcode = 0, event = 0, error = 0;
        if (XQueryExtension(display, names[i], &opcode, &event, &error)) {
            major_opcode = std::max(major_opcode, opcode);
            first_error = std::max(first_error, error);
            first_event = std::max(first_event, event);
        }
    }
    XFreeExtensionList(names);
    // Each extension claims at most a few dozen codes; Xlib's numbers stop at 255 / 127.
    record.major_opcode = std::clamp(major_opcode + 1, 128, 255);
    record.error_base = std::clamp(first_error + 32, FirstExtensionError, 255 - __GLX_NUMBER_ERRORS);
    record.event_base = std::clamp(first_event + 16, LASTEvent, 127 - __GLX_NUMBER_EVENTS);
}

// A lost connection, the program's or glremote's: one line, and the process ends (it cannot
// draw any more; waiting threads would otherwise wait for ever).
[[noreturn]] void connection_lost(Display *display) {
    fatal("%s: the connection to the X server was lost", DisplayString(display));
}

int lost_io_error(Display *display) { connection_lost(display); }
void lost_io_exit(Display *display, void *) { connection_lost(display); }

}  // namespace

std::recursive_mutex &registry_lock() {
    static auto *lock = new std::recursive_mutex;
    return *lock;
}

DisplayRecord &display_record(Display *display) {
    auto [it, fresh] = records().try_emplace(display);
    if (fresh) {
        it->second.codes = XAddExtension(display);
        XESetCloseDisplay(display, it->second.codes->extension, forget_display);
        pick_codes(display, it->second);
    }
    return it->second;
}


void take_over_default_io_errors() {
    auto previous = XSetIOErrorHandler(nullptr);  // nullptr: Xlib's default, which it returns
    auto xlib_default = XSetIOErrorHandler(previous);
    // Only where the program keeps Xlib's default: a handler of its own stays its own.
    if (previous == xlib_default) XSetIOErrorHandler(lost_io_error);
}

unsigned long dropped_errors() { return errors_dropped.load(); }

std::shared_ptr<PresentationConnection> presentation_connection(Display *display) {
    DisplayRecord &record = display_record(display);
    if (!record.presentation) {
        Display *opened = XOpenDisplay(DisplayString(display));
        if (!opened) return nullptr;
        for (int code = 1; code < 256; ++code) XESetWireToError(opened, code, drop_error);
        XSetIOErrorExitHandler(opened, lost_io_exit, nullptr);
        record.presentation = std::make_shared<PresentationConnection>(opened);
    }
    return record.presentation;
}

const std::vector<FBConfig> &screen_configs(Display *display, int screen) {
    static std::atomic<int> next_id{1};
    DisplayRecord &record = display_record(display);
    auto it = record.screens.find(screen);
    if (it == record.screens.end()) {
        int id = next_id.load();
        it = record.screens.emplace(screen, make_fbconfigs(display, screen, id)).first;
        next_id = id;
        for (const FBConfig &c : it->second) record.visual_config.try_emplace(c.visual_id, &c);
    }
    return it->second;
}

const FBConfig *find_config(Display *display, GLXFBConfig handle) {
    const auto *config = reinterpret_cast<const FBConfig *>(handle);
    for (const auto &[screen, configs] : display_record(display).screens)
        if (!configs.empty() && config >= configs.data() && config < configs.data() + configs.size()) return config;
    return nullptr;
}

const FBConfig *visual_config(Display *display, VisualID visual) {
    for (int screen = 0; screen < ScreenCount(display); ++screen) screen_configs(display, screen);
    const auto &map = display_record(display).visual_config;
    auto it = map.find(visual);
    return it == map.end() ? nullptr : it->second;
}

XVisualInfo *visual_info(Display *display, const FBConfig &config) {
    XVisualInfo pattern{};
    pattern.visualid = config.visual_id;
    pattern.screen = config.screen;
    int count = 0;
    return XGetVisualInfo(display, VisualIDMask | VisualScreenMask, &pattern, &count);
}

}  // namespace glr
