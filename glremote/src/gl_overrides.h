// gl_overrides.h - the GL functions glremote answers itself, because framebuffer 0 of the
// application is a framebuffer object of glremote's (gl_default_framebuffer.cpp).
#pragma once

#include "glr_runtime.h"

namespace glr {

// glremote's own function of that name, or nullptr.
glr_proc gl_override(const char *name);

}  // namespace glr
