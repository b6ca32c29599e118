// The debugger's images: glReadPixels of the draw framebuffer, glGetTexImage of a texture.
// Whatever is bound or set on the way (the read framebuffer and buffer, a texture on the
// active unit, the pack state and pack buffer) is put back when the read is done.
#include "gl_images.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <limits>
#include <vector>

#include "gl_calls.h"
#include "gl_objects.h"

namespace spy {
namespace {

using json = nlohmann::ordered_json;

constexpr unsigned kReadFramebuffer = 0x8CA8, kReadFramebufferBinding = 0x8CAA, kDrawFramebufferBinding = 0x8CA6,
                   kReadBuffer = 0x0C02, kColorAttachment0 = 0x8CE0, kDepthAttachment = 0x8D00,
                   kStencilAttachment = 0x8D20, kAttachmentType = 0x8CD0, kAttachmentName = 0x8CD1,
                   kAttachmentLevel = 0x8CD2, kAttachmentFace = 0x8CD3, kRenderbuffer = 0x8D41, kTexture = 0x1702,
                   kRenderbufferBinding = 0x8CA7, kRenderbufferWidth = 0x8D42, kRenderbufferHeight = 0x8D43,
                   kTextureWidth = 0x1000, kTextureHeight = 0x1001, kTextureDepth = 0x8071,
                   kTextureInternalFormat = 0x1003, kPixelPackBufferBinding = 0x88ED, kPixelPackBuffer = 0x88EB,
                   kRgba = 0x1908, kUnsignedByte = 0x1401, kFloat = 0x1406, kDepthComponent = 0x1902,
                   kStencilIndex = 0x1901, kCubeMap = 0x8513, kCubeMapPositiveX = 0x8515, kCubeMapArray = 0x9009,
                   kTexture3d = 0x806F, kTexture2dArray = 0x8C1A;
// GL_PACK_SWAP_BYTES, LSB_FIRST, ROW_LENGTH, SKIP_ROWS, SKIP_PIXELS, ALIGNMENT, IMAGE_HEIGHT,
// SKIP_IMAGES: what reading one image obeys.
constexpr unsigned kPackStates[] = {0x0D00, 0x0D01, 0x0D02, 0x0D03, 0x0D04, 0x0D05, 0x806C, 0x806B};
constexpr int kPackDefaults[] = {0, 0, 0, 0, 0, 1, 0, 0};
constexpr int kGlxWidth = 0x801D, kGlxHeight = 0x801E;
constexpr size_t kMaxBytes = size_t(256) << 20;

// Each texture target and the state that names the texture bound to it on the active unit.
struct TextureTarget {
  unsigned target, binding;
  const char *readable;  // null: glGetTexImage cannot read it; else how to say it
};
constexpr TextureTarget kTargets[] = {
  {0x0DE0, 0x8068, "GL_TEXTURE_1D"},       {0x0DE1, 0x8069, "GL_TEXTURE_2D"},
  {0x806F, 0x806A, "GL_TEXTURE_3D"},       {0x8513, 0x8514, "GL_TEXTURE_CUBE_MAP"},
  {0x84F5, 0x84F6, "GL_TEXTURE_RECTANGLE"}, {0x8C18, 0x8C1C, "GL_TEXTURE_1D_ARRAY"},
  {0x8C1A, 0x8C1D, "GL_TEXTURE_2D_ARRAY"}, {0x9009, 0x900A, "GL_TEXTURE_CUBE_MAP_ARRAY"},
  {0x9100, 0x9104, nullptr},               {0x9102, 0x9105, nullptr},
  {0x8C2A, 0x8C2C, nullptr}};

// What is changed on the way, undone in the reverse order when it goes.
class Undo {
 public:
  ~Undo() {
    for (auto it = steps_.rbegin(); it != steps_.rend(); ++it) (*it)();
  }
  void add(std::function<void()> step) { steps_.push_back(std::move(step)); }

