// glx_configs.cpp - visuals and FBConfigs: the synthetic table of displays.cpp, handed out.
#include <X11/Xlib.h>

#include <cstdlib>
#include <cstring>

#include "displays.h"
#include "glr_enums.h"
#include "glr_runtime.h"

using namespace glr;

namespace {

// An array of GLXFBConfig for the application to XFree (so allocated with malloc).
GLXFBConfig *config_array(const std::vector<const FBConfig *> &configs, int *nelements) {
    *nelements = static_cast<int>(configs.size());
    if (configs.empty()) return nullptr;
    auto *out = static_cast<GLXFBConfig *>(std::malloc(configs.size() * sizeof(GLXFBConfig)));
    for (std::size_t i = 0; i < configs.size(); ++i)
        out[i] = reinterpret_cast<GLXFBConfig>(const_cast<FBConfig *>(configs[i]));
    return out;
}

}  // namespace

GLR_IMPL XVisualInfo *glr_glXChooseVisual(Display *dpy, int screen, int *attribList) {
    std::lock_guard lock(registry_lock());
    if (screen < 0 || screen >= ScreenCount(dpy)) return nullptr;
    const FBConfig *config = choose_visual_config(screen_configs(dpy, screen), attribList);
    if (!config) return nullptr;
    display_record(dpy).visual_config[config->visual_id] = config;
    return visual_info(dpy, *config);
}

GLR_IMPL int glr_glXGetConfig(Display *dpy, XVisualInfo *visual, int attrib, int *value) {
    std::lock_guard lock(registry_lock());
    const FBConfig *config = visual ? visual_config(dpy, visual->visualid) : nullptr;
    if (attrib == GLX_USE_GL) {
        *value = config != nullptr;
        return Success;
    }
    if (!config) return GLX_BAD_VISUAL;
    if (attrib == GLX_RGBA) {
        *value = True;
        return Success;
    }
    return fbconfig_attribute(*config, attrib, value);
}

GLR_IMPL GLXFBConfig *glr_glXGetFBConfigs(Display *dpy, int screen, int *nelements) {
    std::lock_guard lock(registry_lock());
    *nelements = 0;
    if (screen < 0 || screen >= ScreenCount(dpy)) return nullptr;
    std::vector<const FBConfig *> all;
    for (const FBConfig &c : screen_configs(dpy, screen)) all.push_back(&c);
    return config_array(all, nelements);
}

GLR_IMPL GLXFBConfig *glr_glXChooseFBConfig(Display *dpy, int screen, const int *attrib_list, int *nelements) {
    std::lock_guard lock(registry_lock());
    *nelements = 0;
    if (screen < 0 || screen >= ScreenCount(dpy)) return nullptr;
    return config_array(choose_fbconfigs(screen_configs(dpy, screen), attrib_list), nelements);
}

GLR_IMPL int glr_glXGetFBConfigAttrib(Display *dpy, GLXFBConfig config, int attribute, int *value) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = find_config(dpy, config);
    return found ? fbconfig_attribute(*found, attribute, value) : GLX_BAD_ATTRIBUTE;
}

GLR_IMPL XVisualInfo *glr_glXGetVisualFromFBConfig(Display *dpy, GLXFBConfig config) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = find_config(dpy, config);
    if (!found) return nullptr;
    display_record(dpy).visual_config[found->visual_id] = found;
    return visual_info(dpy, *found);
}
