// Table 1, step 6 (second half): equation (3)'s h[t-1] where imprint.glsl changed a vertex,
// from the rest state (S h[t]) / 2 of the new h[t] (sphere_contact.cpp applyImprints):
//   flag 1: h[t-1] = (S h[t]) / 2 - b;   flag 2: h[t-1] = b;   flag 0: unchanged.
// In: the imprint's aux texel (r = new h[t], g = old h[t-1], b, a = flag); out: r, g state.
uniform sampler2D u_aux;
uniform int u_n;
uniform int u_kernel;        // 8 or 4 neighbours, 0 for the general filter u_weights
uniform float u_weights[9];  // C(i,j) row-major (filter.h), for u_kernel 0
out vec4 o_state;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 aux = texelFetch(u_aux, p, 0);
  if (aux.a == 0.0) { o_state = vec4(aux.rg, 0.0, 0.0); return; }
  if (aux.a == 2.0) { o_state = vec4(aux.r, aux.b, 0.0, 0.0); return; }
  // Equation (1) on the new h[t] (prelude.glsl), in height_field.cpp's order.
  float temp = equationOne(u_aux, p, u_n, u_kernel, u_weights);
  o_state = vec4(aux.r, exact(0.5 * temp) - aux.b, 0.0, 0.0);
}