 private:
  std::vector<std::function<void()>> steps_;
};

// The default pack state and no pack buffer, until `undo` runs.
void pack_plainly(Undo &undo) {
  const RealGl &gl = real_gl();
  for (size_t i = 0; i < std::size(kPackStates); ++i) {
    const int was = get_int(kPackStates[i]);
    if (gl.GetError()) continue;  // a core context has no LSB_FIRST or SWAP_BYTES
    if (was == kPackDefaults[i]) continue;
    gl.PixelStorei(kPackStates[i], kPackDefaults[i]);
    undo.add([&gl, i, was] { gl.PixelStorei(kPackStates[i], was); });
  }
  if (const int buffer = get_int(kPixelPackBufferBinding)) {
    gl.BindBuffer(kPixelPackBuffer, 0);
    undo.add([&gl, buffer] { gl.BindBuffer(kPixelPackBuffer, static_cast<unsigned>(buffer)); });
  }
}

bool is_depth_format(int f) {
  for (int d : {0x1902, 0x81A5, 0x81A6, 0x81A7, 0x8CAC, 0x84F9, 0x88F0, 0x8CAD})
    if (f == d) return true;
  return false;
}
bool is_stencil_format(int f) { return f == 0x8D48 || f == 0x1901; }

// What glRead*/glGet*Image wrote as `format`/`type`, as RGBA8: depth and stencil as grey,
// with their range beside.
void to_rgba(const std::vector<unsigned char> &raw, unsigned format, size_t count, Image &image) {
  image.pixels.resize(count * 4);
  if (format == kRgba) {
    std::copy(raw.begin(), raw.begin() + static_cast<long>(count * 4), image.pixels.begin());
    image.info["format"] = "rgba8";
    return;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < count; ++i) {
    double v;
    if (format == kDepthComponent) {
      float d;
      std::memcpy(&d, raw.data() + i * 4, 4);
      v = d;
    } else {
      v = raw[i];
    }
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    const double scaled = format == kDepthComponent ? std::clamp(v, 0.0, 1.0) * 255.0 : v;
    const auto grey = static_cast<char>(static_cast<unsigned char>(std::lround(scaled)));
    char *p = &image.pixels[i * 4];
    p[0] = p[1] = p[2] = grey;
    p[3] = static_cast<char>(255);
  }
  image.info["format"] = format == kDepthComponent ? "depth as grey (0: 0, 1: 255)" : "stencil as grey (its value)";
  if (count) image.info["range"] = {json_number(lo), json_number(hi)};
}

Image failed(std::string why) {
  Image image;
  image.info["error"] = std::move(why);
  return image;
}

// The default framebuffer's size (GL itself cannot tell), from what the thread made current:
// OSMesa's buffer and EGL's read surface as they were made current, a GLX drawable asked now
// (a window may have been resized). False for a context without one (EGL's surfaceless).
bool default_framebuffer_size(int &width, int &height, std::string &why) {
  using Platform = CurrentSurface::Platform;
  const CurrentSurface s = current_surface();
  if (s.platform == Platform::none) return why = "the thread made no context current that the debugger saw", false;
  if (s.platform == Platform::glx) {
    using Query = void (*)(void *, unsigned long, int, unsigned *);
    static const auto query = provided<Query>("glXQueryDrawable");
    unsigned w = 0, h = 0;
    if (query) {
      query(reinterpret_cast<void *>(s.display), static_cast<unsigned long>(s.drawable), kGlxWidth, &w);
      query(reinterpret_cast<void *>(s.display), static_cast<unsigned long>(s.drawable), kGlxHeight, &h);
    }
    width = static_cast<int>(w);
    height = static_cast<int>(h);
    return (w && h) || (why = "glXQueryDrawable gave no size", false);
  }
  if (s.platform == Platform::egl && !s.drawable) return why = "a surfaceless EGL context has no default framebuffer", false;
  width = s.width;
  height = s.height;
  return true;
}

const TextureTarget *target_of(unsigned target) {
  for (const TextureTarget &t : kTargets)
    if (t.target == target) return &t;
  return nullptr;
}

// Binds `name` to its target on the active unit until `undo` runs.
void bind_texture(const TextureTarget &t, unsigned name, Undo &undo) {
  const RealGl &gl = real_gl();
  const int was = get_int(t.binding);
  if (static_cast<unsigned>(was) == name) return;
  gl.BindTexture(t.target, name);
  undo.add([&gl, t, was] { gl.BindTexture(t.target, static_cast<unsigned>(was)); });
}

// The size of what is attached at `attachment` of the read framebuffer (an object).
bool attachment_size(unsigned attachment, int &width, int &height, std::string &what, Undo &undo) {
  const RealGl &gl = real_gl();
  int type = 0, name = 0;
  gl.GetFramebufferAttachmentParameteriv(kReadFramebuffer, attachment, kAttachmentType, &type);
  if (type == 0) return what = "nothing is attached at " + enum_text(attachment), false;
  gl.GetFramebufferAttachmentParameteriv(kReadFramebuffer, attachment, kAttachmentName, &name);
  if (type == static_cast<int>(kRenderbuffer)) {
    const int was = get_int(kRenderbufferBinding);
    gl.BindRenderbuffer(kRenderbuffer, static_cast<unsigned>(name));
    gl.GetRenderbufferParameteriv(kRenderbuffer, kRenderbufferWidth, &width);
    gl.GetRenderbufferParameteriv(kRenderbuffer, kRenderbufferHeight, &height);
    gl.BindRenderbuffer(kRenderbuffer, static_cast<unsigned>(was));
    what = "renderbuffer " + std::to_string(name);
    return true;
  }
  if (type != static_cast<int>(kTexture)) return what = "an attachment of type " + enum_text(type), false;
  int level = 0, face = 0;
  gl.GetFramebufferAttachmentParameteriv(kReadFramebuffer, attachment, kAttachmentLevel, &level);
  gl.GetFramebufferAttachmentParameteriv(kReadFramebuffer, attachment, kAttachmentFace, &face);
  const TextureTarget *t = target_of(texture_target(static_cast<unsigned>(name)));
  if (!t) return what = "texture " + std::to_string(name) + " of no target the debugger knows", false;
  bind_texture(*t, static_cast<unsigned>(name), undo);
  const unsigned query = t->target == kCubeMap && face ? static_cast<unsigned>(face) : t->target;
  gl.GetTexLevelParameteriv(query, level, kTextureWidth, &width);
  gl.GetTexLevelParameteriv(query, level, kTextureHeight, &height);
  what = "texture " + std::to_string(name) + " level " + std::to_string(level);
  return true;
}

}  // namespace

Image read_framebuffer(Buffer which, int index) {
  if (!hold_program_errors()) return failed("inside glBegin/glEnd, where GL reads nothing");
  const RealGl &gl = real_gl();
  QuietQueries quiet;
  Undo undo;
  const int draw = get_int(kDrawFramebufferBinding), read = get_int(kReadFramebufferBinding);
  if (gl.GetError()) return failed("the context answers no framebuffer bindings");
  if (draw != read) {  // what the program draws into is what is shown
    gl.BindFramebuffer(kReadFramebuffer, static_cast<unsigned>(draw));
    undo.add([&gl, read] { gl.BindFramebuffer(kReadFramebuffer, static_cast<unsigned>(read)); });
  }
  Image image;
  std::string why, source;
  if (draw == 0) {
    if (!default_framebuffer_size(image.width, image.height, why)) return failed(why);
    source = (which == Buffer::colour ? enum_text(static_cast<unsigned>(get_int(kReadBuffer)))
                                      : which == Buffer::depth ? "the depth buffer" : "the stencil buffer") +
             " of the default framebuffer";
  } else {
    const unsigned attachment = which == Buffer::colour ? kColorAttachment0 + static_cast<unsigned>(index)
                              : which == Buffer::depth  ? kDepthAttachment : kStencilAttachment;
    if (!attachment_size(attachment, image.width, image.height, why, undo)) return failed(why);
    source = enum_text(attachment) + " of framebuffer " + std::to_string(draw) + " (" + why + ")";
    if (which == Buffer::colour) {
      const int was = get_int(kReadBuffer);
      gl.ReadBuffer(attachment);
      undo.add([&gl, was] { gl.ReadBuffer(static_cast<unsigned>(was)); });
    }
  }
  image.info["source"] = source;
  if (image.width <= 0 || image.height <= 0 || size_t(image.width) * size_t(image.height) * 4 > kMaxBytes)
    return failed(source + ": its size is " + std::to_string(image.width) + "x" + std::to_string(image.height));
  if (const unsigned error = gl.GetError()) return failed(source + ": " + error_name(error));
  pack_plainly(undo);
  const unsigned format = which == Buffer::colour ? kRgba : which == Buffer::depth ? kDepthComponent : kStencilIndex;
  const size_t count = size_t(image.width) * size_t(image.height);
  std::vector<unsigned char> raw(count * (format == kStencilIndex ? 1 : 4));
  gl.ReadPixels(0, 0, image.width, image.height, format, format == kDepthComponent ? kFloat : kUnsignedByte, raw.data());
  if (const unsigned error = gl.GetError()) return failed(source + ": glReadPixels raised " + error_name(error));
  to_rgba(raw, format, count, image);
  image.info["width"] = image.width;
  image.info["height"] = image.height;
  return image;
}

Image read_texture(unsigned name, int level, int layer) {
  if (!hold_program_errors()) return failed("inside glBegin/glEnd, where GL reads nothing");
  const RealGl &gl = real_gl();
  const std::string texture = "texture " + std::to_string(name);
  const unsigned target = texture_target(name);
  if (target == 0)
    return failed(gl.IsTexture(name) ? texture + " has no target the debugger saw"
                                     : texture + " is no texture of this context's share group (or was never bound)");
  const TextureTarget *t = target_of(target);
  if (!t || !t->readable) return failed(texture + ": a " + enum_text(target) + " texture cannot be read back");
  QuietQueries quiet;
  Undo undo;
  bind_texture(*t, name, undo);
  const bool cube = target == kCubeMap;
  if (cube && (layer < 0 || layer > 5)) return failed(texture + ": a cube map has faces 0 to 5");
  const unsigned query = cube ? kCubeMapPositiveX + static_cast<unsigned>(layer) : target;
  int width = 0, height = 0, depth = 0, internal = 0;
  gl.GetTexLevelParameteriv(query, level, kTextureWidth, &width);
  gl.GetTexLevelParameteriv(query, level, kTextureHeight, &height);
  gl.GetTexLevelParameteriv(query, level, kTextureDepth, &depth);
  gl.GetTexLevelParameteriv(query, level, kTextureInternalFormat, &internal);
  if (const unsigned error = gl.GetError()) return failed(texture + " level " + std::to_string(level) + ": " + error_name(error));
  if (width <= 0 || height <= 0) return failed(texture + " has no image at level " + std::to_string(level));
  const bool layered = target == kTexture3d || target == kTexture2dArray || target == kCubeMapArray;
  const int layers = layered ? std::max(depth, 1) : 1;
  if (!cube && (layer < 0 || layer >= layers))
    return failed(texture + " level " + std::to_string(level) + " has layers 0 to " + std::to_string(layers - 1));
  const unsigned format = is_depth_format(internal) ? kDepthComponent : is_stencil_format(internal) ? kStencilIndex : kRgba;
  const size_t texel = format == kStencilIndex ? 1 : 4, slice = size_t(width) * size_t(height);
  if (slice * size_t(layers) * texel > kMaxBytes) return failed(texture + ": larger than 256 MiB");
  pack_plainly(undo);
  std::vector<unsigned char> raw(slice * size_t(layers) * texel);
  gl.GetTexImage(query, level, format, format == kDepthComponent ? kFloat : kUnsignedByte, raw.data());
  if (const unsigned error = gl.GetError()) return failed(texture + ": glGetTexImage raised " + error_name(error));
  if (layered) raw.erase(raw.begin(), raw.begin() + static_cast<long>(slice * texel * size_t(layer)));
  Image image;
  image.width = width;
  image.height = height;
  image.info["source"] = texture + " (" + t->readable + ") level " + std::to_string(level) +
                         (cube ? " face " + std::to_string(layer) : layered ? " layer " + std::to_string(layer) : "");
  image.info["internal_format"] = enum_text(static_cast<unsigned>(internal));
  to_rgba(raw, format, slice, image);
  image.info["width"] = width;
  image.info["height"] = height;
  if (layered) image.info["layers"] = layers;
  return image;
}

}  // namespace spy
