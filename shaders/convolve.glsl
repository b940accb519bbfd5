// Step 8 of Table 1, equations (1) and (2) on every vertex, with the absorbing band's
// friction b (height_field.h; b = 1 outside the band, where this is exactly equation 2):
//   temp = sum C(i,j) h[t](x+i, y+j)                               (1)
//   h[t+1] = Dp * (b * temp - (2b - 1) * h[t-1]),  b = b(y) * b(x)   (2)
// State texel in and out: r = h[t], g = h[t-1]; the output holds (h[t+1], h[t]), so the
// ping-pong swap is the "update after all vertices are done" of section III.1.
// Built a second time with SUMYEON_LAB defined (gpu_water.cpp) for the wave lab (wave_lab.h),
// in HeightField::step's order: temp's spread scaled by s^2, equation (2), the flush, a wall
// cell 0, then each source's blend. Without it the program is the paper's step alone.
uniform sampler2D u_state;
uniform int u_n;
uniform int u_kernel;        // 8 or 4 neighbours, 0 for the general filter u_weights
uniform float u_weights[9];  // C(i,j) row-major (filter.h), for u_kernel 0
uniform float u_damping;     // paper: Dp
uniform int u_spongeWidth;   // cells; 0 for the reflecting border
uniform vec4 u_sponge[SUMYEON_SPONGE_VEC4S];   // spongeProfile()[d] (the friction b) for d < u_spongeWidth
out vec4 o_state;

#ifdef SUMYEON_LAB
uniform sampler2D u_lab;     // RG32F: r = s^2 (1 outside every medium), g = 1 in a wall
uniform int u_labField;      // 1: u_lab holds the lab's field; 0: none (sources only)
uniform int u_driveCount;    // the drives this step, in the CPU's order
uniform vec4 u_drivePoints[SUMYEON_MAX_SOURCES];  // cx, cz, ex, ez (cells)
uniform vec4 u_driveValues[SUMYEON_MAX_SOURCES];  // segment (0 or 1), v, driveInvLength2(), 0

// wave_lab.cpp driveDistance2 and sourceWeight, operation for operation (no division: the
// CPU's reciprocals come in as they are).
float driveDistance2(int k, float x, float y) {
  vec4 d = u_drivePoints[k];
  if (u_driveValues[k].x == 0.0) {
    float dx = x - d.x, dy = y - d.y;
    return exact(exact(dx * dx) + exact(dy * dy));
  }
  float ux = d.z - d.x, uy = d.w - d.y;
  float along = exact(exact((x - d.x) * ux) + exact((y - d.y) * uy));
  float u = min(max(exact(along * u_driveValues[k].z), 0.0), 1.0);
  float dx = x - exact(d.x + exact(u * ux)), dy = y - exact(d.y + exact(u * uy));
  return exact(exact(dx * dx) + exact(dy * dy));
}
float sourceWeight(float d2) {
  if (!(d2 < SUMYEON_SOURCE_R2)) return 0.0;
  float u = 1.0 - exact(d2 * SUMYEON_SOURCE_INV_R2);
  return exact(u * u);
}
#endif

// NOTE: the profile values come from the CPU's spongeProfile(), so both paths multiply by
// the very same floats (no shader-side division or fused multiply-add can differ).
float spongeAt(int i) {
  int d = min(i, u_n - 1 - i);
  if (d >= u_spongeWidth) return 1.0;
  return u_sponge[d / 4][d % 4];
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 here = texelFetch(u_state, p, 0).rg;
  // Equation (1) (prelude.glsl): the border reflects by clamping, and the sums keep
  // height_field.cpp's order exactly, so both paths round alike.
  float temp = equationOne(u_state, p, u_n, u_kernel, u_weights);
#ifdef SUMYEON_LAB
  // The medium's speed: temp = 2 h + s^2 (temp - 2 h), temp itself where s^2 = 1.
  vec2 lab = u_labField == 1 ? texelFetch(u_lab, p, 0).rg : vec2(1.0, 0.0);
  if (lab.r != 1.0) {
    float two = 2.0 * here.r;
    temp = exact(two + exact(lab.r * exact(temp - two)));
  }
#endif
  float b = spongeAt(p.y) * spongeAt(p.x);
  float next = u_damping * (exact(b * temp) - exact((2.0 * b - 1.0) * here.g));  // equation (2)
  // The flush (height_field.h kFlushHeight, 2^-64): |h[t+1]| below it is stored as exactly +0,
  // as the CPU does, so no height is ever subnormal and both paths keep the same bits.
  if (abs(next) < SUMYEON_FLUSH_HEIGHT) next = 0.0;
#ifdef SUMYEON_LAB
  if (lab.g != 0.0) next = 0.0;  // a wall holds the water at rest
  // The sources, in order: h = h (1 - g) + g v (applyDrives).
  for (int k = 0; k < u_driveCount; ++k) {
    float g = sourceWeight(driveDistance2(k, float(p.x), float(p.y)));
    if (g != 0.0) next = exact(exact(next * exact(1.0 - g)) + exact(g * u_driveValues[k].y));
  }
#endif
  o_state = vec4(next, here.r, 0.0, 0.0);
}
