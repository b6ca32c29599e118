// glx_contexts.cpp - GLX contexts on the back end, and making them current on drawables.
#include <memory>
#include <vector>

#include "contexts.h"
#include "displays.h"
#include "gl_real.h"
#include "glx_errors.h"
#include "glr_enums.h"
#include "glr_runtime.h"
#include "log.h"

namespace glr {
namespace {

std::vector<std::unique_ptr<Context>> &contexts() {
    static auto *list = new std::vector<std::unique_ptr<Context>>;
    return *list;
}

// Frees a context that is current nowhere. Its framebuffer objects die with it in the back
// end; deleting them through GL would need it current, and another context may be.
void free_context(Context *context) {
    for (auto &[id, framebuffer] : context->framebuffers) framebuffer->abandon();
    auto &list = contexts();
    for (auto it = list.begin(); it != list.end(); ++it) {
        if (it->get() == context) {
            list.erase(it);
            return;
        }
    }
}

// `request_code`: the GLX request whose errors this call raises.
GLXContext create_context(Display *display, const FBConfig *config, GLXContext share_handle,
                          const ContextRequest &request, int request_code) {
    std::lock_guard lock(registry_lock());
    Context *share = share_handle ? find_context(share_handle) : nullptr;
    if (share_handle && !share) {
        raise_glx_error(display, GLXBadContext, 0, request_code);
        return nullptr;
    }
    std::string error;
    auto context = std::make_unique<Context>();
    context->backend = backend().create_context(request, share ? share->backend.get() : nullptr, error);
    if (!context->backend) {
        // As Mesa's GLX answers a version or profile its driver lacks (programs try several).
        raise_glx_error(display, GLXBadFBConfig, 0, request_code);
        return nullptr;
    }
    context->display = display;
    context->config = *config;
    context->request = request;
    context->group = share ? share->group : std::make_shared<ShareGroup>();
    contexts().push_back(std::move(context));
    return reinterpret_cast<GLXContext>(contexts().back().get());
}

// The drawable `id` names and its size now; `record` nullptr where it names none (or one gone).
struct SizedDrawable {
    DrawableRecord *record = nullptr;
    int width = 0, height = 0;
};

SizedDrawable sized_drawable(Context &context, Display *display, XID id) {
    SizedDrawable drawable;
    drawable.record = find_drawable(display, id);
    if (!drawable.record) drawable.record = window_drawable(display, id, context.config);
    if (drawable.record && !drawable.record->size(drawable.width, drawable.height)) drawable.record = nullptr;
    return drawable;
}

// The framebuffer of `id` in `context`, made or resized to the drawable's size.
Framebuffer *framebuffer_for(Context &context, XID id, const SizedDrawable &drawable) {
    auto &slot = context.framebuffers[id];
    if (!slot)
        slot = std::make_unique<Framebuffer>(drawable.record->config, drawable.width, drawable.height,
                                             context.group.get());
    slot->resize(drawable.width, drawable.height);
    return slot.get();
}

// Deletes the current context's framebuffers of drawables the program destroyed.
void drop_forgotten_framebuffers_of(Context &context) {
    Current &now = current();
    for (auto it = context.framebuffers.begin(); it != context.framebuffers.end();) {
        const bool in_use = it->second.get() == now.draw_framebuffer || it->second.get() == now.read_framebuffer;
        if (!in_use && !find_drawable(context.display, it->first)) it = context.framebuffers.erase(it);
        else ++it;
    }
}

void release_current() {
    Current &now = current();
    if (!now.context) return;
    show_front_buffer();  // a release flushes
    backend().make_current(nullptr);
    now.context->current_on = 0;
    if (now.context->destroyed) free_context(now.context);
    now = Current{};
}

Bool make_current(Display *display, GLXDrawable draw, GLXDrawable read, GLXContext handle) {
    std::lock_guard lock(registry_lock());
    Current &now = current();
    if (handle == nullptr) {
        release_current();
        return True;
    }
    Context *context = find_context(handle);
    const int request = draw == read ? X_GLXMakeCurrent : X_GLXMakeContextCurrent;
    if (!context) {
        raise_glx_error(display, GLXBadContext, 0, request);
        return False;
    }
    if ((draw == None) != (read == None)) {
        raise_x_error(display, BadMatch, draw ? draw : read, request);
        return False;
    }
    if (context->current_on && now.context != context) {  // current in another thread
        raise_x_error(display, BadAccess, 0, request);
        return False;
    }
    // Looked up (one size query each) before anything changes: a failed call leaves the
    // current context current.
    const SizedDrawable draw_drawable = draw ? sized_drawable(*context, display, draw) : SizedDrawable{};
    const SizedDrawable read_drawable =
        read == draw ? draw_drawable : read ? sized_drawable(*context, display, read) : SizedDrawable{};
    if ((draw && !draw_drawable.record) || (read && !read_drawable.record)) {
        raise_glx_error(display, GLXBadDrawable, draw && !draw_drawable.record ? draw : read, request);
        return False;
    }
    if (now.context != context) {
        release_current();
        if (!backend().make_current(context->backend.get())) return False;
        context->current_on = 1;
    } else if (now.draw != draw) {
        show_front_buffer();  // the drawable it leaves
    }
    now.context = context;
    now.display = display;
    now.draw = draw;
    now.read = read;
    now.draw_framebuffer = draw ? framebuffer_for(*context, draw, draw_drawable) : nullptr;
    now.read_framebuffer = read ? framebuffer_for(*context, read, read_drawable) : nullptr;
    drop_forgotten_framebuffers_of(*context);
    if (context->app_draw_binding == 0)
        gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, now.draw_framebuffer ? now.draw_framebuffer->name() : 0);
    if (context->app_read_binding == 0)
        gl().BindFramebuffer(GL_READ_FRAMEBUFFER, now.read_framebuffer ? now.read_framebuffer->name() : 0);
    if (!context->ever_current && now.draw_framebuffer) {
        // GLX: a context's viewport and scissor start as its first drawable's size.
        context->ever_current = true;
        gl().Viewport(0, 0, now.draw_framebuffer->width(), now.draw_framebuffer->height());
        gl().Scissor(0, 0, now.draw_framebuffer->width(), now.draw_framebuffer->height());
    }
    return True;
}

}  // namespace

