// Flat-coloured lines and round points; hidden inside the hull.
uniform vec4 u_color;
uniform int u_round;
uniform int u_smooth;  // 1: single-sampled target, edges of round points get their coverage
uniform float u_point_size;
in vec3 v_world;
in vec3 v_body;
out vec4 frag;
void main() {
  if (inside_hull_body(v_body)) discard;
  float alpha = u_color.a;
  if (u_round == 1) {
    float r = length(gl_PointCoord - vec2(0.5));
    if (u_smooth == 1) {
      float cover = clamp(0.5 + (0.5 - r) * u_point_size, 0.0, 1.0);
      if (cover <= 0.0) discard;
      alpha *= cover;
    } else if (r > 0.5) {
      discard;
    }
  }
  frag = finish(fog(u_color.rgb, v_world), alpha);
}
