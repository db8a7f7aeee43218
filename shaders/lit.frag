// Blinn-Phong with sky-dome ambient. Hull extras: wetted part in its own colour (below the
// incident surface), inner faces in a neutral colour, a wedge facing the camera cut away, and a
// wet/dry split for the two transparent passes around the water. Variant DISCARDS: the cut and
// the wet/dry split (their fragments discarded); without it the depth test runs before shading.
uniform vec4 u_color;
uniform vec3 u_color_wet;
uniform vec3 u_color_inside;
uniform int u_wet_tint;  // 1: colour the wetted part with u_color_wet
uniform int u_wet_pass;  // 0: all fragments, 1: wet only, 2: dry only
uniform int u_cut;       // 1: discard the wedge around u_cut_dir
uniform vec3 u_cut_center;
uniform vec3 u_cut_dir;
uniform float u_cut_cos;
uniform int u_cut_deck;  // 1: also discard everything above the body's z = 0 (views from above)
uniform float u_shininess;
in vec3 v_world;
in vec3 v_normal;
out vec4 frag;
void main() {
#if defined(DISCARDS)
  if (u_cut == 1) {
    if (dot(normalize(v_world - u_cut_center), u_cut_dir) > u_cut_cos) discard;
    if (u_cut_deck == 1 && (u_hull_rot_t * (v_world - u_hull_pos)).z > 0.0) discard;
  }
#endif
  bool wet = v_world.z < wave_eta(v_world.xy);
#if defined(DISCARDS)
  if (u_wet_pass == 1 && !wet) discard;
  if (u_wet_pass == 2 && wet) discard;
#endif
  vec3 n = normalize(v_normal);
  vec3 base = (u_wet_tint == 1 && wet) ? u_color_wet : u_color.rgb;
  if (!gl_FrontFacing) {
    n = -n;
    base = u_color_inside;
  }
  vec3 v = normalize(u_eye - v_world);
  float diff = max(dot(n, u_sun_dir), 0.0);
  vec3 h = normalize(v + u_sun_dir);
  float spec = pow(max(dot(n, h), 0.0), u_shininess) * (u_shininess > 0.0 ? 0.35 : 0.0);
  vec3 c = base * (ambient(n) + kSun * 0.55 * diff) + kSun * spec * diff;
  if (wet) c *= vec3(0.75, 0.85, 0.90);  // light under water is bluer and weaker
  frag = finish(fog(c, v_world), u_color.a);
}
