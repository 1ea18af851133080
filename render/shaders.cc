#include "render/shaders.h"

namespace ft::render::shaders {

// llvmpipe runs fragment shaders on the CPU, where every instruction over 65k pixels counts:
// the shaded programs avoid pow() (Schlick's rational approximation instead), dynamic loops and
// branches, and leave the linear -> sRGB conversion to the sRGB framebuffer.

const char* const kShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_light_mvp;
void main() { gl_Position = u_light_mvp * vec4(a_position, 1.0); }
)";

const char* const kShadowFragment = R"(#version 330 core
void main() {}
)";

const char* const kShadedVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;          // world from unit-mesh frame (scale included)
uniform mat3 u_normal_matrix;  // rotation part
uniform mat4 u_view_projection;
uniform mat4 u_shadow_matrix;  // world -> shadow map [0,1]^3
out vec3 v_world;
out vec3 v_normal;
out vec3 v_shadow;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = u_normal_matrix * a_normal;
  // orthographic light: the shadow-map position interpolates linearly (normal-offset bias)
  v_shadow = (u_shadow_matrix * vec4(world.xyz + 0.03 * v_normal, 1.0)).xyz;
  gl_Position = u_view_projection * world;
}
)";

// Shared by the shaded fragment programs (followed by kLightRig): the output and the shadow
// lookup. GLSL 4.00 for the impostors' per-sample coverage (interpolateAtSample, gl_SampleMask).
const char* const kShadedCommon = R"(#version 400 core
layout(location = 0) out vec4 o_color;  // sRGB-encoded

uniform float u_shadow_enabled;  // 1 with a shadow map, 0 without
uniform sampler2DShadow u_shadow_map;

// `s`: the point's shadow-map position ([0, 1]^3 inside the casters' box)
float SunVisibility(vec3 s) {
  // one bilinear PCF tap (a 2x2-texel penumbra), only inside the casters' box (outside it
  // nothing is between the point and the sun); receivers beyond the box's far plane clamp to it
  float inside = u_shadow_enabled * step(0.0, s.x) * step(s.x, 1.0) * step(0.0, s.y) *
                 step(s.y, 1.0);
  float lit = 1.0;
  if (inside > 0.5) lit = texture(u_shadow_map, vec3(s.xy, clamp(s.z, 0.0, 1.0)));
  return lit;
}
)";

// The light rig and the floor's lighting, shared by fragment and vertex programs.
// Light 0 is the directional, shadow-mapped sun; lights 1..3 are point lights.
const char* const kLightRig = R"(
// linear -> sRGB, a cheap fit (within 1/255 of the exact curve over most of the range):
// 1.138 sqrt(x) - 0.138 x
vec4 EncodeSrgb(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  return vec4(1.138 * sqrt(c) - 0.138 * c, 1.0);
}

uniform vec3 u_sun_direction;    // towards the sun, unit
uniform vec3 u_sun_color;        // linear RGB, intensity included
uniform vec3 u_point_position[3];
uniform vec3 u_point_color[3];
uniform vec3 u_sky;              // hemisphere ambient from above
uniform vec3 u_ground;           // hemisphere ambient from below
uniform vec3 u_camera;           // camera centre, world
uniform vec3 u_albedo;           // linear RGB

// Light reaching a floor point (z = 0, normal +z, matte): sky, the sun times `sunlit`, the
// point lights.
vec3 FloorLight(vec3 world, float sunlit) {
  vec3 l1 = normalize(u_point_position[0] - world);
  vec3 l2 = normalize(u_point_position[1] - world);
  vec3 l3 = normalize(u_point_position[2] - world);
  return u_sky + u_sun_color * (max(u_sun_direction.z, 0.0) * sunlit) +
         u_point_color[0] * max(l1.z, 0.0) + u_point_color[1] * max(l2.z, 0.0) +
         u_point_color[2] * max(l3.z, 0.0);
}
)";

const char* const kObjectShading = R"(
uniform float u_metallic;  // 1 metal, 0 rubber

