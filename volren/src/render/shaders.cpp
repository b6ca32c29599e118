#include "render/shaders.h"

#include "classify/shading.h"

namespace volren {

const char* slice_vertex_shader() {
  return R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in float plane_depth;
layout(location = 2) in vec3 block_lo;
layout(location = 3) in vec3 block_hi;
uniform mat4 view_projection;
flat out float v_depth;
flat out vec3 v_lo;
flat out vec3 v_hi;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  v_depth = plane_depth;
  v_lo = block_lo;
  v_hi = block_hi;
}
)";
}

namespace {

// The sample position is rebuilt from the pixel and the plane, never
// interpolated from the polygon's vertices: every polygon that covers a pixel
// on a plane then yields the same position, and the half-open block test
// gives each sample to exactly one block, brick or rank.
constexpr const char* kFragmentBody = R"(
flat in float v_depth;
flat in vec3 v_lo;
flat in vec3 v_hi;
uniform bool perspective;
uniform vec3 ray_base;     // orthographic: pixel (0,0) on the depth-0 plane; perspective: the eye
uniform vec3 ray_forward;  // perspective: the ray direction of pixel (0,0), dot with forward = 1
uniform vec3 forward;
uniform vec3 pixel_dx;
uniform vec3 pixel_dy;
uniform float plane_spacing;
uniform vec3 tex_origin;   // world position of the texture's lower corner
uniform vec3 tex_scale;    // 1 / texture extent in world units
uniform vec3 voxel;        // world spacing of the voxels
uniform vec2 table_map;    // texel -> table coordinate (through the normalized value)
uniform float value_scale; // normalized values per texel unit (lighting's gradients)
#if PLACED
uniform mat3 to_world;         // the volume's frame to the world (its NRRD space directions)
uniform mat3 normal_to_world;  // its inverse's transpose, for gradients
#endif
uniform sampler3D volume;  // scalars (pre: classified RGBA)
uniform sampler3D scalars; // pre with lighting: the scalars
uniform sampler1D table;
uniform sampler2D table2d;
out vec4 colour;

vec3 point_at(float depth) {
  vec3 offset = gl_FragCoord.x * pixel_dx + gl_FragCoord.y * pixel_dy;
  if (perspective) return ray_base + (ray_forward + offset) * depth;
  return ray_base + offset + forward * depth;
}

vec3 tex_coord(vec3 p) { return (p - tex_origin) * tex_scale; }

// Perspective rays cross the planes obliquely: a sample covers
// plane_spacing * stretch of its ray, so its opacity becomes
// 1 - (1 - a)^stretch = -expm1(stretch * log1p(-a)), with series where
// log() and exp() would cancel.
float stretch_opacity(float a, float stretch) {
  float l = a < 1e-3 ? -a * (1.0 + a * (0.5 + a / 3.0)) : log(1.0 - a);
  float x = stretch * l;
  return x > -1e-3 ? -x * (1.0 + x * (0.5 + x / 6.0)) : 1.0 - exp(x);
}

#if LIGHTING
#if CLASSIFY_PRE
float scalar_at(vec3 p) { return texture(scalars, tex_coord(p)).r; }
#else
float scalar_at(vec3 p) { return texture(volume, tex_coord(p)).r; }
#endif
// The headlight of classify/shading.h, from central differences.
void shade(vec3 p, out float factor, out float highlight) {
  vec3 g = vec3(scalar_at(p + vec3(voxel.x, 0, 0)) - scalar_at(p - vec3(voxel.x, 0, 0)),
                scalar_at(p + vec3(0, voxel.y, 0)) - scalar_at(p - vec3(0, voxel.y, 0)),
                scalar_at(p + vec3(0, 0, voxel.z)) - scalar_at(p - vec3(0, 0, voxel.z))) * value_scale / (2.0 * voxel);
#if PLACED
  // The world's gradient; dot(g, forward) is already the world's dot
  // product with the view (forward is the rays' direction in this frame).
  float len = length(normal_to_world * g);
#else
  float len = length(g);
#endif
  factor = 1.0;
  highlight = 0.0;
  if (len >= MIN_GRADIENT) {
    float ndotl = abs(dot(g, forward)) / len;
    factor = AMBIENT + DIFFUSE * ndotl;
    highlight = SPECULAR * pow(ndotl, SHININESS);
  }
}
#endif

void main() {
  vec3 p = point_at(v_depth);
  if (any(lessThan(p, v_lo)) || any(greaterThanEqual(p, v_hi))) discard;
#if CLASSIFY_PREINTEGRATED
  // The slab of this sample is centred on its plane, as a post-classified
  // sample's is, so the slabs tile each ray from the first plane to the last
  // without the half-slab shift that a slab from this plane to the next has.
  float front = texture(volume, tex_coord(point_at(v_depth - 0.5 * plane_spacing))).r;
  float back = texture(volume, tex_coord(point_at(v_depth + 0.5 * plane_spacing))).r;
  vec4 c = texture(table2d, vec2(front, back) * table_map.x + table_map.y);  // premultiplied
#elif CLASSIFY_PRE
  vec4 c = texture(volume, tex_coord(p));
#else
  vec4 c = texture(table, texture(volume, tex_coord(p)).r * table_map.x + table_map.y);
#endif
  // A transparent sample would blend as dst = dst exactly; skipping the
  // blend (and the gradient) saves most of the work in air.
  if (c.a == 0.0) discard;
#if STRETCHED_RAYS
  if (perspective) {
    vec3 offset = gl_FragCoord.x * pixel_dx + gl_FragCoord.y * pixel_dy;
#if PLACED
    float a = stretch_opacity(c.a, length(to_world * (ray_forward + offset)));
#else
    float a = stretch_opacity(c.a, length(ray_forward + offset));
#endif
#if CLASSIFY_PREINTEGRATED
    c.rgb *= a / c.a;  // the slab's colour is premultiplied
#endif
    c.a = a;
  }
#endif
  float factor = 1.0, highlight = 0.0;
#if LIGHTING
  shade(p, factor, highlight);
#endif
#if CLASSIFY_PREINTEGRATED
  colour = vec4(c.rgb * factor + highlight * c.a, c.a);
#else
  // Premultiply after classification (seed thesis §4.4.1).
  colour = vec4((c.rgb * factor + highlight) * c.a, c.a);
#endif
}
)";

}  // namespace

std::string slice_fragment_shader(Classification c, bool lighting, bool stretched_rays, bool placed) {
  std::string s = "#version 330 core\n";
  s += "#define STRETCHED_RAYS " + std::string(stretched_rays ? "1" : "0") + "\n";
  s += "#define CLASSIFY_PRE " + std::string(c == Classification::pre ? "1" : "0") + "\n";
  s += "#define CLASSIFY_PREINTEGRATED " +
       std::string(c == Classification::preintegrated ? "1" : "0") + "\n";
  s += "#define LIGHTING " + std::string(lighting ? "1" : "0") + "\n";
  s += "#define AMBIENT " + std::to_string(Shading::ambient) + "\n";
  s += "#define DIFFUSE " + std::to_string(Shading::diffuse) + "\n";
  s += "#define SPECULAR " + std::to_string(Shading::specular) + "\n";
  s += "#define SHININESS " + std::to_string(Shading::shininess) + "\n";
  s += "#define MIN_GRADIENT " + std::to_string(Shading::min_gradient) + "\n";
  s += "#define PLACED " + std::string(placed ? "1" : "0") + "\n";
  return s + kFragmentBody;
}

}  // namespace volren
