#version 330 core
in vec3 v_world;
in vec4 v_color;

uniform vec4 u_clip;
uniform float u_alpha;
uniform int u_highlight;   // 1: the item is the one a list row points at

out vec4 frag_color;

void main() {
  if (dot(u_clip.xyz, v_world) + u_clip.w > 0.0) discard;
  vec3 rgb = u_highlight == 1 ? mix(v_color.rgb, vec3(1.0, 0.85, 0.1), 0.6) : v_color.rgb;
  frag_color = vec4(rgb, v_color.a * u_alpha);
}
