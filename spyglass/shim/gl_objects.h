// gl_objects.h - what GL cannot list, kept from the program's own calls under --ui: the
// textures and buffers of each share group (made, bound, deleted) and which share group the
// calling thread's current context belongs to.
#pragma once

#include <cstdint>
#include <vector>

#include "spy_runtime.h"

namespace spy {

// Whether the command is one it keeps track of (the debugger gives it SPY_S_UI under --ui).
bool objects_watch(unsigned command);
bool makes_current(unsigned command);  // glXMakeCurrent, eglMakeCurrent, ... and their aliases
// After such a call returned: names made or deleted, a texture's target, a context made
// (sharing with another or not), made current or destroyed.
void objects_after_call(unsigned command, const spy_arg *args, const spy_arg *result);

struct TrackedTexture {
  unsigned name;
  unsigned target;  // 0: not bound yet (glGenTextures), so it has no storage either
};
// Of the calling thread's current context's share group, by name.
std::vector<TrackedTexture> current_textures();
std::vector<unsigned> current_buffers();
unsigned texture_target(unsigned name);  // 0: unknown or never bound

// What the calling thread last made current, and its default framebuffer's read surface,
// from the call itself: asking EGL later would reset the program's eglGetError.
struct CurrentSurface {
  enum class Platform { none, egl, glx, osmesa } platform = Platform::none;
  uint64_t display = 0, drawable = 0;  // GLX: asked for its size when needed (a window resizes)
  int width = 0, height = 0;           // EGL (asked right after eglMakeCurrent) and OSMesa
};
CurrentSurface current_surface();

}  // namespace spy
