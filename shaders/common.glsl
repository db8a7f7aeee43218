// Shared declarations, prepended to every buoyscope shader after the #version line.
// Colours are linear; finish() applies fog and the display gamma.
uniform vec3 u_eye;
uniform vec3 u_sun_dir;  // unit vector toward the sun
uniform float u_fog_distance;

// Incident wave (FrameSnapshot::waves): eta = a cos(k d.x - w t), the first component; an
// irregular sea adds u_wave_n further ones, each (k d_x, k d_y, w t - phase, a).
uniform float u_wave_amp;
uniform float u_wave_k;
uniform float u_wave_omega;
uniform float u_wave_t;
uniform vec2 u_wave_dir;
const int kWaveMore = 127;
uniform int u_wave_n;
uniform vec4 u_wave_c[kWaveMore];

// Hull interior as a body of revolution r(z) (no water or mesh lines drawn inside the hull).
const int kProfile = 48;
uniform int u_hull_clip;
uniform mat3 u_hull_rot_t;  // inertial -> body
uniform vec3 u_hull_pos;
uniform float u_hull_zmin;
uniform float u_hull_zmax;
uniform float u_hull_profile[kProfile];

const vec3 kSun = vec3(1.0, 0.93, 0.82) * 2.6;
const vec3 kHorizon = vec3(0.62, 0.72, 0.82);
const vec3 kZenith = vec3(0.12, 0.30, 0.62);
const vec3 kDeep = vec3(0.012, 0.05, 0.10);

float wave_phase(vec2 p) { return u_wave_k * dot(u_wave_dir, p) - u_wave_omega * u_wave_t; }
float wave_eta_more(vec2 p) {
  float e = 0.0;
  for (int i = 0; i < u_wave_n; ++i) e += u_wave_c[i].w * cos(dot(u_wave_c[i].xy, p) - u_wave_c[i].z);
  return e;
}
float wave_eta(vec2 p) {
  float e = u_wave_amp * cos(wave_phase(p));
  if (u_wave_n > 0) e += wave_eta_more(p);
  return e;
}
vec2 wave_grad(vec2 p) { return -u_wave_amp * u_wave_k * sin(wave_phase(p)) * u_wave_dir; }
// Slope of the further components, each faded where a pixel (footprint dx, dy) spans a large
// part of its wavelength.
vec2 wave_grad_more(vec2 p, vec2 dx, vec2 dy) {
  vec2 g = vec2(0.0);
  for (int i = 0; i < u_wave_n; ++i) {
    vec2 kv = u_wave_c[i].xy;
    float aa = clamp(1.0 - (abs(dot(kv, dx)) + abs(dot(kv, dy))) / 2.0, 0.0, 1.0);
    g -= u_wave_c[i].w * sin(dot(kv, p) - u_wave_c[i].z) * kv * aa;
  }
  return g;
}

// Body-frame position: affine in p, so a vertex shader can pass it on as a varying (exact).
vec3 hull_body(vec3 p) { return u_hull_rot_t * (p - u_hull_pos); }
bool inside_hull_body(vec3 b) {
  if (u_hull_clip == 0) return false;
  if (b.z <= u_hull_zmin || b.z >= u_hull_zmax) return false;
  float s = (b.z - u_hull_zmin) / (u_hull_zmax - u_hull_zmin) * float(kProfile - 1);
  int i = int(floor(s));
  int j = min(i + 1, kProfile - 1);
  float r = mix(u_hull_profile[i], u_hull_profile[j], s - float(i));
  return length(b.xy) < r * 0.995;
}
bool inside_hull(vec3 p) { return inside_hull_body(hull_body(p)); }

// Kept cheap for llvmpipe: sqrt and products instead of pow where the exponent allows. The
// off-screen post-process evaluates the same sky and finish() on the CPU
// (engine/render/post_process.cpp): a change here goes there too (a test compares the two).
vec3 sky_color(vec3 dir) {
  float r = sqrt(abs(dir.z));
  // Below the horizon the deep colour sets in over the first 0.6 deg only: the sea there is
  // fogged to the horizon colour, and the last far-field ring, ~3000 m out, ends a fraction of
  // a pixel short of the horizon (a dark line when the deep colour began at once).
  vec3 c = dir.z >= 0.0 ? mix(kHorizon, kZenith, r)
                        : mix(kHorizon, kDeep, sqrt(r) * smoothstep(0.0, 0.01, -dir.z));
  float s = max(dot(dir, u_sun_dir), 0.0);
  float s4 = (s * s) * (s * s);
  c += kSun * (0.9 * smoothstep(0.9990, 0.9997, s) + 0.05 * s4 * s4 * s4);
  return c;
}

// Light from the sky dome and the sun for a surface with normal n.
vec3 ambient(vec3 n) { return mix(vec3(0.10, 0.12, 0.14), vec3(0.42, 0.50, 0.62), 0.5 + 0.5 * n.z); }

vec3 fog(vec3 c, vec3 p) {
  float d = length(p - u_eye) / u_fog_distance;
  float f = 1.0 - exp(-d * d);
  return mix(c, kHorizon, clamp(f, 0.0, 1.0));
}

vec4 finish(vec3 c, float alpha) {
  vec3 mapped = c / (1.0 + 0.25 * c);  // soft shoulder against clipping of highlights
  return vec4(sqrt(clamp(mapped, 0.0, 1.0)), alpha);  // display gamma 2
}