void drop_forgotten_framebuffers() {
    if (Context *context = current().context) drop_forgotten_framebuffers_of(*context);
}

Current &current() {
    thread_local Current state;
    return state;
}

bool group_has_framebuffer(const ShareGroup *group, const std::function<bool(const Framebuffer &)> &test) {
    for (const auto &context : contexts()) {
        if (context->group.get() != group) continue;
        for (const auto &[id, framebuffer] : context->framebuffers)
            if (test(*framebuffer)) return true;
    }
    return false;
}

Context *find_context(GLXContext handle) {
    for (const auto &context : contexts())
        if (reinterpret_cast<GLXContext>(context.get()) == handle && !context->destroyed) return context.get();
    return nullptr;
}

}  // namespace glr

using namespace glr;

GLR_IMPL GLXContext glr_glXCreateContext(Display *dpy, XVisualInfo *vis, GLXContext shareList, Bool) {
    std::lock_guard lock(registry_lock());
    const FBConfig *config = vis ? visual_config(dpy, vis->visualid) : nullptr;
    if (!config) {
        raise_x_error(dpy, BadValue, vis ? vis->visualid : 0, X_GLXCreateContext);
        return nullptr;
    }
    return create_context(dpy, config, shareList, ContextRequest{}, X_GLXCreateContext);
}

GLR_IMPL GLXContext glr_glXCreateNewContext(Display *dpy, GLXFBConfig config, int render_type, GLXContext share_list,
                                            Bool) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = find_config(dpy, config);
    if (!found) {
        raise_glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreateNewContext);
        return nullptr;
    }
    if (render_type != GLX_RGBA_TYPE) {
        raise_x_error(dpy, BadValue, static_cast<XID>(render_type), X_GLXCreateNewContext);
        return nullptr;
    }
    return create_context(dpy, found, share_list, ContextRequest{}, X_GLXCreateNewContext);
}

