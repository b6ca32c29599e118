// glx_errors.h - GLX errors reach the program as on a real GLX server, though the display
// server has no GLX: glremote's error base (displays.cpp) plus the GLX code, in an
// XErrorEvent delivered to the program's handler through Xlib.
#pragma once

#include "xlib_internal.h"  // before glxproto.h, which needs Xmd's types

#include <GL/glxproto.h>  // the GLX error codes (GLXBadDrawable, ...) and request numbers

namespace glr {

// A GLX error (GLXBadDrawable, GLXBadProfileARB, ...) of request `minor_opcode` (X_GLX...).
void raise_glx_error(Display *display, int glx_error, XID resource, int minor_opcode);

// A core X error (BadMatch, BadValue, ...) of a GLX request.
void raise_x_error(Display *display, int x_error, XID resource, int minor_opcode);

}  // namespace glr
