// x_errors.h - X errors of glremote's own requests, kept from the application's handler.
#pragma once

#include "glr_types.h"

namespace glr {

// While alive, X errors on `display` are caught instead of reaching the application's
// handler; failed() syncs and says whether one came. One at a time in the process.
class XErrorTrap {
  public:
    explicit XErrorTrap(Display *display);
    ~XErrorTrap();
    XErrorTrap(const XErrorTrap &) = delete;
    XErrorTrap &operator=(const XErrorTrap &) = delete;
    bool failed();

  private:
    Display *display_;
    int (*previous_)(Display *, XErrorEvent *);
};

}  // namespace glr
