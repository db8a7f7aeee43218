// Post-process anti-aliasing of the finished scene (before the HUD), in the spirit of FXAA's
// low-cost variant: the edge direction comes from the luma of the four diagonal neighbours, and
// an edge pixel (local luma contrast above a threshold) is averaged with its two neighbours along
// the edge (horizontal, vertical or diagonal), which softens the stair steps; flat regions pass
// unchanged. Texel fetches only: on llvmpipe a bilinear tap costs as much as the rest of the
// filter. The scene texture has the sky missing (alpha = coverage, see renderer.hpp): it is put
// under every tap, so the sky needs no pass of its own.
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
  float lm = luma(m.rgb);
  float nw = luma(at(ip + ivec2(-1, 1)).rgb);
  float ne = luma(at(ip + ivec2(1, 1)).rgb);
  float sw = luma(at(ip + ivec2(-1, -1)).rgb);
  float se = luma(at(ip + ivec2(1, -1)).rgb);
  float lo = min(lm, min(min(nw, ne), min(sw, se)));
  float hi = max(lm, max(max(nw, ne), max(sw, se)));
  vec2 dir = vec2(-((nw + ne) - (sw + se)), (nw + sw) - (ne + se));
  // The neighbour pair along the edge (one of the four directions through the pixel).
  vec2 ad = abs(dir);
  ivec2 along = ivec2(ad.x > 0.4142 * ad.y ? sign(dir.x) : 0.0,
                     ad.y > 0.4142 * ad.x ? sign(dir.y) : 0.0);
  vec3 a = 0.5 * m.rgb + 0.25 * (at(ip + along).rgb + at(ip - along).rgb);
  float edge = step(max(0.05, 0.12 * hi), hi - lo);
  frag = vec4(mix(m.rgb, a, edge), m.a);
}
