#version 330 core
in vec3 v_world;
in vec4 v_color;

uniform vec4 u_clip;
uniform float u_alpha;

out vec4 frag_color;

void main() {
  if (dot(u_clip.xyz, v_world) + u_clip.w > 0.0) discard;
  frag_color = vec4(v_color.rgb, v_color.a * u_alpha);
}
