#version 330 core
in vec3 v_world;

uniform vec4 u_clip;
uniform vec4 u_id_color;  // id + 1 in r, g, b (8 bits each); 0 is the background

out vec4 frag_color;

void main() {
  if (dot(u_clip.xyz, v_world) + u_clip.w > 0.0) discard;
  frag_color = u_id_color;
}
