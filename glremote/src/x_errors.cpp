#include "x_errors.h"

#include <mutex>

namespace glr {
namespace {

std::mutex trap_lock;
int trapped_errors = 0;

int count_error(Display *, XErrorEvent *) {
    ++trapped_errors;
    return 0;
}

}  // namespace

XErrorTrap::XErrorTrap(Display *display) : display_(display) {
    trap_lock.lock();
    XSync(display_, False);  // errors of earlier requests stay the application's
    trapped_errors = 0;
    previous_ = XSetErrorHandler(count_error);
}

XErrorTrap::~XErrorTrap() {
    XSync(display_, False);
    XSetErrorHandler(previous_);
    trap_lock.unlock();
}

bool XErrorTrap::failed() {
    XSync(display_, False);
    return trapped_errors > 0;
}

}  // namespace glr
