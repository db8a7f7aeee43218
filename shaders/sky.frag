// Sky gradient with sun above the horizon, deep sea colour below (seen through the water).
uniform mat4 u_inv_view_proj;
in vec2 v_ndc;
out vec4 frag;
void main() {
  vec4 a = u_inv_view_proj * vec4(v_ndc, -1.0, 1.0);
  vec4 b = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(b.xyz / b.w - a.xyz / a.w);
  frag = finish(sky_color(dir), 1.0);
}
