// GLSL 3.30 core sources. All lighting is done in NED (x north, y east, z down); the matrices
// u_vp map NED to clip space. Internal header.
#pragma once

namespace usvsim::render::shaders {

// Shared by the sky, the ocean and the lit objects: sky colour along a NED direction, haze.
inline constexpr const char* kCommon = R"(
uniform vec3 u_sun;     // unit vector towards the sun, NED
uniform vec3 u_eye;     // camera position, NED
uniform vec3 u_view_dir;
uniform int u_ortho;
uniform float u_fog_length;  // m; 0: no haze
const vec3 kZenith = vec3(0.16, 0.34, 0.66);
const vec3 kHorizon = vec3(0.68, 0.78, 0.86);
const vec3 kDeep = vec3(0.02, 0.13, 0.22);
// Cheap on a software rasteriser (no pow): the gradient runs with up (2 - up), a concave
// ramp from the horizon; the sun is a disc of exp(-600 (1 - cos)) (about s^600 near the sun)
// and a glow of s^8. d: a unit direction.
vec3 sky_colour(vec3 d) {
  float up = clamp(-d.z, 0.0, 1.0);
  vec3 c = mix(kHorizon, kZenith, up * (2.0 - up));
  float s = max(dot(d, u_sun), 0.0);
  float s2 = s * s, s4 = s2 * s2;
  return c + vec3(1.0, 0.92, 0.75) * (2.0 * exp(600.0 * (s - 1.0)) + 0.12 * s4 * s4);
}
vec3 to_eye(vec3 p) { return u_ortho == 1 ? -u_view_dir : normalize(u_eye - p); }
vec3 haze(vec3 c, vec3 p) {
  if (u_fog_length <= 0.0) return c;
  float d = length(u_eye - p) / u_fog_length;
  return mix(c, kHorizon, 1.0 - exp(-d * d));
}
)";

// Full-screen triangle; the fragment shader turns its pixel into a view ray.
// Drawn after the opaque scene at the far plane (depth 1, LEQUAL): only uncovered pixels
// are shaded. The view ray to the far plane, p_far.xyz - eye p_far.w with p_far =
// inv_vp (x, y, 1, 1), is linear in the screen position, so it is interpolated exactly.
inline constexpr const char* kSkyVs = R"(
uniform mat4 u_inv_vp;  // clip -> NED
uniform vec3 u_eye_pos;
out vec3 v_ray;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vec4 f = u_inv_vp * vec4(p, 1.0, 1.0);
  v_ray = f.xyz - u_eye_pos * f.w;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";
inline constexpr const char* kSkyFs = R"(
in vec3 v_ray;
out vec4 o_colour;
void main() {
  if (u_ortho == 1) { o_colour = vec4(kDeep, 1.0); return; }
  o_colour = vec4(sky_colour(normalize(v_ray)), 1.0);
}
)";

// Ocean grid: per vertex (eta, d eta/dx, d eta/dy); x, y from the vertex index, or given
// (skirts: u_use_xy = 1).
inline constexpr const char* kOceanVs = R"(
layout(location = 0) in vec3 a_h;
layout(location = 1) in vec2 a_xy;
uniform mat4 u_vp;
uniform vec2 u_origin;
uniform vec2 u_spacing;
uniform int u_nx;
uniform int u_use_xy;
uniform vec3 u_eye;
uniform float u_fog_length;
out vec3 v_p;
out vec3 v_n;
out float v_haze;
void main() {
  int i = gl_VertexID % u_nx;
  int j = gl_VertexID / u_nx;
  vec2 xy = u_use_xy == 1 ? a_xy : u_origin + vec2(float(i), float(j)) * u_spacing;
  v_p = vec3(xy, -a_h.x);
  v_n = vec3(-a_h.y, -a_h.z, -1.0);  // up normal of z = -eta(x, y)
  float d = u_fog_length > 0.0 ? length(u_eye - v_p) / u_fog_length : 0.0;
  v_haze = 1.0 - exp(-d * d);
  gl_Position = u_vp * vec4(v_p, 1.0);
}
)";
inline constexpr const char* kOceanFs = R"(
in vec3 v_p;
in vec3 v_n;
in float v_haze;
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_n);
  vec3 v = to_eye(v_p);
  float ndv = clamp(dot(n, v), 0.0, 1.0);
  // Schlick's approximation of the Fresnel reflectance of water (F0 = 0.02).
  float q = 1.0 - ndv, q2 = q * q;
  float f = 0.02 + 0.98 * q2 * q2 * q;
  vec3 r = reflect(-v, n);
  r.z = -abs(r.z);
  // Body colour: lit by the sun, lighter on the crests (light scattered in the thinner water
  // there; v_p.z = -eta), bluer at grazing angles.
  vec3 water = kDeep * (0.5 + 0.9 * max(dot(n, u_sun), 0.0)) +
               vec3(0.0, 0.04, 0.05) * clamp(0.5 - 0.3 * v_p.z, 0.0, 1.5) +
               vec3(0.0, 0.05, 0.05) * q2;
  vec3 c = mix(water, sky_colour(r), f);  // r is a unit vector: n and v are
  o_colour = vec4(mix(c, kHorizon, v_haze), 1.0);
}
)";

