// Post-process anti-aliasing of the finished scene (before the HUD), in the spirit of FXAA's
// low-cost variant: the edge direction comes from the luma of the four diagonal neighbours, and
// the pixel becomes the average of bilinear samples along that edge (two taps near the pixel,
// two further out); the wider average is kept unless it leaves the local luma range (then it
// would bleed across a second edge). Flat regions (small local contrast) pass unchanged.
uniform sampler2D u_scene;
uniform vec2 u_texel;  // 1 / size
out vec4 frag;

float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }

void main() {
  vec2 uv = gl_FragCoord.xy * u_texel;
  ivec2 ip = ivec2(gl_FragCoord.xy);
  vec4 m = texelFetch(u_scene, ip, 0);
  float lm = luma(m.rgb);
  float nw = luma(texelFetchOffset(u_scene, ip, 0, ivec2(-1, 1)).rgb);
  float ne = luma(texelFetchOffset(u_scene, ip, 0, ivec2(1, 1)).rgb);
  float sw = luma(texelFetchOffset(u_scene, ip, 0, ivec2(-1, -1)).rgb);
  float se = luma(texelFetchOffset(u_scene, ip, 0, ivec2(1, -1)).rgb);
  float lo = min(lm, min(min(nw, ne), min(sw, se)));
  float hi = max(lm, max(max(nw, ne), max(sw, se)));
  vec2 dir = vec2(-((nw + ne) - (sw + se)), (nw + sw) - (ne + se));
  // The neighbour pair along the edge (one of the four directions through the pixel).
  vec2 ad = abs(dir);
  ivec2 along = ivec2(ad.x > 0.4142 * ad.y ? sign(dir.x) : 0.0, ad.y > 0.4142 * ad.x ? sign(dir.y) : 0.0);
  vec3 a = 0.5 * m.rgb + 0.25 * (texelFetch(u_scene, ip + along, 0).rgb +
                                 texelFetch(u_scene, ip - along, 0).rgb);
  // Flat regions (small local contrast) keep their pixel.
  float edge = step(max(0.05, 0.12 * hi), hi - lo);
  frag = vec4(mix(m.rgb, a, edge), m.a);
}