// Linear colour of an object's surface point `world` with unit normal `n`; `sun`: how much of
// the sun reaches it (SunVisibility).
vec3 ShadeObject(vec3 world, vec3 n, float sun) {
  vec3 v = normalize(u_camera - world);

  // rubber: matte with a faint broad highlight; metal: dim tinted diffuse, strong tinted
  // highlight and a reflection of the grey surroundings
  float metal = u_metallic;
  vec3 kd = u_albedo * mix(1.0, 0.3, metal);
  vec3 ks = mix(vec3(0.06), u_albedo * 0.85 + 0.15, metal);
  float shininess = mix(10.0, 120.0, metal);
  float norm = mix(0.6, 2.5, metal);

  vec3 l0 = u_sun_direction;
  vec3 l1 = normalize(u_point_position[0] - world);
  vec3 l2 = normalize(u_point_position[1] - world);
  vec3 l3 = normalize(u_point_position[2] - world);
  vec4 ndl = max(vec4(dot(n, l0), dot(n, l1), dot(n, l2), dot(n, l3)), 0.0);
  vec4 ndh = max(vec4(dot(n, normalize(l0 + v)), dot(n, normalize(l1 + v)),
                      dot(n, normalize(l2 + v)), dot(n, normalize(l3 + v))), 0.0);
  // Schlick's rational approximation of pow(ndh, shininess)
  vec4 spec = norm * ndh / (shininess - shininess * ndh + ndh) * step(0.0001, ndl);

  vec3 color = kd * mix(u_ground, u_sky, 0.5 + 0.5 * n.z);
  color += u_sun_color * sun * (kd * ndl.x + ks * spec.x);
  color += u_point_color[0] * (kd * ndl.y + ks * spec.y);
  color += u_point_color[1] * (kd * ndl.z + ks * spec.z);
  color += u_point_color[2] * (kd * ndl.w + ks * spec.w);
  // environment: the reflected ray sees the grey floor below the horizon, brighter sky above
  vec3 r = reflect(-v, n);
  vec3 env = mix(u_ground, u_sky, smoothstep(-0.2, 0.3, r.z));
  float f = 1.0 - max(dot(n, v), 0.0);
  float f2 = f * f;
  float fresnel = 0.04 + 0.96 * f2 * f2 * f;
  color += mix(vec3(0.3 * fresnel), ks * 1.6, metal) * env;
  return color;
}
)";

const char* const kObjectFragment = R"(
in vec3 v_world;
in vec3 v_normal;
in vec3 v_shadow;
void main() {
  o_color = EncodeSrgb(ShadeObject(v_world, normalize(v_normal), SunVisibility(v_shadow)));
}
)";

const char* const kFloorFragment = R"(
in vec3 v_world;
uniform float u_sunlit;  // 1 on the floor, 0 on the sun's shadows projected onto it
void main() {
  // flat, matte, normal +z; no shadow-map lookup here (see kFloorShadowVertex)
  o_color = EncodeSrgb(u_albedo * FloorLight(v_world, u_sunlit));
}
)";

const char* const kFloorLitVertexHead = R"(#version 330 core
layout(location = 0) in vec3 a_position;  // world, on z = 0
uniform mat4 u_view_projection;
out vec3 v_color;  // sRGB-encoded
)";

const char* const kFloorLitVertexMain = R"(
void main() {
  v_color = EncodeSrgb(u_albedo * FloorLight(a_position, 1.0)).rgb;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
)";

const char* const kFloorLitFragment = R"(#version 330 core
in vec3 v_color;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(v_color, 1.0); }
)";

const char* const kFloorShadowVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model;          // world from unit-mesh frame (scale included)
uniform mat4 u_view_projection;
uniform vec3 u_sun_direction;  // towards the sun, unit, z > 0
out vec3 v_world;
out vec3 v_normal;
out vec3 v_shadow;
void main() {
  // the object flattened onto z = 0 along the sun's rays: exactly its shadow on the floor
  vec3 world = (u_model * vec4(a_position, 1.0)).xyz;
  vec3 ground = world - (world.z / u_sun_direction.z) * u_sun_direction;
  ground.z = 0.0;
  v_world = ground;
  v_normal = vec3(0.0, 0.0, 1.0);
  v_shadow = vec3(0.0);
  gl_Position = u_view_projection * vec4(ground, 1.0);
}
)";

const char* const kLabelVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_mvp;
void main() { gl_Position = u_mvp * vec4(a_position, 1.0); }
)";

const char* const kLabelFragment = R"(#version 330 core
uniform uint u_id;
layout(location = 0) out uint o_id;
layout(location = 1) out float o_depth;
// w_clip is the camera z (see render::Camera::ProjectionMatrix), so 1 / gl_FragCoord.w is the
// linear depth of the surface at this pixel centre.
void main() {
  o_id = u_id;
  o_depth = 1.0 / gl_FragCoord.w;
}
)";

// Impostors: spheres and cylinders are drawn as their exact shapes. The proxy (a mesh that
// contains the shape, MeshLibrary::Proxy) only generates the fragments; each fragment casts
// the camera ray through it against the shape in the shape's unit frame (sphere: radius 0.5;
// cylinder: radius 0.5, |z| <= 0.5 with flat caps), discards a miss and writes the hit's depth
// and analytic normal. The ray starts at the proxy point, next to the shape, so that float
// precision is spent on the surface and not on the camera distance.
const char* const kImpostorVertex = R"(#version 400 core
layout(location = 0) in vec3 a_position;  // proxy, unit shape frame
uniform mat4 u_model;                     // world from unit shape frame (scale included)
uniform mat4 u_view_projection;
out vec3 v_local;
void main() {
  v_local = a_position;
  gl_Position = u_view_projection * (u_model * vec4(a_position, 1.0));
}
)";

