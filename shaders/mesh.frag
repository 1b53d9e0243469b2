#version 330 core
// Two-sided Lambert shading from a headlight plus a fixed sky light; flat
// shading takes the face normal from screen-space derivatives.
in vec3 v_world;
in vec3 v_normal;
in vec4 v_color;

uniform vec3 u_eye;
uniform int u_flat;        // 1: flat shading
uniform float u_alpha;     // ghosted items are drawn with alpha < 1
uniform int u_highlight;   // 1: the item is the one a list row points at
uniform vec4 u_clip;       // cutaway: fragments with dot(xyz, p) + w > 0 are dropped
uniform vec4 u_tint;       // rgb multiplies the colour when a > 0 (wireframe: dark lines)

out vec4 frag_color;

void main() {
  if (dot(u_clip.xyz, v_world) + u_clip.w > 0.0) discard;
  vec3 n = u_flat == 1 ? normalize(cross(dFdx(v_world), dFdy(v_world))) : normalize(v_normal);
  vec3 to_eye = normalize(u_eye - v_world);
  if (dot(n, to_eye) < 0.0) n = -n;
  float head = max(dot(n, to_eye), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 base = v_color.rgb;
  if (u_tint.a > 0.0) base *= u_tint.rgb;
  vec3 lit = base * (0.25 + 0.55 * head + 0.2 * sky);
  if (u_highlight == 1) lit = mix(lit, vec3(1.0, 0.85, 0.1), 0.6);
  frag_color = vec4(lit, u_highlight == 1 ? max(v_color.a, 0.8) : v_color.a * u_alpha);
}
