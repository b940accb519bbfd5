// Spray droplets as points whose size follows their distance, like spheres would. A droplet
// smaller than MIN_PIXELS is drawn that big and fainter (the same light over its area), so
// no droplet is a one- or two-pixel square.
layout(location = 0) in vec4 a_drop;  // xyz: position (m), w: radius (m)

uniform mat4 u_viewProj;
uniform float u_pixelsPerMetre;  // at unit distance

out float v_pixels;  // the point's side, pixels
out float v_fade;    // the droplet's share of that point's disc

const float MIN_PIXELS = 3.0, MAX_PIXELS = 32.0;

void main() {
  gl_Position = u_viewProj * vec4(a_drop.xyz, 1.0);
  float size = 2.0 * a_drop.w * u_pixelsPerMetre / max(gl_Position.w, 1e-3);
  v_pixels = clamp(size, MIN_PIXELS, MAX_PIXELS);
  v_fade = clamp(size / MIN_PIXELS, 0.0, 1.0);
  v_fade *= v_fade;
  gl_PointSize = v_pixels;
}