GLR_IMPL GLXContext glr_glXCreateContextAttribsARB(Display *dpy, GLXFBConfig config, GLXContext share_context, Bool,
                                                   const int *attrib_list) {
    std::lock_guard lock(registry_lock());
    const FBConfig *found = find_config(dpy, config);
    if (!found) {
        raise_glx_error(dpy, GLXBadFBConfig, 0, X_GLXCreateContextAttribsARB);
        return nullptr;
    }
    auto bad_value = [dpy](int value) {
        raise_x_error(dpy, BadValue, static_cast<XID>(value), X_GLXCreateContextAttribsARB);
        return nullptr;
    };
    ContextRequest request;
    for (const int *p = attrib_list; p != nullptr && *p != None; p += 2) {
        switch (p[0]) {
        case GLX_CONTEXT_MAJOR_VERSION_ARB: request.major = p[1]; break;
        case GLX_CONTEXT_MINOR_VERSION_ARB: request.minor = p[1]; break;
        case GLX_CONTEXT_FLAGS_ARB:
            request.debug = p[1] & GLX_CONTEXT_DEBUG_BIT_ARB;
            request.forward_compatible = p[1] & GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB;
            break;
        case GLX_CONTEXT_PROFILE_MASK_ARB:
            if (p[1] == GLX_CONTEXT_CORE_PROFILE_BIT_ARB) request.profile = CONTEXT_PROFILE_CORE;
            else if (p[1] == GLX_CONTEXT_COMPATIBILITY_PROFILE_BIT_ARB)
                request.profile = CONTEXT_PROFILE_COMPAT;
            else {
                raise_glx_error(dpy, GLXBadProfileARB, 0, X_GLXCreateContextAttribsARB);
                return nullptr;
            }
            break;
        case GLX_RENDER_TYPE:
            if (p[1] != GLX_RGBA_TYPE) return bad_value(p[1]);
            break;
        default: return bad_value(p[0]);
        }
    }
    // GLX_ARB_create_context: a version below 3.2 has no profile; the default is 1.0.
    if (request.major > 0 && request.major * 10 + request.minor < 32 &&
        request.profile != CONTEXT_PROFILE_ANY)
        request.profile = CONTEXT_PROFILE_ANY;
    return create_context(dpy, found, share_context, request, X_GLXCreateContextAttribsARB);
}

GLR_IMPL void glr_glXDestroyContext(Display *, GLXContext ctx) {
    std::lock_guard lock(registry_lock());
    Context *context = find_context(ctx);
    if (!context) return;
    if (context->current_on) context->destroyed = true;  // freed once released
    else free_context(context);
}

GLR_IMPL Bool glr_glXMakeCurrent(Display *dpy, GLXDrawable drawable, GLXContext ctx) {
    return make_current(dpy, drawable, drawable, ctx);
}

GLR_IMPL Bool glr_glXMakeContextCurrent(Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx) {
    return make_current(dpy, draw, read, ctx);
}

GLR_IMPL GLXContext glr_glXGetCurrentContext(void) { return reinterpret_cast<GLXContext>(current().context); }
GLR_IMPL GLXDrawable glr_glXGetCurrentDrawable(void) { return current().draw; }
GLR_IMPL GLXDrawable glr_glXGetCurrentReadDrawable(void) { return current().read; }
GLR_IMPL Display *glr_glXGetCurrentDisplay(void) { return current().display; }

GLR_IMPL Bool glr_glXIsDirect(Display *, GLXContext ctx) {
    std::lock_guard lock(registry_lock());
    return find_context(ctx) != nullptr;
}

GLR_IMPL int glr_glXQueryContext(Display *, GLXContext ctx, int attribute, int *value) {
    std::lock_guard lock(registry_lock());
    Context *context = find_context(ctx);
    if (!context) return GLX_BAD_CONTEXT;
    switch (attribute) {
    case GLX_FBCONFIG_ID: *value = context->config.id; return Success;
    case GLX_RENDER_TYPE: *value = GLX_RGBA_TYPE; return Success;
    case GLX_SCREEN: *value = context->config.screen; return Success;
    default: return GLX_BAD_ATTRIBUTE;
    }
}
