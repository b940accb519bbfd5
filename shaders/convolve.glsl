// Step 8 of Table 1, equations (1) and (2) on every vertex, with the absorbing band's
// friction b (height_field.h; b = 1 outside the band, where this is exactly equation 2):
//   temp = sum C(i,j) h[t](x+i, y+j)                               (1)
//   h[t+1] = Dp * (b * temp - (2b - 1) * h[t-1]),  b = b(y) * b(x)   (2)
// State texel in and out: r = h[t], g = h[t-1]; the output holds (h[t+1], h[t]), so the
// ping-pong swap is the "update after all vertices are done" of section III.1.
uniform sampler2D u_state;
uniform int u_n;
uniform int u_kernel;        // 8 or 4 neighbours, 0 for the general filter u_weights
uniform float u_weights[9];  // C(i,j) row-major (filter.h), for u_kernel 0
uniform float u_damping;     // paper: Dp
uniform int u_spongeWidth;   // cells; 0 for the reflecting border
uniform vec4 u_sponge[SUMYEON_SPONGE_VEC4S];   // spongeProfile()[d] (the friction b) for d < u_spongeWidth
out vec4 o_state;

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
  float b = spongeAt(p.y) * spongeAt(p.x);
  float next = u_damping * (exact(b * temp) - exact((2.0 * b - 1.0) * here.g));  // equation (2)
  // The flush (height_field.h kFlushHeight, 2^-64): |h[t+1]| below it is stored as exactly +0,
  // as the CPU does, so no height is ever subnormal and both paths keep the same bits.
  if (abs(next) < SUMYEON_FLUSH_HEIGHT) next = 0.0;
  o_state = vec4(next, here.r, 0.0, 0.0);
}
