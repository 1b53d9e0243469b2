#version 330 core
// Points and lines: clouds, outlines, the grid and axes.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec4 a_color;

uniform mat4 u_view_projection;
uniform float u_point_size;

out vec3 v_world;
out vec4 v_color;

void main() {
  v_world = a_position;
  v_color = a_color;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
  gl_PointSize = u_point_size;
}
