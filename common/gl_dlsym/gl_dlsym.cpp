#include "gl_dlsym.h"

#include <dlfcn.h>
#include <link.h>

#include <cstring>

#if !defined(__x86_64__)
#error "the dlsym trampoline is written for x86-64"
#endif

// glibc's dlsym; the trampoline below jumps through it.
extern "C" __attribute__((visibility("hidden"))) gl_dlsym::dlsym_fn gl_dlsym_glibc;
gl_dlsym::dlsym_fn gl_dlsym_glibc;

namespace gl_dlsym {

dlsym_fn glibc_dlsym() {
    if (!gl_dlsym_glibc) {
        // The next object after ours that defines dlsym: glibc. GLIBC_2.2.5 is the version
        // every x86-64 glibc has (2.34 moved it into libc.so.6).
        void *found = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.2.5");
        if (!found) found = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.34");
        __atomic_store_n(&gl_dlsym_glibc, reinterpret_cast<dlsym_fn>(found), __ATOMIC_RELEASE);
    }
    return gl_dlsym_glibc;
}

}  // namespace gl_dlsym

namespace {

// The libraries a program loads GL from, by the name before ".so".
bool is_gl_library(void *handle) {
    static const char *const names[] = {"libGL", "libOpenGL", "libGLX", "libEGL", "libOSMesa", "libGLESv2",
                                        "libGLESv1_CM"};
    struct link_map *map = nullptr;
    if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || !map || !map->l_name) return false;
    const char *base = std::strrchr(map->l_name, '/');
    base = base ? base + 1 : map->l_name;
    const char *so = std::strstr(base, ".so");
    if (!so) return false;
    for (const char *name : names)
        if (std::strlen(name) == static_cast<size_t>(so - base) && std::strncmp(base, name, so - base) == 0)
            return true;
    return false;
}

// Whether the object that linked this made the call (its own lookups are glibc's).
bool from_ourselves(const void *caller) {
    static const void *self = [] {
        Dl_info info;
        return dladdr(reinterpret_cast<void *>(&is_gl_library), &info) ? info.dli_fbase : nullptr;
    }();
    Dl_info info;
    return dladdr(caller, &info) && info.dli_fbase == self;
}

}  // namespace

// What dlsym(handle, name) answers, or null: then glibc's dlsym answers, as if we were not there.
extern "C" __attribute__((visibility("hidden"))) void *gl_dlsym_override(void *handle, const char *name,
                                                                         const void *caller) {
    gl_dlsym::dlsym_fn real = gl_dlsym::glibc_dlsym();
    if (!real || handle == RTLD_DEFAULT || handle == RTLD_NEXT || !name || from_ourselves(caller) ||
        !is_gl_library(handle))
        return nullptr;
    return gl_dlsym_answer(name, real(handle, name));
}

// dlsym(handle, name): ask the override with the caller's return address; when it answers
// null, jump to glibc's with the arguments and the return address as they came.
__asm__(R"(
    .text
    .globl dlsym
    .type dlsym, @function
dlsym:
    push %rdi
    push %rsi
    mov 16(%rsp), %rdx
    sub $8, %rsp
    call gl_dlsym_override
    add $8, %rsp
    pop %rsi
    pop %rdi
    test %rax, %rax
    jz 1f
    ret
1:  jmp *gl_dlsym_glibc(%rip)
    .size dlsym, .-dlsym
)");
