// contexts.h - GLX contexts and drawables as glremote keeps them, and what is current on
// each thread.
#pragma once

#include <functional>
#include <map>
#include <memory>

#include "backend.h"
#include "fbconfigs.h"
#include "framebuffers.h"
#include "glr_types.h"
#include "drawables.h"
#include "frame_pipeline.h"

namespace glr {

struct Context {
    std::unique_ptr<BackendContext> backend;
    ContextRequest request;
    std::shared_ptr<ShareGroup> group;  // with glremote's helper context, made at the first frame
    Display *display = nullptr;
    FBConfig config;  // a copy: the display's table goes when the program closes the display
    // The drawables this context has been current on, as its framebuffer objects.
    std::map<XID, std::unique_ptr<Framebuffer>> framebuffers;
    // The application's framebuffer bindings; 0 is the drawable's (glremote's object).
    GLuint app_draw_binding = 0, app_read_binding = 0;
    bool ever_current = false;
    bool destroyed = false;  // glXDestroyContext while current: freed when released
    int current_on = 0;      // threads it is current on (0 or 1)
};

// What is current on the calling thread.
struct Current {
    Context *context = nullptr;
    Display *display = nullptr;
    XID draw = 0, read = 0;
    Framebuffer *draw_framebuffer = nullptr, *read_framebuffer = nullptr;
};
Current &current();

// The context behind a GLXContext handle, or nullptr if it is none of glremote's.
Context *find_context(GLXContext handle);

// Whether a framebuffer of any context in `group` passes `test` (its objects are shared in
// the group). With the registry lock held.
bool group_has_framebuffer(const ShareGroup *group, const std::function<bool(const Framebuffer &)> &test);

// Shows the current drawable's front buffer in its window if the program draws into it (a
// single-buffered drawable, or GL_FRONT as the draw buffer): at glFlush, glFinish,
// glXWaitGL and when the context is released.
void show_front_buffer();

// glFinish and glXWaitGL: returns once the current drawable's frames are on the X server.
void finish_frames();

// Deletes the current context's framebuffers of drawables that are gone (other contexts do
// it when next made current).
void drop_forgotten_framebuffers();

// Resizes the current drawables' framebuffers to their windows' sizes now.
void follow_window_size();

}  // namespace glr
