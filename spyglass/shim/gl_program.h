// gl_program.h - the objects a stop shows besides the state table, asked of the program's
// current context on its own thread: the current program (its shaders' sources, its
// uniforms' values), what is bound on each texture unit, and a buffer's contents. Each puts
// back what it changes (the active texture unit, a copy-read binding) and keeps its errors
// to itself (the caller holds the program's first, hold_program_errors).
#pragma once

#include <nlohmann/json.hpp>

namespace spy {

// {"name", "link_status", "info_log", "shaders": [{name, type, source}], "uniforms":
// [{name, type, size, location, value}]}, or {"name": 0} without one.
nlohmann::ordered_json ask_program();

// [{"unit": i, "GL_TEXTURE_2D": name, ..., "sampler": name}] for each unit something is bound on.
nlohmann::ordered_json ask_texture_units();

// The first bytes of a buffer as numbers: in the type a vertex attribute of the bound vertex
// array reads it with (its size, type, stride and offset), else as floats, said so.
nlohmann::ordered_json read_buffer(unsigned name);

}  // namespace spy
