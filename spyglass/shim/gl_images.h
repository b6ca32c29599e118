// gl_images.h - images the debugger shows, read from the program's current context on its
// own thread: the draw framebuffer's colour, depth and stencil buffers (the default one or an
// object's attachments) and any level, layer or face of a texture. Each comes as RGBA8 rows,
// the bottom one first, as GL reads them; depth and stencil as grey. Every binding and pack
// state it changes on the way is put back, and its errors are its own (the caller holds the
// program's first, hold_program_errors).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace spy {

struct Image {
  int width = 0, height = 0;
  std::string pixels;          // width * height * 4 bytes
  nlohmann::ordered_json info;  // what it is: its source, size, format; "error" when there is none
};

enum class Buffer { colour, depth, stencil };
// The draw framebuffer's buffer: for an object, colour attachment `index`; for the default
// one, the colour buffer GL_READ_BUFFER names.
Image read_framebuffer(Buffer which, int index = 0);

// A texture's level; `layer` is the layer of an array or 3D texture, or a cube map's face (0-5).
Image read_texture(unsigned name, int level, int layer);

}  // namespace spy
