// Full-screen triangle for the sky/sea background (and the post-process pass, which puts the sky
// under the scene). v_ray: the view ray through the pixel, not normalized; linear in the screen
// position, so interpolating the corners' rays is exact.
uniform mat4 u_inv_view_proj;
out vec2 v_ndc;
out vec3 v_ray;
void main() {
  vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  v_ndc = p;
  vec4 a = u_inv_view_proj * vec4(p, -1.0, 1.0);
  vec4 b = u_inv_view_proj * vec4(p, 1.0, 1.0);
  v_ray = b.xyz / b.w - a.xyz / a.w;
  gl_Position = vec4(p, 0.0, 1.0);
}
