#version 330 core
// The id pass: every item drawn in one flat colour that encodes its id.
layout(location = 0) in vec3 a_position;

uniform mat4 u_view_projection;
uniform float u_point_size;

out vec3 v_world;

void main() {
  v_world = a_position;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  gl_PointSize = u_point_size;
}
