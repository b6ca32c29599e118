// glx_queries.cpp - what GLX says of itself: version, strings, the extension's codes, and
// the addresses of functions.
#include <algorithm>
#include <atomic>
#include <cstring>

#include "backend.h"
#include "displays.h"
#include "gl_overrides.h"
#include "glr_enums.h"
#include "gl_dlsym.h"
#include "glr_runtime.h"
#include "log.h"

using namespace glr;

namespace {

constexpr const char *kVendor = "glremote";
constexpr const char *kVersion = "1.4";
// Exactly the GLX extensions glremote implements (the glremote.glx test holds each one's
// commands against glx.xml).
constexpr const char *kExtensions =
    "GLX_ARB_create_context GLX_ARB_create_context_profile GLX_ARB_get_proc_address GLX_EXT_swap_control "
    "GLX_EXT_visual_info GLX_MESA_swap_control GLX_SGI_swap_control";

const char *glx_string(int name) {
    switch (name) {
    case GLX_VENDOR: return kVendor;
    case GLX_VERSION: return kVersion;
    case GLX_EXTENSIONS: return kExtensions;
    default: return nullptr;
    }
}

const glr_command *find_command(const char *name) {
    const glr_command *end = glr_commands + glr_command_count;
    const glr_command *it = std::lower_bound(
        glr_commands, end, name, [](const glr_command &c, const char *n) { return std::strcmp(c.name, n) < 0; });
    return it != end && std::strcmp(it->name, name) == 0 ? it : nullptr;
}

__GLXextFuncPtr proc_address(const GLubyte *procName) {
    const char *name = reinterpret_cast<const char *>(procName);
    if (name == nullptr) return nullptr;
    if (std::strncmp(name, "glX", 3) == 0) {
        const glr_command *command = find_command(name);
        return command && command->implementation ? command->entry : nullptr;
    }
    if (glr_proc own = gl_override(name)) return own;
    return reinterpret_cast<__GLXextFuncPtr>(backend().proc_address(name));
}

}  // namespace

// A program that loads GL itself and looks a GLX function (or one of glremote's GL ones) up
// on libGL's handle gets glremote's, as one linked against libGL does (common/gl_dlsym).
// With a back end outside libglvnd's dispatch (OSMesa), every GL function is the back end's.
extern "C" void *gl_dlsym_answer(const char *name, void *) {
    if (std::strncmp(name, "glX", 3) == 0) {
        const glr_command *command = find_command(name);
        return command ? reinterpret_cast<void *>(command->entry) : nullptr;
    }
    if (backend_needs_gl_entries() && std::strncmp(name, "gl", 2) == 0)
        return reinterpret_cast<void *>(proc_address(reinterpret_cast<const GLubyte *>(name)));
    return reinterpret_cast<void *>(gl_override(name));
}

// What libglremote_gl.so's entries call (gl_entries.h).
extern "C" GLR_EXPORT glr_proc glremote_gl_proc_address(const char *name) {
    return proc_address(reinterpret_cast<const GLubyte *>(name));
}

extern "C" void glr_unimplemented(unsigned index) {
    static std::atomic<bool> warned[1024];
    if (index < 1024 && !warned[index].exchange(true))
        warn("%s is not implemented; it returns 0", glr_commands[index].name);
}

GLR_IMPL Bool glr_glXQueryExtension(Display *dpy, int *errorb, int *event) {
    std::lock_guard lock(registry_lock());
    const DisplayRecord &record = display_record(dpy);
    if (errorb) *errorb = record.error_base;
    if (event) *event = record.event_base;
    return True;
}

GLR_IMPL Bool glr_glXQueryVersion(Display *, int *maj, int *min) {
    if (maj) *maj = 1;
    if (min) *min = 4;
    return True;
}

GLR_IMPL const char *glr_glXGetClientString(Display *, int name) { return glx_string(name); }

GLR_IMPL const char *glr_glXQueryServerString(Display *, int, int name) { return glx_string(name); }

// Never NULL, even for a screen out of range: programs pass it to strstr.
GLR_IMPL const char *glr_glXQueryExtensionsString(Display *, int) { return kExtensions; }

GLR_IMPL __GLXextFuncPtr glr_glXGetProcAddress(const GLubyte *procName) { return proc_address(procName); }

GLR_IMPL __GLXextFuncPtr glr_glXGetProcAddressARB(const GLubyte *procName) { return proc_address(procName); }
