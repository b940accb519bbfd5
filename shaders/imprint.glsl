// Table 1, steps 3, 4 and 6 for the bounding spheres meeting the water this step, exactly as
// sphere_contact.cpp applyImprints: for a vertex under a sphere, s = sqrt(r^2 - d^2);
// a dent (mode -1) puts y = cy - s where y < fixHeight, a bulge (+1) y = cy + s where
// y > fixHeight; the deepest dent wins, else the highest bulge, in list order.
uniform sampler2D u_state;     // r = h[t], g = h[t-1]
uniform sampler2D u_fix;       // r = fixHeight
uniform float u_size;          // L, metres
uniform float u_spacing;       // L / (N - 1), computed on the CPU
uniform int u_count;
uniform uint u_zeroBits;        // always 0: see exact()
uniform vec4 u_imprints[128];  // per imprint: (x, y, z, r), (mode, AF, unused, unused)
out vec4 o_state;

// NOTE: no `precise` in GLSL ES 3.00: a value passed through an integer XOR with a uniform
// the compiler cannot see through is never fused into a multiply-add nor reassociated, so
// every product and sum below rounds as in sphere_contact.cpp.
float exact(float v) { return uintBitsToFloat(floatBitsToUint(v) ^ u_zeroBits); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 state = texelFetch(u_state, p, 0).rg;
  float fix = texelFetch(u_fix, p, 0).r;
  float wx = -0.5 * u_size + exact(float(p.x) * u_spacing);
  float wz = -0.5 * u_size + exact(float(p.y) * u_spacing);
  bool dent = false, bulge = false;
  float dentY = 0.0, dentAf = 0.0, bulgeY = 0.0, bulgeAf = 0.0;
  for (int k = 0; k < u_count; ++k) {
    vec4 sphere = u_imprints[2 * k];
    vec2 modeAf = u_imprints[2 * k + 1].xy;
    float dx = wx - sphere.x, dz = wz - sphere.z;
    float d2 = exact(dx * dx) + exact(dz * dz);
    float r2 = exact(sphere.w * sphere.w);
    if (!(d2 < r2)) continue;
    float s = sqrt(exact(r2 - d2));
    // Table 1, step 3: the sphere's surface meets fixHeight at this vertex.
    if (modeAf.x < 0.0) {
      float y = sphere.y - s;
      if (y < fix && (!dent || y < dentY)) { dent = true; dentY = y; dentAf = modeAf.y; }
    } else {
      float y = sphere.y + s;
      if (y > fix && (!bulge || y > bulgeY)) { bulge = true; bulgeY = y; bulgeAf = modeAf.y; }
    }
  }
  if (!dent && !bulge) { o_state = vec4(state, 0.0, 0.0); return; }
  float y = dent ? dentY : bulgeY;
  float af = dent ? dentAf : bulgeAf;
  // Table 1, step 4: h[t] takes the sphere's shape; step 6, equation (3):
  // h[t-1] = h[t] - AF * (h[t] - fixHeight).
  o_state = vec4(y, y - exact(af * exact(y - fix)), 0.0, 0.0);
}
