// Sky gradient with sun above the horizon, deep sea colour below (seen through the water).
in vec3 v_ray;
out vec4 frag;
void main() { frag = finish(sky_color(normalize(v_ray)), 1.0); }
