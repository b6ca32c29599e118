#include "glx_errors.h"

#include "displays.h"

namespace glr {
namespace {

void raise(Display *display, int code, XID resource, int minor_opcode) {
    int major_opcode = 0;
    {
        std::lock_guard lock(registry_lock());
        major_opcode = display_record(display).major_opcode;
    }
    xError error{};
    error.type = X_Error;
    error.errorCode = static_cast<CARD8>(code);
    error.resourceID = static_cast<CARD32>(resource);
    error.minorCode = static_cast<CARD16>(minor_opcode);
    error.majorCode = static_cast<CARD8>(major_opcode);
    LockDisplay(display);
    error.sequenceNumber = static_cast<CARD16>(display->request);
    _XError(display, &error);  // the program's handler, as for an error from the server
    UnlockDisplay(display);
}

}  // namespace

void raise_glx_error(Display *display, int glx_error, XID resource, int minor_opcode) {
    int base = 0;
    {
        std::lock_guard lock(registry_lock());
        base = display_record(display).error_base;
    }
    raise(display, base + glx_error, resource, minor_opcode);
}

void raise_x_error(Display *display, int x_error, XID resource, int minor_opcode) {
    raise(display, x_error, resource, minor_opcode);
}

}  // namespace glr
