// Post-process anti-aliasing of the finished scene (before the HUD), in the spirit of FXAA's
// low-cost variant: an edge pixel (luma contrast to its four axis neighbours above a threshold)
// is averaged with its two neighbours along the edge - east and west for a mostly horizontal
// edge, north and south for a mostly vertical one - which softens the stair steps; flat regions
// pass unchanged. Five texel fetches: it came closer to a 16-sample reference than the earlier
// seven-fetch filter that also blended along diagonals (docs/validation.md, "Renderer and
// capture"). Texel fetches only: on llvmpipe a bilinear tap costs as much as the rest of the
// filter. The scene texture has the sky missing (alpha = coverage, see renderer.hpp): it is put
// under every tap, so the sky needs no pass of its own. Off-screen the same filter runs on the CPU
// (engine/render/post_process.cpp).
uniform sampler2D u_scene;
uniform vec2 u_texel;  // 1 / size
in vec3 v_ray;
vec3 g_sky;  // the sky behind this pixel (finished colour)

// A scene texel (premultiplied, alpha = coverage) with the sky put under it.
vec4 at(ivec2 p) {
  vec4 t = texelFetch(u_scene, clamp(p, ivec2(0), textureSize(u_scene, 0) - 1), 0);
  return vec4(t.rgb + (1.0 - t.a) * g_sky, 1.0);
}
out vec4 frag;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main() {
  ivec2 ip = ivec2(gl_FragCoord.xy);
  g_sky = finish(sky_color(normalize(v_ray)), 1.0).rgb;
  vec4 m = at(ip);
  vec3 cn = at(ip + ivec2(0, 1)).rgb, cs = at(ip + ivec2(0, -1)).rgb;
  vec3 ce = at(ip + ivec2(1, 0)).rgb, cw = at(ip + ivec2(-1, 0)).rgb;
  float lm = luma(m.rgb), ln = luma(cn), ls = luma(cs), le = luma(ce), lw = luma(cw);
  float lo = min(lm, min(min(ln, ls), min(le, lw)));
  float hi = max(lm, max(max(ln, ls), max(le, lw)));
  // Contrast running north-south: a horizontal edge, smoothed along it (east-west).
  vec3 along = abs(ln - ls) >= abs(le - lw) ? ce + cw : cn + cs;
  vec3 a = 0.5 * m.rgb + 0.25 * along;
  float edge = step(max(0.05, 0.12 * hi), hi - lo);
  frag = vec4(mix(m.rgb, a, edge), m.a);
}
