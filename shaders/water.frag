// Water shading: colour by elevation (near field), Fresnel reflection of the sky, sun glint,
// partial transparency so the submerged hull and pendulum show through.
// Variants (defines; llvmpipe runs both sides of a branch, so each pass compiles only its own
// code): HULL_CLIP - near-field triangles that may meet the hull (fragments inside it are
// discarded; the others skip the test and get the depth test before shading); ANALYTIC - the
// far field (incident wave evaluated here, normal per fragment); FLAT_SEA - the far field beyond
// the wave fade, where the surface is flat and level (v_amp = 0: the same colour without
// evaluating any wave); GRID - the near field's wireframe (a regular grid) drawn here, over the
// water.
uniform float u_elev_scale;  // elevation mapped to the ends of the colour ramp
uniform float u_alpha;
uniform vec3 u_grid;        // GRID: origin x, y and cell size of the wireframe grid
uniform vec4 u_grid_color;  // GRID: its lines' colour (linear) and opacity
in vec3 v_world;
in vec3 v_normal;
in float v_elev;
in float v_amp;
in vec3 v_body;
in float v_phase;
out vec4 frag;

vec3 ramp(float s) {  // s in [-1, 1]: trough deep blue -> mid teal -> crest pale cyan
  vec3 lo = vec3(0.004, 0.020, 0.13);
  vec3 mid = vec3(0.010, 0.090, 0.20);
  vec3 hi = vec3(0.12, 0.50, 0.52);
  return s < 0.0 ? mix(mid, lo, -s) : mix(mid, hi, s);
}

void main() {
#if defined(HULL_CLIP)
  if (inside_hull_body(v_body)) discard;
#endif
  vec3 n;
#if defined(FLAT_SEA)
  n = vec3(0.0, 0.0, 1.0);
#elif defined(ANALYTIC)
  // Per-fragment normal of the incident wave, faded where a pixel spans a large phase range.
  // The pixel's footprint is measured where its ray meets the mean level z = 0, which depends
  // on the pixel alone: measured on the displaced triangles, it jumps from quad to quad on the
  // nearly edge-on back slopes behind distant crests (a dashed line along the crest).
  vec3 ray = v_world - u_eye;
  vec2 q = ray.z < -1e-6 && u_eye.z > 0.0 ? u_eye.xy - ray.xy * (u_eye.z / ray.z) : v_world.xy;
  vec2 dx = dFdx(q), dy = dFdy(q);
  float dph = abs(dot(u_wave_dir, dx)) + abs(dot(u_wave_dir, dy));
  float aa = clamp(1.0 - u_wave_k * dph / 2.0, 0.0, 1.0);
  vec3 nv = vec3(u_wave_amp * u_wave_k * sin(v_phase) * u_wave_dir * v_amp * aa, 1.0);
  if (u_wave_n > 0) nv.xy -= wave_grad_more(v_world.xy, dx, dy) * v_amp;
  n = normalize(nv);
#else
  n = normalize(v_normal);
#endif
  vec3 v = normalize(u_eye - v_world);
  if (dot(n, v) < 0.0) n = -n;
  float cosv = max(dot(n, v), 0.0);
  float m = 1.0 - cosv;
  float fres = 0.02 + 0.98 * (m * m) * (m * m) * m;
  // Far field: the colour ramp fades with the wave itself (v_amp) into the mid colour.
#if defined(ANALYTIC)
  float e = 0.5 * v_elev;
#else
  float e = v_elev;
#endif
  vec3 base = ramp(clamp(e / u_elev_scale, -1.0, 1.0));
  float diff = max(dot(n, u_sun_dir), 0.0);
  vec3 body = base * (0.55 * ambient(n) + 0.45 * kSun * diff);
  // A reflected ray that leaves below the horizon (the back slopes of distant crests, seen at
  // grazing angles) meets the sea behind, not the dark lower sky dome: it sees the horizon.
  vec3 r = reflect(-v, n);
  vec3 refl = sky_color(vec3(r.xy, max(r.z, 0.0)));
  vec3 h = normalize(v + u_sun_dir);
  // pow(x, 2500) as exp(-2500 (1 - x)): one transcendental; equal to 0.5 % where it is visible.
  vec3 glint = kSun * exp(min(-2500.0 * (1.0 - dot(n, h)), 0.0)) * 1.5;
  vec3 c = mix(body, refl, fres * 0.85) + glint;
  float alpha = mix(u_alpha, 1.0, fres);
  frag = finish(fog(c, v_world), alpha);
#if defined(GRID)
  // Lines one pixel wide along x, y = origin + i h, each pixel covered by the distance (in
  // pixels) to the nearest one; laid over the water as if drawn after it.
  vec2 g = (v_world.xy - u_grid.xy) / u_grid.z;
  vec2 d = abs(fract(g + 0.5) - 0.5) / max(fwidth(g), vec2(1e-6));
  float b = u_grid_color.a * clamp(1.0 - min(d.x, d.y), 0.0, 1.0);
  vec4 line = finish(fog(u_grid_color.rgb, v_world), 1.0);
  float a = b + frag.a * (1.0 - b);
  frag = vec4((line.rgb * b + frag.rgb * frag.a * (1.0 - b)) / a, a);
#endif
}
