// Table 1, step 6 (second half): equation (3)'s h[t-1] where imprint.glsl changed a vertex,
// from the rest state (S h[t]) / 2 of the new h[t] (sphere_contact.cpp applyImprints):
//   flag 1: h[t-1] = (S h[t]) / 2 - b;   flag 2: h[t-1] = b;   flag 0: unchanged.
// In: the imprint's aux texel (r = new h[t], g = old h[t-1], b, a = flag); out: r, g state.
uniform sampler2D u_aux;
uniform int u_n;
uniform int u_kernel;        // 8 or 4 neighbours
out vec4 o_state;

float h(int x, int y) { return texelFetch(u_aux, ivec2(x, y), 0).r; }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 aux = texelFetch(u_aux, p, 0);
  if (aux.a == 0.0) { o_state = vec4(aux.rg, 0.0, 0.0); return; }
  if (aux.a == 2.0) { o_state = vec4(aux.r, aux.b, 0.0, 0.0); return; }
  int l = max(p.x - 1, 0), r = min(p.x + 1, u_n - 1);
  int u = max(p.y - 1, 0), d = min(p.y + 1, u_n - 1);
  float temp;  // equation (1) on the new h[t], in height_field.cpp's order (sum8 / sum4)
  if (u_kernel == 8) {
    float up = exact(exact(h(l, u) + h(p.x, u)) + h(r, u));
    float mid = exact(h(l, p.y) + h(r, p.y));
    float dn = exact(exact(h(l, d) + h(p.x, d)) + h(r, d));
    temp = 0.25 * exact(exact(up + mid) + dn);
  } else {
    temp = 0.5 * exact(exact(h(p.x, u) + h(p.x, d)) + exact(h(l, p.y) + h(r, p.y)));
  }
  o_state = vec4(aux.r, exact(0.5 * temp) - aux.b, 0.0, 0.0);
}
