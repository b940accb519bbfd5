// Table 1, step 6 (second half): equation (3)'s h[t-1] where imprint.glsl changed a vertex,
// from the rest state (S h[t]) / 2 of the new h[t] (sphere_contact.cpp applyImprints):
//   flag 1: h[t-1] = (S h[t]) / 2 - b;   flag 2: h[t-1] = b;   flag 0: unchanged.
// In: the imprint's aux texel (r = new h[t], g = old h[t-1], b, a = flag); out: r, g state.
uniform sampler2D u_aux;
uniform int u_n;
uniform int u_kernel;        // 8 or 4 neighbours, 0 for the general filter u_weights
uniform float u_weights[9];  // C(i,j) row-major (filter.h), for u_kernel 0
out vec4 o_state;

float h(int x, int y) { return texelFetch(u_aux, ivec2(x, y), 0).r; }

// Any 3x3 filter (u_kernel 0): each row's three products left to right, then the rows,
// ((up + mid) + down), as height_field.cpp's sumGeneral; every product and sum through exact().
float sumGeneral(int l, int x, int r, int u, int y, int d) {
  float up = exact(exact(exact(u_weights[0] * h(l, u)) + exact(u_weights[1] * h(x, u))) + exact(u_weights[2] * h(r, u)));
  float mid = exact(exact(exact(u_weights[3] * h(l, y)) + exact(u_weights[4] * h(x, y))) + exact(u_weights[5] * h(r, y)));
  float dn = exact(exact(exact(u_weights[6] * h(l, d)) + exact(u_weights[7] * h(x, d))) + exact(u_weights[8] * h(r, d)));
  return exact(exact(up + mid) + dn);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 aux = texelFetch(u_aux, p, 0);
  if (aux.a == 0.0) { o_state = vec4(aux.rg, 0.0, 0.0); return; }
  if (aux.a == 2.0) { o_state = vec4(aux.r, aux.b, 0.0, 0.0); return; }
  int l = max(p.x - 1, 0), r = min(p.x + 1, u_n - 1);
  int u = max(p.y - 1, 0), d = min(p.y + 1, u_n - 1);
  float temp;  // equation (1) on the new h[t], in height_field.cpp's order (sum8 / sum4)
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
  o_state = vec4(aux.r, exact(0.5 * temp) - aux.b, 0.0, 0.0);
}