const char* const kLabelImpostorVertex = R"(#version 400 core
layout(location = 0) in vec3 a_position;  // proxy, unit shape frame
uniform mat4 u_mvp;
out vec3 v_local;
void main() {
  v_local = a_position;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

const char* const kSphereHit = R"(
uniform vec3 u_eye;  // camera centre, unit shape frame
// The ray from the camera through `p` against the sphere of radius 0.5: true on a hit, with
// the entry point q and its normal n (unnormalised). On a miss q is the ray's point closest
// to the centre.
bool Hit(vec3 p, out vec3 q, out vec3 n) {
  vec3 d = normalize(p - u_eye);
  float b = dot(p, d);
  vec3 c = p - b * d;
  float h = 0.25 - dot(c, c);
  q = c - sqrt(max(h, 0.0)) * d;
  n = q;
  return h >= 0.0;
}
// One smooth surface: no shading edges inside the silhouette.
float Part(vec3 n) { return 0.0; }
)";

const char* const kCylinderHit = R"(
uniform vec3 u_eye;  // camera centre, unit shape frame
// The ray from the camera through `p` against the cylinder of radius 0.5 and |z| <= 0.5:
// true on a hit, with the entry point q (the later of the slab's and the side's entries) and
// its normal n (unnormalised).
bool Hit(vec3 p, out vec3 q, out vec3 n) {
  vec3 d = normalize(p - u_eye);
  float dz = abs(d.z) > 1e-7 ? d.z : 1e-7;
  float s0 = (-0.5 - p.z) / dz, s1 = (0.5 - p.z) / dz;
  float enter = min(s0, s1), leave = max(s0, s1);
  float a = max(dot(d.xy, d.xy), 1e-12);
  float along = dot(p.xy, d.xy) / a;
  vec2 c = p.xy - along * d.xy;
  float h2 = (0.25 - dot(c, c)) / a;
  float h = sqrt(max(h2, 0.0));
  float side = -along - h;
  float t = max(enter, side);
  leave = min(leave, h - along);
  q = p + t * d;
  n = side > enter ? vec3(q.xy, 0.0) : vec3(0.0, 0.0, -d.z);
  return h2 >= 0.0 && t <= leave;
}
// The side (0) or a cap (1): the rims between them are shading edges.
float Part(vec3 n) { return n.x == 0.0 && n.y == 0.0 ? 1.0 : 0.0; }
)";

// Shaded impostor (after kShadedCommon, kLightRig, kObjectShading, "#define SAMPLES n" and a
// Hit function). With multisampling the coverage is the shape's own: one ray per sample
// position (interpolateAtSample) sets gl_SampleMask, so silhouettes are antialiased as a
// mesh's edges are. The colour and depth are the pixel centre's hit (the first covered
// sample's when the centre misses); where the samples see two parts of the surface (a cylinder's
// side and cap), the other part's colour is blended in by its share of the samples, so that rim is
// antialiased too.
const char* const kImpostorFragment = R"(
in vec3 v_local;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
uniform mat4 u_view_projection;
uniform mat4 u_shadow_matrix;  // world -> shadow map [0,1]^3

// sRGB colour of the unit-frame surface point q with (unnormalised) normal n
vec4 ShadeAt(vec3 q, vec3 n) {
  vec3 world = (u_model * vec4(q, 1.0)).xyz;
  vec3 normal = normalize(u_normal_matrix * n);
  vec3 shadow = (u_shadow_matrix * vec4(world + 0.03 * normal, 1.0)).xyz;
  return EncodeSrgb(ShadeObject(world, normal, SunVisibility(shadow)));
}

void main() {
  vec3 q, n;
  bool centre = Hit(v_local, q, n);
  float other = 0.0;  // covered samples on another part of the surface than the centre's
  vec3 qo = q, no = n;
#if SAMPLES > 1
  int mask = 0;
  float covered = 0.0;
  for (int s = 0; s < SAMPLES; ++s) {
    vec3 qs, ns;
    if (Hit(interpolateAtSample(v_local, s), qs, ns)) {
      mask |= 1 << s;
      covered += 1.0;
      if (!centre) {  // the centre misses: the first covered sample's hit stands in for it
        centre = true;
        q = qs;
        n = ns;
      }
      if (Part(ns) != Part(n)) {
        other += 1.0;
        qo = qs;
        no = ns;
      }
    }
  }
  if (mask == 0) discard;
  gl_SampleMask[0] = mask;
  other /= covered;
#else
  if (!centre) discard;
#endif
  vec4 clip = u_view_projection * (u_model * vec4(q, 1.0));
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
  vec4 color = ShadeAt(q, n);
  if (other > 0.0) color = mix(color, ShadeAt(qo, no), other);
  o_color = color;
}
)";

const char* const kLabelImpostorHead = R"(#version 400 core
)";

const char* const kLabelImpostorFragment = R"(
in vec3 v_local;
uniform uint u_id;
uniform mat4 u_mvp;
layout(location = 0) out uint o_id;
layout(location = 1) out float o_depth;
void main() {
  vec3 q, n;
  if (!Hit(v_local, q, n)) discard;
  vec4 clip = u_mvp * vec4(q, 1.0);
  gl_FragDepth = 0.5 + 0.5 * clip.z / clip.w;
  o_id = u_id;
  o_depth = clip.w;  // camera z
}
)";

}  // namespace ft::render::shaders
