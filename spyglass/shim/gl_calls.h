// gl_calls.h - the real GL and platform functions the shim's own queries call (never the
// wrappers, so nothing of it is traced), looked up once, and what every asking shares.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "spy_internal.h"

namespace spy {

// A real function by its registry name (null: not in the registry).
template <typename Fn>
Fn real(const char *name) {
  const int index = find_command(name);
  return index < 0 ? nullptr : reinterpret_cast<Fn>(SPY_REAL(index));
}

// A platform's function, or null where no loaded library provides it (the program may use
// another platform).
template <typename Fn>
Fn provided(const char *name) {
  const int index = find_command(name);
  void *function = index < 0 ? nullptr : SPY_REAL(index);
  return function && !is_missing_function(function) ? reinterpret_cast<Fn>(function) : nullptr;
}

#define SPY_GL(ret, name, ...) ret (*name)(__VA_ARGS__) = real<ret (*)(__VA_ARGS__)>("gl" #name)
struct RealGl {
  SPY_GL(unsigned, GetError);
  SPY_GL(void, GetBooleanv, unsigned, unsigned char *);
  SPY_GL(void, GetIntegerv, unsigned, int *);
  SPY_GL(void, GetInteger64v, unsigned, int64_t *);
  SPY_GL(void, GetFloatv, unsigned, float *);
  SPY_GL(void, GetBooleani_v, unsigned, unsigned, unsigned char *);
  SPY_GL(void, GetIntegeri_v, unsigned, unsigned, int *);
  SPY_GL(void, GetInteger64i_v, unsigned, unsigned, int64_t *);
  SPY_GL(void, GetFloati_v, unsigned, unsigned, float *);
  SPY_GL(const char *, GetString, unsigned);
  SPY_GL(unsigned char, IsEnabled, unsigned);
  SPY_GL(void, Enable, unsigned);
  SPY_GL(void, Disable, unsigned);
  SPY_GL(void, ReadPixels, int, int, int, int, unsigned, unsigned, void *);
  SPY_GL(void, ReadBuffer, unsigned);
  SPY_GL(void, PixelStorei, unsigned, int);
  SPY_GL(void, BindBuffer, unsigned, unsigned);
  SPY_GL(void, BindFramebuffer, unsigned, unsigned);
  SPY_GL(void, BindRenderbuffer, unsigned, unsigned);
  SPY_GL(void, BindTexture, unsigned, unsigned);
  SPY_GL(void, ActiveTexture, unsigned);
  SPY_GL(void, GetFramebufferAttachmentParameteriv, unsigned, unsigned, unsigned, int *);
  SPY_GL(void, GetRenderbufferParameteriv, unsigned, unsigned, int *);
  SPY_GL(void, GetTexLevelParameteriv, unsigned, int, unsigned, int *);
  SPY_GL(void, GetTexImage, unsigned, int, unsigned, unsigned, void *);
  SPY_GL(void, GetProgramiv, unsigned, unsigned, int *);
  SPY_GL(void, GetProgramInfoLog, unsigned, int, int *, char *);
  SPY_GL(void, GetAttachedShaders, unsigned, int, int *, unsigned *);
  SPY_GL(void, GetShaderiv, unsigned, unsigned, int *);
  SPY_GL(void, GetShaderSource, unsigned, int, int *, char *);
  SPY_GL(void, GetActiveUniform, unsigned, unsigned, int, int *, int *, unsigned *, char *);
  SPY_GL(int, GetUniformLocation, unsigned, const char *);
  SPY_GL(void, GetUniformfv, unsigned, int, float *);
  SPY_GL(void, GetUniformiv, unsigned, int, int *);
  SPY_GL(void, GetUniformuiv, unsigned, int, unsigned *);
  SPY_GL(void, GetUniformdv, unsigned, int, double *);
  SPY_GL(void, GetBufferParameteriv, unsigned, unsigned, int *);
  SPY_GL(void, GetBufferSubData, unsigned, intptr_t, intptr_t, void *);
  SPY_GL(void, GetActiveUniformBlockiv, unsigned, unsigned, unsigned, int *);
  SPY_GL(void, GetActiveUniformBlockName, unsigned, unsigned, int, int *, char *);
  SPY_GL(void, GetActiveUniformsiv, unsigned, int, const unsigned *, unsigned, int *);
  SPY_GL(void, GetActiveUniformName, unsigned, unsigned, int, int *, char *);
  SPY_GL(void, GetVertexAttribiv, unsigned, unsigned, int *);
  SPY_GL(void, GetVertexAttribPointerv, unsigned, unsigned, void **);
  SPY_GL(unsigned char, IsTexture, unsigned);
  SPY_GL(unsigned char, IsBuffer, unsigned);
};
#undef SPY_GL
const RealGl &real_gl();

const char *error_name(unsigned error);  // GL_INVALID_ENUM, ...
int get_int(unsigned pname);              // glGetIntegerv of one value
std::string enum_text(unsigned value);    // its GL enum's name, else the number
// JSON has no NaN or infinity: such values as the strings "NaN", "Infinity", "-Infinity".
nlohmann::ordered_json json_number(double v);

// While it lives, the context's debug output is off (if it was on), so the errors of the
// shim's queries never reach the program's debug callback. The program's own errors must
// have been held for it first (hold_program_errors).
class QuietQueries {
 public:
  QuietQueries();
  ~QuietQueries();
  bool debug_output() const { return debug_output_; }  // the program's setting, while it is off
  QuietQueries(const QuietQueries &) = delete;
  QuietQueries &operator=(const QuietQueries &) = delete;

 private:
  bool debug_output_;
};

}  // namespace spy
