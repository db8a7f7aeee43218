// Flat-coloured lines and round points. Variants (defines; llvmpipe runs both sides of a
// branch): POINTS - round points (else lines); HULL_CLIP - fragments inside the hull discarded
// (only the segments and points that may meet it are drawn with this one).
uniform int u_smooth;  // 1: single-sampled target, edges of round points get their coverage
uniform float u_point_size;
in vec4 v_color;  // finished (fogged, display gamma) in the vertex shader
in vec3 v_body;
out vec4 frag;
void main() {
#if defined(HULL_CLIP)
  if (inside_hull_body(v_body)) discard;
#endif
  float alpha = v_color.a;
#if defined(POINTS)
  float r = length(gl_PointCoord - vec2(0.5));
  if (u_smooth == 1) {
    float cover = clamp(0.5 + (0.5 - r) * u_point_size, 0.0, 1.0);
    if (cover <= 0.0) discard;
    alpha *= cover;
  } else if (r > 0.5) {
    discard;
  }
#endif
  frag = vec4(v_color.rgb, alpha);
}
