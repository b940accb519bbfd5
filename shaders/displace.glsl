// The floaters' pressure (core/float_pressure.h): h[t] and h[t-1] plus u_sign times D, the
// hull's immersed shape, exactly as float_pressure.cpp's displacementAt: under each sphere
// y = (cy - L) - s - (gx dx + gz dz) where y < 0, times the soft-edge coverage; a body's
// deepest, the bodies' sum. One batch of spheres a pass; vertices outside u_box are copied.
uniform sampler2D u_state;   // r = h[t], g = h[t-1]
uniform float u_size;        // L, metres
uniform float u_spacing;     // L / (N - 1), computed on the CPU
uniform float u_invSoft;     // 1 / soft edge width (metres); 0 for a hard edge
uniform float u_sign;        // -1 before equation (2), +1 after
uniform ivec4 u_box;         // c0, c1, r0, r1: the batch's footprints
uniform int u_count;
// per sphere: (x, z, r, cy - L), (gx, gz, rIn, body id)
uniform vec4 u_spheres[SUMYEON_DISPLACE_VEC4S];
out vec4 o_state;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 state = texelFetch(u_state, p, 0).rg;
  if (p.x < u_box.x || p.x > u_box.y || p.y < u_box.z || p.y > u_box.w) { o_state = vec4(state, 0.0, 0.0); return; }
  float wx = worldAt(p.x, u_size, u_spacing);
  float wz = worldAt(p.y, u_size, u_spacing);
  float sum = 0.0, least = 0.0;
  for (int k = 0; k < u_count; ++k) {
    vec4 m = u_spheres[2 * k];
    vec4 more = u_spheres[2 * k + 1];
    if (k > 0 && more.w != u_spheres[2 * k - 1].w) {
      sum = sum + least;
      least = 0.0;
    }
    float dx = wx - m.x, dz = wz - m.y;
    float d2 = exact(dx * dx) + exact(dz * dz);
    if (!(d2 < exact(more.z * more.z))) continue;
    float s = sqrt(max(exact(m.z * m.z) - d2, 0.0));
    float y = exact(m.w - s) - exact(exact(more.x * dx) + exact(more.y * dz));
    if (!(y < 0.0)) continue;
    float a = u_invSoft > 0.0 ? coverage(exact(exact(more.z - sqrt(d2)) * u_invSoft)) : 1.0;
    least = min(least, a >= 1.0 ? y : exact(a * y));
  }
  float d = exact(u_sign * (sum + least));
  o_state = vec4(state.r + d, state.g + d, 0.0, 0.0);
}
