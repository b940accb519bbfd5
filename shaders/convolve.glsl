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

// NOTE: shader compilers (Mesa's among them) reassociate float additions; exact()
// (shaders/prelude.glsl) pins the order that height_field.cpp uses, so both paths round alike.
float h(int x, int y) { return texelFetch(u_state, ivec2(x, y), 0).r; }

// Any 3x3 filter (u_kernel 0): each row's three products left to right, then the rows,
// ((up + mid) + down), as height_field.cpp's sumGeneral; every product and sum through exact().
float sumGeneral(int l, int x, int r, int u, int y, int d) {
  float up = exact(exact(exact(u_weights[0] * h(l, u)) + exact(u_weights[1] * h(x, u))) + exact(u_weights[2] * h(r, u)));
  float mid = exact(exact(exact(u_weights[3] * h(l, y)) + exact(u_weights[4] * h(x, y))) + exact(u_weights[5] * h(r, y)));
  float dn = exact(exact(exact(u_weights[6] * h(l, d)) + exact(u_weights[7] * h(x, d))) + exact(u_weights[8] * h(r, d)));
  return exact(exact(up + mid) + dn);
}

// NOTE: the profile values come from the CPU's spongeProfile(), so both paths multiply by
// the very same floats (no shader-side division or fused multiply-add can differ).
float spongeAt(int i) {
  int d = min(i, u_n - 1 - i);
  if (d >= u_spongeWidth) return 1.0;
  return u_sponge[d / 4][d % 4];
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  // The border reflects by clamping, as HeightField::step does.
  int l = max(p.x - 1, 0), r = min(p.x + 1, u_n - 1);
  int u = max(p.y - 1, 0), d = min(p.y + 1, u_n - 1);
  vec2 here = texelFetch(u_state, p, 0).rg;
  float temp;  // equation (1)
  // NOTE: the sums keep height_field.cpp's order exactly (sum8 / sum4) so they round alike.
  if (u_kernel == 0) {
    temp = sumGeneral(l, p.x, r, u, p.y, d);
  } else if (u_kernel == 8) {
    float up = exact(exact(h(l, u) + h(p.x, u)) + h(r, u));
    float mid = exact(h(l, p.y) + h(r, p.y));
    float dn = exact(exact(h(l, d) + h(p.x, d)) + h(r, d));
    temp = 0.25 * exact(exact(up + mid) + dn);
  } else {
    temp = 0.5 * exact(exact(h(p.x, u) + h(p.x, d)) + exact(h(l, p.y) + h(r, p.y)));
  }
  float b = spongeAt(p.y) * spongeAt(p.x);
  float next = u_damping * (exact(b * temp) - exact((2.0 * b - 1.0) * here.g));  // equation (2)
  o_state = vec4(next, here.r, 0.0, 0.0);
}
