// backend_library.h - a back end's library (libGL.so.1, libOSMesa.so.8), opened at run time
// and searched through glibc's dlsym, so that neither glremote's own entries nor a tracer's
// answer for it. Never closed: the back end lives as long as the process.
#pragma once

#include <dlfcn.h>

#include <string>
#include <type_traits>

#include "gl_dlsym.h"

namespace glr {

class BackendLibrary {
  public:
    // `what` names the back end in errors ("GLX", "OSMesa"); `package` is the Debian package.
    BackendLibrary(const char *what, const char *soname, const char *package)
        : what_(what), soname_(soname), package_(package) {}

    bool open(std::string &error) {
        handle_ = dlopen(soname_, RTLD_NOW | RTLD_LOCAL);
        if (!handle_)
            error = std::string(what_) + ": cannot load " + soname_ + " (package " + package_ + "): " + dlerror();
        return handle_ != nullptr;
    }

    // Sets `slot` to the library's function `name`; false and `error` set where it has none.
    template <typename Function>
    bool find(Function &slot, const char *name, std::string &error) const {
        slot = reinterpret_cast<std::remove_reference_t<Function>>(gl_dlsym::glibc_dlsym()(handle_, name));
        if (!slot) error = std::string(what_) + ": " + soname_ + " has no " + name;
        return slot != nullptr;
    }

  private:
    const char *what_, *soname_, *package_;
    void *handle_ = nullptr;
};

}  // namespace glr
