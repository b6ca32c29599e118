#include "gl_real.h"

#include <mutex>

#include "backend.h"
#include "log.h"

namespace glr {

const RealGL &gl() {
    static RealGL functions;
    static std::once_flag once;
    std::call_once(once, [] {
#define GLR_LOAD(ret, name, ...)                                                           \
    functions.name = reinterpret_cast<ret (*)(__VA_ARGS__)>(backend().proc_address("gl" #name)); \
    if (functions.name == nullptr) fatal("%s: the back end has no gl" #name, backend().description().c_str());
        GLR_REAL_GL_FUNCTIONS(GLR_LOAD)
#undef GLR_LOAD
    });
    return functions;
}

}  // namespace glr