// Hull, quays, jets: flat-shaded from screen-space derivatives, two-sided.
inline constexpr const char* kLitVs = R"(
layout(location = 0) in vec3 a_p;
uniform mat4 u_vp;
uniform mat4 u_model;  // model -> NED
out vec3 v_p;
out float v_zm;
void main() {
  vec4 p = u_model * vec4(a_p, 1.0);
  v_p = p.xyz;
  v_zm = a_p.z;
  gl_Position = u_vp * p;
}
)";
inline constexpr const char* kLitFs = R"(
in vec3 v_p;
in float v_zm;
uniform vec3 u_colour;
uniform vec3 u_colour_below;  // used where the model z exceeds u_split_z
uniform float u_split_z;
uniform vec3 u_colour_deck;   // used where the model z is below u_deck_z (above the deck edge)
uniform float u_deck_z;
uniform float u_min_light;
out vec4 o_colour;
void main() {
  vec3 n = normalize(cross(dFdx(v_p), dFdy(v_p)));
  vec3 v = to_eye(v_p);
  if (dot(n, v) < 0.0) n = -n;
  vec3 base = v_zm > u_split_z ? u_colour_below : (v_zm < u_deck_z ? u_colour_deck : u_colour);
  float light = max(u_min_light, 0.38 + 0.12 * max(-n.z, 0.0) + 0.6 * max(dot(n, u_sun), 0.0));
  o_colour = vec4(haze(base * light, v_p), 1.0);
}
)";

// Lines of constant screen width: each segment becomes a quad, clipped at the near plane.
inline constexpr const char* kLineVs = R"(
layout(location = 0) in vec3 a_p;
uniform mat4 u_vp;
void main() { gl_Position = u_vp * vec4(a_p, 1.0); }
)";
inline constexpr const char* kLineGs = R"(
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;
uniform vec2 u_viewport;
uniform float u_width;
void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  float da = a.z + a.w, db = b.z + b.w;  // signed distance to the near plane
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) a = mix(a, b, da / (da - db));
  else if (db < 0.0) b = mix(b, a, db / (db - da));
  vec2 half_vp = 0.5 * u_viewport;
  vec2 sa = a.xy / a.w * half_vp, sb = b.xy / b.w * half_vp;
  vec2 d = sb - sa;
  float len = length(d);
  d = len > 1e-6 ? d / len : vec2(1.0, 0.0);
  vec2 side = vec2(-d.y, d.x) * (0.5 * u_width) / half_vp;
  vec2 ext = d * (0.5 * u_width) / half_vp;
  gl_Position = vec4(a.xy + (-ext + side) * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy + (-ext - side) * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + (ext + side) * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy + (ext - side) * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
)";
inline constexpr const char* kLineFs = R"(
uniform vec3 u_colour;
out vec4 o_colour;
void main() { o_colour = vec4(u_colour, 1.0); }
)";

// HUD: pixel-space quads; uv < 0 means a solid quad, else the font atlas' coverage.
inline constexpr const char* kHudVs = R"(
layout(location = 0) in vec4 a_pos_uv;
layout(location = 1) in vec4 a_colour;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  v_uv = a_pos_uv.zw;
  v_colour = a_colour;
  vec2 ndc = a_pos_uv.xy / u_viewport * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
}
)";
inline constexpr const char* kHudFs = R"(
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D u_font;
out vec4 o_colour;
void main() {
  float a = v_uv.x < 0.0 ? 1.0 : texture(u_font, v_uv).r;
  o_colour = vec4(v_colour.rgb, v_colour.a * a);
}
)";

}  // namespace usvsim::render::shaders
