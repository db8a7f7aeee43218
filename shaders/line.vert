// Wireframe lines and points (source mesh, source points): world positions.
layout(location = 0) in vec3 a_pos;
uniform mat4 u_view_proj;
uniform float u_point_size;
uniform vec4 u_color;
uniform float u_lift;  // the drawn surface may lie up to this far above the lines (m)
out vec4 v_color;  // the colour fogged and finished here: exact for points, and for the short
                   // segments of the wireframe within a fraction of a level
out vec3 v_body;  // body-frame position (hull clipping)
void main() {
  v_color = finish(fog(u_color.rgb, a_pos), u_color.a);
#if defined(HULL_CLIP)
  v_body = hull_body(a_pos);
#endif
  // Moved toward the eye along its own ray (the same pixel) until it is u_lift higher (for rays
  // flatter than 1 in 10, by a tenth of its distance along the ray at most), so that a surface
  // drawn with coarser triangles than the wireframe does not hide it.
  vec3 to_eye = u_eye - a_pos;
  vec3 p = a_pos + to_eye * (u_lift / max(to_eye.z, 0.1 * length(to_eye)));
  gl_Position = u_view_proj * vec4(p, 1.0);
  gl_PointSize = u_point_size;
}
