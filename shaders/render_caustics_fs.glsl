// The caustics pass: each triangle of refracted light spreads the sunlight that fell on its
// area at the surface over its area on the floor, so the floor's brightness is the ratio
// (flat water: 1). Both areas from screen-space derivatives; blended additively, so folds
// (several triangles over one texel) add up.
in vec2 v_before;
in vec2 v_after;

uniform float u_encode;  // 1 for a float texture, 1/4 for RGBA8 (brightness up to 4)

out vec4 o_color;

float area(vec2 dx, vec2 dy) { return abs(dx.x * dy.y - dx.y * dy.x); }

void main() {
  float before = area(dFdx(v_before), dFdy(v_before));
  float after = area(dFdx(v_after), dFdy(v_after));
  // NOTE: a nearly degenerate triangle covers at most a texel or two: capped, not infinite.
  float brightness = after > 0.0 ? min(before / after, 64.0) : 0.0;
  o_color = vec4(brightness * u_encode, 0.0, 0.0, 1.0);
}
