// Wireframe lines and points (source mesh, source points): world positions.
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
uniform float u_point_size;
out vec3 v_world;
out vec3 v_body;  // body-frame position (hull clipping)
void main() {
  v_world = a_pos;
  v_body = hull_body(a_pos);
  gl_Position = u_view_proj * vec4(a_pos, 1.0);
  gl_PointSize = u_point_size;
}
