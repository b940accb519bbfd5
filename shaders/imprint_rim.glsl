// What the spheres pushed aside goes to the rim around them (sphere_contact.cpp
// applyImprints, rimWeightAt): with dC, dP the imprint's total change of h[t] and h[t-1],
//   h[t] += (-(dC * 1/W)) w,   h[t-1] += (-(dP * 1/W)) w,
// w = max over imprints of 16 (q (1 - q))^2, q = (rho^2 - rIn^2) / (rOut^2 - rIn^2), times
// every imprint's mask smoothstep(4 q) (0 inside a footprint).
uniform sampler2D u_state;   // after the imprint
uniform sampler2D u_total;   // (0, 0): dC, dP
uniform float u_size;
uniform float u_spacing;
uniform float u_invWeight;   // 1 / W, W the sum of the rim weights (CPU)
uniform int u_count;
uniform vec4 u_imprints[SUMYEON_IMPRINT_VEC4S];  // as imprint.glsl
out vec4 o_state;



void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 state = texelFetch(u_state, p, 0).rg;
  float wx = worldAt(p.x, u_size, u_spacing);
  float wz = worldAt(p.y, u_size, u_spacing);
  float w = 0.0, mask = 1.0;
  for (int k = 0; k < u_count; ++k) {
    vec4 sphere = u_imprints[SUMYEON_IMPRINT_STRIDE * k];
    vec4 band = u_imprints[SUMYEON_IMPRINT_STRIDE * k + 2];
    float dx = wx - sphere.x, dz = wz - sphere.z;
    float d2 = exact(dx * dx) + exact(dz * dz);
    if (!(d2 < band.y)) continue;
    float q = exact(exact(d2 - band.x) * band.z);
    if (!(q > 0.0)) { o_state = vec4(state, 0.0, 0.0); return; }
    float b = exact(q * exact(1.0 - q));
    w = max(w, exact(16.0 * exact(b * b)));
    mask = exact(mask * coverage(exact(4.0 * q)));
  }
  w = exact(w * mask);
  if (!(w > 0.0)) { o_state = vec4(state, 0.0, 0.0); return; }
  vec2 total = texelFetch(u_total, ivec2(0, 0), 0).rg;
  float kC = -exact(total.r * u_invWeight);
  float kP = -exact(total.g * u_invWeight);
  o_state = vec4(state.r + exact(kC * w), state.g + exact(kP * w), 0.0, 0.0);
}
