// Water surface. Near field: positions, normals and elevations from the snapshot (CPU).
// Far field (ANALYTIC, see water.frag for the variants): incident elevation evaluated here, faded
// out where the mesh can no longer resolve the wavelength.
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_elev;
uniform mat4 u_view_proj;
uniform vec2 u_grid_center;
uniform float u_fade_start;
uniform float u_fade_end;
out vec3 v_world;
out vec3 v_normal;
out float v_elev;
out float v_amp;  // remaining fraction of the wave (far field)
out vec3 v_body;  // body-frame position (hull clipping of the near field)
out float v_phase;  // phase of the first wave component (affine in position: exact)
void main() {
  vec3 p = a_pos;
  vec3 n = a_normal;
  float e = a_elev;
  v_amp = 1.0;
#if defined(FLAT_SEA)
  v_amp = 0.0;
  e = 0.0;
  p.z = 0.0;
  n = vec3(0.0, 0.0, 1.0);
#elif defined(ANALYTIC)
  v_amp = 1.0 - smoothstep(u_fade_start, u_fade_end, length(p.xy - u_grid_center));
  e = wave_eta(p.xy) * v_amp;
  p.z = e;
  n = vec3(0.0, 0.0, 1.0);
#endif
  v_world = p;
#if defined(HULL_CLIP)
  v_body = hull_body(p);
#endif
  v_phase = wave_phase(p.xy);
  v_normal = n;
  v_elev = e;
  gl_Position = u_view_proj * vec4(p, 1.0);
}
