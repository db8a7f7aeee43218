// Flat-coloured lines and round points; hidden inside the hull.
uniform vec4 u_color;
uniform int u_round;
in vec3 v_world;
out vec4 frag;
void main() {
  if (inside_hull(v_world)) discard;
  if (u_round == 1 && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  frag = finish(fog(u_color.rgb, v_world), u_color.a);
}
