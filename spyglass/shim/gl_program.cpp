// The program view, the texture units and buffer contents of a stop (gl_program.h).
#include "gl_program.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "gl_calls.h"

namespace spy {
namespace {

using json = nlohmann::ordered_json;

constexpr unsigned kCurrentProgram = 0x8B8D, kLinkStatus = 0x8B82, kInfoLogLength = 0x8B84,
                   kAttachedShaders = 0x8B85, kActiveUniforms = 0x8B86, kActiveUniformMaxLength = 0x8B87,
                   kShaderType = 0x8B4F, kShaderSourceLength = 0x8B88, kActiveTexture = 0x84E0,
                   kTexture0 = 0x84C0, kMaxCombinedUnits = 0x8B4D, kSamplerBinding = 0x8919,
                   kCopyReadBuffer = 0x8F36, kCopyReadBufferBinding = 0x8F36, kBufferSize = 0x8764,
                   kMaxVertexAttribs = 0x8869, kAttribEnabled = 0x8622, kAttribSize = 0x8623,
                   kAttribStride = 0x8624, kAttribType = 0x8625, kAttribNormalized = 0x886A,
                   kAttribBufferBinding = 0x889F, kAttribPointer = 0x8645;
constexpr unsigned kUniformBufferBinding = 0x8A28, kUniformBufferStart = 0x8A29,
                   kMaxUniformBufferBindings = 0x8A2F, kActiveUniformBlocks = 0x8A36, kUniformType = 0x8A37,
                   kUniformSize = 0x8A38, kUniformOffset = 0x8A3B, kUniformArrayStride = 0x8A3C,
                   kUniformMatrixStride = 0x8A3D, kUniformIsRowMajor = 0x8A3E, kUniformBlockBinding = 0x8A3F,
                   kUniformBlockActiveUniforms = 0x8A42, kUniformBlockActiveUniformIndices = 0x8A43;
constexpr int kMaxUnits = 32, kMaxAttribs = 32, kMaxUniformFloats = 16, kMaxBindings = 96, kMaxMembers = 256,
              kMaxArrayShown = 64;
constexpr size_t kMaxBufferBytes = 64 * 1024, kMaxShaderSource = 1 << 20;

// The texture bindings a unit may hold (GL_TEXTURE_BINDING_*).
constexpr unsigned kUnitBindings[] = {0x8068, 0x8069, 0x806A, 0x8514, 0x84F6, 0x8C1C,
                                      0x8C1D, 0x900A, 0x9104, 0x9105, 0x8C2C};

// How a uniform of `type` is read back: its values' count and kind (f, i, u, d), and for a
// matrix its columns (matCxR: C columns of R values, each column matrix_stride apart in a block).
struct UniformShape {
  int count;
  char kind;
  int columns = 1;
};
UniformShape shape_of(unsigned type) {
  switch (type) {
  case 0x1406: return {1, 'f'};                                  // GL_FLOAT
  case 0x8B50: return {2, 'f'}; case 0x8B51: return {3, 'f'}; case 0x8B52: return {4, 'f'};
  case 0x8B5A: return {4, 'f', 2}; case 0x8B5B: return {9, 'f', 3}; case 0x8B5C: return {16, 'f', 4};  // mat2-4
  case 0x8B65: return {6, 'f', 2}; case 0x8B66: return {8, 'f', 2};   // mat2x3, mat2x4
  case 0x8B67: return {6, 'f', 3}; case 0x8B68: return {12, 'f', 3};  // mat3x2, mat3x4
  case 0x8B69: return {8, 'f', 4}; case 0x8B6A: return {12, 'f', 4};  // mat4x2, mat4x3
  case 0x140A: return {1, 'd'};                                  // GL_DOUBLE
  case 0x8FFC: return {2, 'd'}; case 0x8FFD: return {3, 'd'}; case 0x8FFE: return {4, 'd'};  // dvec
  case 0x1405: return {1, 'u'};                                  // GL_UNSIGNED_INT
  case 0x8DC6: return {2, 'u'}; case 0x8DC7: return {3, 'u'}; case 0x8DC8: return {4, 'u'};
  case 0x8B53: return {2, 'i'}; case 0x8B54: return {3, 'i'}; case 0x8B55: return {4, 'i'};  // ivec
  case 0x8B57: return {2, 'i'}; case 0x8B58: return {3, 'i'}; case 0x8B59: return {4, 'i'};  // bvec
  default: return {1, 'i'};  // int, bool, samplers and images (their unit)
  }
}

json uniform_value(unsigned program, int location, unsigned type) {
  const RealGl &gl = real_gl();
  const UniformShape shape = shape_of(type);
  json values = json::array();
  if (shape.kind == 'f') {
    float v[kMaxUniformFloats] = {};
    gl.GetUniformfv(program, location, v);
    for (int i = 0; i < shape.count; ++i) values.push_back(json_number(v[i]));
  } else if (shape.kind == 'd' && gl.GetUniformdv) {
    double v[4] = {};
    gl.GetUniformdv(program, location, v);
    for (int i = 0; i < shape.count; ++i) values.push_back(json_number(v[i]));
  } else if (shape.kind == 'u' && gl.GetUniformuiv) {
    unsigned v[4] = {};
    gl.GetUniformuiv(program, location, v);
    for (int i = 0; i < shape.count; ++i) values.push_back(v[i]);
  } else {
    int v[4] = {};
    gl.GetUniformiv(program, location, v);
    for (int i = 0; i < shape.count; ++i) values.push_back(v[i]);
  }
  if (const unsigned error = gl.GetError()) return {{"error", error_name(error)}};
  return values.size() == 1 ? values[0] : values;
}

}  // namespace

json ask_program() {
  const RealGl &gl = real_gl();
  QuietQueries quiet;
  const auto program = static_cast<unsigned>(get_int(kCurrentProgram));
  json out = {{"name", program}};
  if (!program) return out;
  int linked = 0, log_length = 0, shaders = 0;
  gl.GetProgramiv(program, kLinkStatus, &linked);
  gl.GetProgramiv(program, kInfoLogLength, &log_length);
  out["link_status"] = linked != 0;
  std::string log(static_cast<size_t>(std::clamp(log_length, 0, 1 << 16)), '\0');
  if (!log.empty()) gl.GetProgramInfoLog(program, static_cast<int>(log.size()), nullptr, log.data());
  out["info_log"] = log.c_str();
  unsigned names[16] = {};
  gl.GetAttachedShaders(program, 16, &shaders, names);
  json list = json::array();
  for (int i = 0; i < std::clamp(shaders, 0, 16); ++i) {
    int type = 0, length = 0;
    gl.GetShaderiv(names[i], kShaderType, &type);
    gl.GetShaderiv(names[i], kShaderSourceLength, &length);
    std::string source(std::min(static_cast<size_t>(std::max(length, 0)), kMaxShaderSource), '\0');
    if (!source.empty()) gl.GetShaderSource(names[i], static_cast<int>(source.size()), nullptr, source.data());
    list.push_back({{"name", names[i]}, {"type", enum_text(static_cast<unsigned>(type))}, {"source", source.c_str()}});
  }
  out["shaders"] = list;
  int uniforms = 0, longest = 0;
  gl.GetProgramiv(program, kActiveUniforms, &uniforms);
  gl.GetProgramiv(program, kActiveUniformMaxLength, &longest);
  json values = json::array();
  std::vector<char> name(static_cast<size_t>(std::clamp(longest, 1, 1024)));
  for (int i = 0; i < std::clamp(uniforms, 0, 1024); ++i) {
    int size = 0;
    unsigned type = 0;
    gl.GetActiveUniform(program, static_cast<unsigned>(i), static_cast<int>(name.size()), nullptr, &size, &type,
                        name.data());
    const int location = gl.GetUniformLocation(program, name.data());
    json u = {{"name", name.data()}, {"type", enum_text(type)}, {"size", size}, {"location", location}};
    if (location >= 0) u["value"] = uniform_value(program, location, type);  // block members have none
    values.push_back(u);
  }
  out["uniforms"] = values;
  gl.GetError();
  return out;
}

json ask_texture_units() {
  const RealGl &gl = real_gl();
  QuietQueries quiet;
  const int active = get_int(kActiveTexture);
  const int units = std::min(get_int(kMaxCombinedUnits), kMaxUnits);
  json out = json::array();
  for (int unit = 0; unit < units; ++unit) {
    gl.ActiveTexture(kTexture0 + static_cast<unsigned>(unit));
    json bound = {{"unit", unit}};
    for (unsigned binding : kUnitBindings) {
      const int name = get_int(binding);
      if (!gl.GetError() && name) bound[enum_text(binding)] = name;
    }
    const int sampler = get_int(kSamplerBinding);
    if (!gl.GetError() && sampler) bound["sampler"] = sampler;
    if (bound.size() > 1) out.push_back(bound);
  }
  gl.ActiveTexture(static_cast<unsigned>(active));
  gl.GetError();
  return out;
}

namespace {

// The bound vertex array's first attribute that reads buffer `name`: its layout, or null.
json attribute_layout(unsigned name) {
  const RealGl &gl = real_gl();
  const int attribs = std::min(get_int(kMaxVertexAttribs), kMaxAttribs);
  for (int i = 0; i < attribs; ++i) {
    int buffer = 0, size = 0, type = 0, stride = 0, normalized = 0, enabled = 0;
    gl.GetVertexAttribiv(static_cast<unsigned>(i), kAttribBufferBinding, &buffer);
    if (static_cast<unsigned>(buffer) != name) continue;
    void *pointer = nullptr;
    gl.GetVertexAttribiv(static_cast<unsigned>(i), kAttribSize, &size);
    gl.GetVertexAttribiv(static_cast<unsigned>(i), kAttribType, &type);
    gl.GetVertexAttribiv(static_cast<unsigned>(i), kAttribStride, &stride);
    gl.GetVertexAttribiv(static_cast<unsigned>(i), kAttribNormalized, &normalized);
    gl.GetVertexAttribiv(static_cast<unsigned>(i), kAttribEnabled, &enabled);
    gl.GetVertexAttribPointerv(static_cast<unsigned>(i), kAttribPointer, &pointer);
    return {{"type", enum_text(static_cast<unsigned>(type))}, {"size", size}, {"stride", stride},
            {"offset", reinterpret_cast<uintptr_t>(pointer)}, {"from", "vertex attribute " + std::to_string(i)},
            {"normalized", normalized != 0}, {"enabled", enabled != 0}};
  }
  return nullptr;
}

// One value of a uniform block member's kind (f, i, u, d) at p.
json member_value(char kind, const unsigned char *p) {
  if (kind == 'f') { float v; std::memcpy(&v, p, 4); return json_number(v); }
  if (kind == 'd') { double v; std::memcpy(&v, p, 8); return json_number(v); }
  if (kind == 'u') { uint32_t v; std::memcpy(&v, p, 4); return v; }
  int32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// The current program's uniform block whose binding point holds buffer `name`: the block and
// each member's values read from `bytes` (the buffer's first ones) by the offsets and strides
// GL gives; null when none does.
json uniform_block_members(unsigned name, const std::vector<unsigned char> &bytes) {
  const RealGl &gl = real_gl();
  const unsigned program = static_cast<unsigned>(get_int(kCurrentProgram));
  if (!program || !gl.GetActiveUniformBlockiv || !gl.GetActiveUniformsiv) return nullptr;
  int blocks = 0;
  gl.GetProgramiv(program, kActiveUniformBlocks, &blocks);
  const int bindings = std::min(get_int(kMaxUniformBufferBindings), kMaxBindings);
  for (int block = 0; block < std::min(blocks, kMaxBindings); ++block) {
    int binding = -1, bound = 0, count = 0;
    gl.GetActiveUniformBlockiv(program, static_cast<unsigned>(block), kUniformBlockBinding, &binding);
    if (binding < 0 || binding >= bindings) continue;
    gl.GetIntegeri_v(kUniformBufferBinding, static_cast<unsigned>(binding), &bound);
    if (static_cast<unsigned>(bound) != name) continue;
    int64_t start = 0;
    gl.GetInteger64i_v(kUniformBufferStart, static_cast<unsigned>(binding), &start);
    gl.GetActiveUniformBlockiv(program, static_cast<unsigned>(block), kUniformBlockActiveUniforms, &count);
    std::vector<int> indices(static_cast<size_t>(std::clamp(count, 0, kMaxMembers)));
    if (!indices.empty())
      gl.GetActiveUniformBlockiv(program, static_cast<unsigned>(block), kUniformBlockActiveUniformIndices,
                                 indices.data());
    char block_name[256] = "";
    gl.GetActiveUniformBlockName(program, static_cast<unsigned>(block), sizeof block_name, nullptr, block_name);
    json members = json::array();
    for (const int index : indices) {
      const unsigned u = static_cast<unsigned>(index);
      int type = 0, size = 0, offset = 0, array_stride = 0, matrix_stride = 0, row_major = 0;
      gl.GetActiveUniformsiv(program, 1, &u, kUniformType, &type);
      gl.GetActiveUniformsiv(program, 1, &u, kUniformSize, &size);
      gl.GetActiveUniformsiv(program, 1, &u, kUniformOffset, &offset);
      gl.GetActiveUniformsiv(program, 1, &u, kUniformArrayStride, &array_stride);
      gl.GetActiveUniformsiv(program, 1, &u, kUniformMatrixStride, &matrix_stride);
      gl.GetActiveUniformsiv(program, 1, &u, kUniformIsRowMajor, &row_major);
      char member[256] = "";
      gl.GetActiveUniformName(program, u, sizeof member, nullptr, member);
      const UniformShape shape = shape_of(static_cast<unsigned>(type));
      const size_t width = shape.kind == 'd' ? 8 : 4;
      // Values in column-major order: a matrix's columns (or, row-major, its rows) lie
      // matrix_stride apart, their values next to each other, as a vector's components do.
      const int rows = shape.count / shape.columns;
      json values = json::array();
      for (int element = 0; element < std::clamp(size, 1, kMaxArrayShown); ++element) {
        json value = json::array();
        for (int c = 0; c < shape.count; ++c) {
          const size_t at = static_cast<size_t>(start) + static_cast<size_t>(offset) +
                            static_cast<size_t>(element) * static_cast<size_t>(array_stride) +
                            static_cast<size_t>(row_major ? c % rows : c / rows) * static_cast<size_t>(matrix_stride) +
                            static_cast<size_t>(row_major ? c / rows : c % rows) * width;
          if (at + width > bytes.size()) break;
          value.push_back(member_value(shape.kind, bytes.data() + at));
        }
        values.push_back(shape.count == 1 && !value.empty() ? value[0] : value);
      }
      members.push_back({{"name", member}, {"type", enum_text(static_cast<unsigned>(type))}, {"offset", offset},
                         {"values", size > 1 ? values : values[0]}});
    }
    return {{"block", block_name}, {"binding", binding}, {"start", start}, {"members", members}};
  }
  return nullptr;
}

// The values, element by element from an attribute layout's offset, in its type.
json attribute_values(const json &layout, const std::vector<unsigned char> &bytes) {
  const std::string type = layout["type"];
  const size_t width = type == "GL_DOUBLE" ? 8 : (type == "GL_SHORT" || type == "GL_UNSIGNED_SHORT" || type == "GL_HALF_FLOAT") ? 2
                     : (type == "GL_BYTE" || type == "GL_UNSIGNED_BYTE") ? 1 : 4;
  const size_t components = static_cast<size_t>(std::clamp(layout["size"].get<int>(), 1, 4));
  const size_t stride = layout["stride"].get<int>() > 0 ? static_cast<size_t>(layout["stride"].get<int>()) : width * components;
  json values = json::array();
  for (size_t at = layout["offset"].get<size_t>(); at + width * components <= bytes.size() && values.size() < 1024;
       at += stride) {
    json element = json::array();
    for (size_t c = 0; c < components; ++c) {
      const unsigned char *p = bytes.data() + at + c * width;
      if (type == "GL_FLOAT") { float v; std::memcpy(&v, p, 4); element.push_back(json_number(v)); }
      else if (type == "GL_DOUBLE") { double v; std::memcpy(&v, p, 8); element.push_back(json_number(v)); }
      else if (type == "GL_INT") { int32_t v; std::memcpy(&v, p, 4); element.push_back(v); }
      else if (type == "GL_UNSIGNED_INT") { uint32_t v; std::memcpy(&v, p, 4); element.push_back(v); }
      else if (type == "GL_SHORT") { int16_t v; std::memcpy(&v, p, 2); element.push_back(v); }
      else if (type == "GL_UNSIGNED_SHORT") { uint16_t v; std::memcpy(&v, p, 2); element.push_back(v); }
      else if (type == "GL_BYTE") element.push_back(static_cast<int8_t>(*p));
      else if (type == "GL_UNSIGNED_BYTE") element.push_back(*p);
      else { uint32_t v; std::memcpy(&v, p, 4); element.push_back(v); }  // packed: its bits
    }
    values.push_back(components == 1 ? element[0] : element);
  }
  return values;
}

}  // namespace

json read_buffer(unsigned name) {
  const RealGl &gl = real_gl();
  QuietQueries quiet;
  json out = {{"name", name}};
  if (!gl.IsBuffer(name)) return out["error"] = "not a buffer of this context's share group", out;
  const int was = get_int(kCopyReadBufferBinding);
  gl.BindBuffer(kCopyReadBuffer, name);
  int size = 0;
  gl.GetBufferParameteriv(kCopyReadBuffer, kBufferSize, &size);
  std::vector<unsigned char> bytes(std::min(static_cast<size_t>(std::max(size, 0)), kMaxBufferBytes));
  if (!bytes.empty()) gl.GetBufferSubData(kCopyReadBuffer, 0, static_cast<intptr_t>(bytes.size()), bytes.data());
  const unsigned error = gl.GetError();
  gl.BindBuffer(kCopyReadBuffer, static_cast<unsigned>(was));
  out["size"] = size;
  out["shown_bytes"] = bytes.size();
  if (error) return out["error"] = std::string("glGetBufferSubData raised ") + error_name(error), out;
  // Its type from what reads it: a vertex attribute of the bound vertex array, else a uniform
  // block of the current program, else plain floats.
  json layout = attribute_layout(name);
  gl.GetError();
  if (layout.is_null()) {
    json block = uniform_block_members(name, bytes);
    gl.GetError();
    if (!block.is_null()) return out["uniform_block"] = block, out;
    layout = {{"type", "GL_FLOAT"}, {"size", 1}, {"stride", 0}, {"offset", 0},
              {"from", "no vertex attribute of the bound vertex array or uniform block of the current program reads "
                       "it: shown as floats"}};
  }
  out["layout"] = layout;
  out["values"] = attribute_values(layout, bytes);
  return out;
}

}  // namespace spy
