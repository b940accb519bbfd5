// Table 1, steps 3, 4 and 6 (first half) for the bounding spheres meeting the water this
// step, exactly as sphere_contact.cpp applyImprints: for a vertex at distance rho from a
// sphere's centre, s = sqrt(max(r^2 - rho^2, 0)) and coverage a (1, or smooth over the soft
// edge); a dent (mode -1) takes y = cy - s where y < fixHeight, a bulge (+1) y = cy + s where
// y > fixHeight, and h[t] becomes h + a (y - h); the deepest dent wins, else the highest
// bulge, in list order. Output (imprint_prev.glsl finishes equation (3)):
//   r = the new h[t], g = the old h[t-1],
//   b = (1 + AF) p for the rest-based forms, or the final h[t-1] for `offset`,
//   a = 0 untouched, 1 rest-based (h[t-1] = (S h[t]) / 2 - b), 2 final (h[t-1] = b).
uniform sampler2D u_state;     // r = h[t], g = h[t-1]
uniform sampler2D u_fix;       // r = fixHeight
uniform float u_size;          // L, metres
uniform float u_spacing;       // L / (N - 1), computed on the CPU
uniform float u_invSoft;       // 1 / soft edge width (metres); 0 for a hard edge
uniform int u_form;            // AfForm: 0 offset, 1 push, 2 body, 3 share
uniform int u_count;
// per imprint: (x, y, z, r), (mode, AF, travel, rIn), (rIn^2, rOut^2, 1/(rOut^2 - rIn^2), 0)
uniform vec4 u_imprints[SUMYEON_IMPRINT_VEC4S];
out vec4 o_aux;



void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 state = texelFetch(u_state, p, 0).rg;
  float fix = texelFetch(u_fix, p, 0).r;
  float before = state.r;
  float wx = worldAt(p.x, u_size, u_spacing);
  float wz = worldAt(p.y, u_size, u_spacing);
  bool dent = false, bulge = false;
  vec3 dentW = vec3(0.0), bulgeW = vec3(0.0);  // value, AF, coverage * travel
  for (int k = 0; k < u_count; ++k) {
    vec4 sphere = u_imprints[SUMYEON_IMPRINT_STRIDE * k];
    vec4 more = u_imprints[SUMYEON_IMPRINT_STRIDE * k + 1];
    vec4 band = u_imprints[SUMYEON_IMPRINT_STRIDE * k + 2];
    float dx = wx - sphere.x, dz = wz - sphere.z;
    float d2 = exact(dx * dx) + exact(dz * dz);
    if (!(d2 < band.x)) continue;
    float r2 = exact(sphere.w * sphere.w);
    float s = sqrt(max(exact(r2 - d2), 0.0));
    float a = u_invSoft > 0.0 ? coverage(exact(exact(more.w - sqrt(d2)) * u_invSoft)) : 1.0;
    // Table 1, step 3: the sphere's surface meets fixHeight at this vertex.
    if (more.x < 0.0) {
      float y = sphere.y - s;
      float v = a >= 1.0 ? y : before + exact(a * exact(y - before));
      if (y < fix && (!dent || v < dentW.x)) { dent = true; dentW = vec3(v, more.y, exact(a * more.z)); }
    } else {
      float y = sphere.y + s;
      float v = a >= 1.0 ? y : before + exact(a * exact(y - before));
      if (y > fix && (!bulge || v > bulgeW.x)) { bulge = true; bulgeW = vec3(v, more.y, exact(a * more.z)); }
    }
  }
  if (!dent && !bulge) { o_aux = vec4(state, 0.0, 0.0); return; }
  vec3 w = dent ? dentW : bulgeW;
  float y = w.x, af = w.y;
  // Table 1, step 4: h[t] takes the sphere's shape; step 6, equation (3) (sphere_contact.h).
  if (u_form == 0) {
    o_aux = vec4(y, state.g, y - exact(af * exact(y - fix)), 2.0);
    return;
  }
  float push = 0.0;
  if (u_form == 1) {
    push = exact(y - before);
  } else if (u_form == 2) {
    float depth = abs(exact(y - fix));
    push = clamp(w.z, -depth, depth);
  } else {
    push = exact(0.5 * exact(y - fix));
  }
  o_aux = vec4(y, state.g, exact(exact(1.0 + af) * push), 1.0);
}
