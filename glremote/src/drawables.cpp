#include "drawables.h"

#include <map>

#include "displays.h"

namespace glr {
namespace {

std::map<std::pair<Display *, XID>, std::unique_ptr<DrawableRecord>> &records() {
    static auto *map = new std::map<std::pair<Display *, XID>, std::unique_ptr<DrawableRecord>>;
    return *map;
}

// A presenter on glremote's connection for `target`; nullptr when there is no such drawable.
std::shared_ptr<Presenter> make_presenter(Display *display, Drawable target, VisualID visual) {
    auto connection = presentation_connection(display);
    if (!connection) return nullptr;
    XSync(display, False);  // the server knows the program's drawable before glremote's connection asks
    auto presenter = std::make_shared<Presenter>(std::move(connection), target, visual);
    return presenter->valid() ? std::move(presenter) : nullptr;
}

DrawableRecord *add(std::unique_ptr<DrawableRecord> record) {
    const auto key = std::pair{record->display, record->id};
    return (records()[key] = std::move(record)).get();
}

}  // namespace

bool DrawableRecord::size(int &out_width, int &out_height) const {
    if (presenter) return presenter->size(out_width, out_height);
    out_width = width;
    out_height = height;
    return true;
}

DrawableRecord *find_drawable(Display *display, XID id) {
    auto it = records().find({display, id});
    return it == records().end() ? nullptr : it->second.get();
}

DrawableRecord *window_drawable(Display *display, Window window, const FBConfig &config) {
    if (DrawableRecord *known = find_drawable(display, window)) return known;
    auto record = std::make_unique<DrawableRecord>();
    record->display = display;
    record->id = window;
    record->config = config;
    record->presenter = make_presenter(display, window, config.visual_id);
    return record->presenter ? add(std::move(record)) : nullptr;
}

XID add_pbuffer(Display *display, const FBConfig &config, int width, int height, bool preserved, bool largest) {
    auto record = std::make_unique<DrawableRecord>();
    record->kind = DrawableRecord::Kind::kPbuffer;
    record->display = display;
    record->id = XAllocID(display);  // an XID nothing else of the program's can have
    record->config = config;
    record->width = width;
    record->height = height;
    record->preserved = preserved;
    record->largest = largest;
    return add(std::move(record))->id;
}

XID add_pixmap(Display *display, const FBConfig &config, Pixmap pixmap) {
    auto record = std::make_unique<DrawableRecord>();
    record->kind = DrawableRecord::Kind::kPixmap;
    record->display = display;
    record->id = pixmap;  // the GLX pixmap is the X pixmap itself, as a GLX window is its window
    record->config = config;
    record->config.double_buffer = false;  // GLX pixmaps are single-buffered
    record->presenter = make_presenter(display, pixmap, config.visual_id);
    return record->presenter ? add(std::move(record))->id : None;
}

void forget_drawable(Display *display, XID id) { records().erase({display, id}); }

void forget_drawables(Display *display) {
    auto &map = records();
    for (auto it = map.begin(); it != map.end();) it = it->first.first == display ? map.erase(it) : std::next(it);
}

}  // namespace glr
