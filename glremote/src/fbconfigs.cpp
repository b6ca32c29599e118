// fbconfigs.cpp - the synthetic config table and GLX's matching and sorting rules.
#include "fbconfigs.h"

#include <X11/Xutil.h>

#include <algorithm>
#include <map>

#include "glr_enums.h"

namespace glr {

std::vector<FBConfig> make_fbconfigs(Display *display, int screen, int &next_id) {
    XVisualInfo pattern{};
    pattern.screen = screen;
    int count = 0;
    XVisualInfo *visuals = XGetVisualInfo(display, VisualScreenMask, &pattern, &count);
    std::vector<FBConfig> configs;
    for (int i = 0; i < count; ++i) {
        const XVisualInfo &v = visuals[i];
        const bool direct = v.c_class == DirectColor;
        if ((v.c_class != TrueColor && !direct) || (v.depth != 24 && v.depth != 32)) continue;
        // 8 bits per channel in the 0x00ff0000 / 0xff00 / 0xff layout (or its mirror)
        if (v.bits_per_rgb != 8 || v.green_mask != 0xff00) continue;
        for (bool double_buffer : {true, false}) {
            for (auto [depth, stencil] : {std::pair{24, 8}, std::pair{24, 0}, std::pair{0, 0}}) {
                FBConfig c;
                c.id = next_id++;
                c.screen = screen;
                c.visual_id = v.visualid;
                c.visual_type = direct ? GLX_DIRECT_COLOR : GLX_TRUE_COLOR;
                c.x_depth = v.depth;
                c.double_buffer = double_buffer;
                c.depth = depth;
                c.stencil = stencil;
                configs.push_back(c);
            }
        }
    }
    XFree(visuals);
    return configs;
}

int fbconfig_attribute(const FBConfig &c, int attribute, int *value) {
    switch (attribute) {
    case GLX_FBCONFIG_ID: *value = c.id; break;
    case GLX_BUFFER_SIZE: *value = c.buffer_size(); break;
    case GLX_LEVEL: *value = 0; break;
    case GLX_DOUBLEBUFFER: *value = c.double_buffer; break;
    case GLX_STEREO: *value = False; break;
    case GLX_AUX_BUFFERS: *value = 0; break;
    case GLX_RED_SIZE: *value = c.red; break;
    case GLX_GREEN_SIZE: *value = c.green; break;
    case GLX_BLUE_SIZE: *value = c.blue; break;
    case GLX_ALPHA_SIZE: *value = c.alpha; break;
    case GLX_DEPTH_SIZE: *value = c.depth; break;
    case GLX_STENCIL_SIZE: *value = c.stencil; break;
    case GLX_ACCUM_RED_SIZE:
    case GLX_ACCUM_GREEN_SIZE:
    case GLX_ACCUM_BLUE_SIZE:
    case GLX_ACCUM_ALPHA_SIZE: *value = 0; break;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_BIT; break;
    case GLX_DRAWABLE_TYPE: *value = GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT; break;
    case GLX_X_RENDERABLE: *value = True; break;
    case GLX_VISUAL_ID: *value = static_cast<int>(c.visual_id); break;
    case GLX_X_VISUAL_TYPE: *value = c.visual_type; break;
    case GLX_CONFIG_CAVEAT: *value = GLX_NONE; break;
    case GLX_TRANSPARENT_TYPE: *value = GLX_NONE; break;
    case GLX_TRANSPARENT_INDEX_VALUE:
    case GLX_TRANSPARENT_RED_VALUE:
    case GLX_TRANSPARENT_GREEN_VALUE:
    case GLX_TRANSPARENT_BLUE_VALUE:
    case GLX_TRANSPARENT_ALPHA_VALUE: *value = 0; break;
    case GLX_MAX_PBUFFER_WIDTH:
    case GLX_MAX_PBUFFER_HEIGHT: *value = kMaxPbufferSize; break;
    case GLX_MAX_PBUFFER_PIXELS: *value = kMaxPbufferSize * kMaxPbufferSize; break;
    case GLX_SAMPLE_BUFFERS: *value = 0; break;
    case GLX_SAMPLES: *value = 0; break;
    case GLX_SCREEN: *value = c.screen; break;
    default: return GLX_BAD_ATTRIBUTE;
    }
    return Success;
}

namespace {

enum class Rule { kMinimum, kExact, kMask, kIgnore };

struct Criterion {
    int attribute;
    Rule rule;
    int default_value;
};

// GLX 1.4, table 3.4: how each attribute selects, and its default.
constexpr Criterion kCriteria[] = {
    {GLX_FBCONFIG_ID, Rule::kExact, static_cast<int>(GLX_DONT_CARE)},
    {GLX_BUFFER_SIZE, Rule::kMinimum, 0},
    {GLX_LEVEL, Rule::kExact, 0},
    {GLX_DOUBLEBUFFER, Rule::kExact, static_cast<int>(GLX_DONT_CARE)},
    {GLX_STEREO, Rule::kExact, False},
    {GLX_AUX_BUFFERS, Rule::kMinimum, 0},
    {GLX_RED_SIZE, Rule::kMinimum, 0},
    {GLX_GREEN_SIZE, Rule::kMinimum, 0},
    {GLX_BLUE_SIZE, Rule::kMinimum, 0},
    {GLX_ALPHA_SIZE, Rule::kMinimum, 0},
    {GLX_DEPTH_SIZE, Rule::kMinimum, 0},
    {GLX_STENCIL_SIZE, Rule::kMinimum, 0},
    {GLX_ACCUM_RED_SIZE, Rule::kMinimum, 0},
    {GLX_ACCUM_GREEN_SIZE, Rule::kMinimum, 0},
    {GLX_ACCUM_BLUE_SIZE, Rule::kMinimum, 0},
    {GLX_ACCUM_ALPHA_SIZE, Rule::kMinimum, 0},
    {GLX_RENDER_TYPE, Rule::kMask, GLX_RGBA_BIT},
    {GLX_DRAWABLE_TYPE, Rule::kMask, GLX_WINDOW_BIT},
    {GLX_X_RENDERABLE, Rule::kExact, static_cast<int>(GLX_DONT_CARE)},
    {GLX_X_VISUAL_TYPE, Rule::kExact, static_cast<int>(GLX_DONT_CARE)},
    {GLX_CONFIG_CAVEAT, Rule::kExact, static_cast<int>(GLX_DONT_CARE)},
    {GLX_TRANSPARENT_TYPE, Rule::kExact, GLX_NONE},
    {GLX_TRANSPARENT_INDEX_VALUE, Rule::kIgnore, 0},
    {GLX_TRANSPARENT_RED_VALUE, Rule::kIgnore, 0},
    {GLX_TRANSPARENT_GREEN_VALUE, Rule::kIgnore, 0},
    {GLX_TRANSPARENT_BLUE_VALUE, Rule::kIgnore, 0},
    {GLX_TRANSPARENT_ALPHA_VALUE, Rule::kIgnore, 0},
    {GLX_SAMPLE_BUFFERS, Rule::kMinimum, 0},
    {GLX_SAMPLES, Rule::kMinimum, 0},
};

const Criterion *criterion(int attribute) {
    for (const Criterion &c : kCriteria)
        if (c.attribute == attribute) return &c;
    return nullptr;
}

bool matches(const FBConfig &config, const std::map<int, int> &request) {
    for (const auto &[attribute, wanted] : request) {
        const Criterion *c = criterion(attribute);
        int have = 0;
        if (c->rule == Rule::kIgnore || wanted == static_cast<int>(GLX_DONT_CARE)) continue;
        fbconfig_attribute(config, attribute, &have);
        if (c->rule == Rule::kMinimum && have < wanted) return false;
        if (c->rule == Rule::kExact && have != wanted) return false;
        if (c->rule == Rule::kMask && (have & wanted) != wanted) return false;
    }
    return true;
}

// GLX 1.4's sort: caveat, then more color bits (of the channels asked for), then smaller
// buffer size, single before double buffered, fewer samples, more depth, less stencil, then
// visual type (TrueColor first), then the config id for a stable order.
bool better(const FBConfig &a, const FBConfig &b, const std::map<int, int> &request) {
    auto asked = [&](int attribute) {
        auto it = request.find(attribute);
        return it != request.end() && it->second != 0 && it->second != static_cast<int>(GLX_DONT_CARE);
    };
    auto color_bits = [&](const FBConfig &c) {
        return (asked(GLX_RED_SIZE) ? c.red : 0) + (asked(GLX_GREEN_SIZE) ? c.green : 0) +
               (asked(GLX_BLUE_SIZE) ? c.blue : 0) + (asked(GLX_ALPHA_SIZE) ? c.alpha : 0);
    };
    if (color_bits(a) != color_bits(b)) return color_bits(a) > color_bits(b);
    if (a.buffer_size() != b.buffer_size()) return a.buffer_size() < b.buffer_size();
    if (a.double_buffer != b.double_buffer) return !a.double_buffer;
    if (a.depth != b.depth) return a.depth > b.depth;
    if (a.stencil != b.stencil) return a.stencil < b.stencil;
    if (a.visual_type != b.visual_type) return a.visual_type == GLX_TRUE_COLOR;
    return a.id < b.id;
}

// The request as attribute -> value with every default filled in; false on an unknown one.
bool read_request(const int *attributes, std::map<int, int> &request) {
    for (const Criterion &c : kCriteria) request[c.attribute] = c.default_value;
    for (const int *p = attributes; p != nullptr && *p != None; p += 2) {
        if (criterion(p[0]) == nullptr) return false;
        request[p[0]] = p[1];
    }
    return true;
}

std::vector<const FBConfig *> sorted_matches(const std::vector<FBConfig> &configs, std::map<int, int> &request) {
    auto id = request.find(GLX_FBCONFIG_ID);
    if (id != request.end() && id->second != static_cast<int>(GLX_DONT_CARE)) {
        // "If GLX_FBCONFIG_ID is specified, all other attributes are ignored."
        request = {{GLX_FBCONFIG_ID, id->second}};
    }
    std::vector<const FBConfig *> out;
    for (const FBConfig &c : configs)
        if (matches(c, request)) out.push_back(&c);
    std::stable_sort(out.begin(), out.end(),
                     [&](const FBConfig *a, const FBConfig *b) { return better(*a, *b, request); });
    return out;
}

}  // namespace

std::vector<const FBConfig *> choose_fbconfigs(const std::vector<FBConfig> &configs, const int *attributes) {
    std::map<int, int> request;
    if (!read_request(attributes, request)) return {};
    return sorted_matches(configs, request);
}

const FBConfig *choose_visual_config(const std::vector<FBConfig> &configs, const int *attributes) {
    // GLX 1.2: GLX_RGBA, GLX_DOUBLEBUFFER and GLX_STEREO take no value; without
    // GLX_DOUBLEBUFFER only single-buffered visuals count, without GLX_RGBA only
    // color-index ones (which glremote has none of).
    std::map<int, int> request;
    read_request(nullptr, request);
    request[GLX_DOUBLEBUFFER] = False;
    bool rgba = false;
    for (const int *p = attributes; p != nullptr && *p != None; ++p) {
        switch (*p) {
        case GLX_RGBA: rgba = true; break;
        case GLX_DOUBLEBUFFER: request[GLX_DOUBLEBUFFER] = True; break;
        case GLX_STEREO: request[GLX_STEREO] = True; break;
        case GLX_USE_GL: break;
        default:
            if (criterion(*p) == nullptr) return nullptr;
            request[p[0]] = p[1];
            ++p;
        }
    }
    if (!rgba) return nullptr;
    const int depth_wanted = request[GLX_DEPTH_SIZE];
    std::vector<const FBConfig *> found = sorted_matches(configs, request);
    // "If GLX_DEPTH_SIZE is zero, visuals with no depth buffer are preferred."
    if (depth_wanted == 0)
        std::stable_partition(found.begin(), found.end(), [](const FBConfig *c) { return c->depth == 0; });
    return found.empty() ? nullptr : found.front();
}

}  // namespace glr
