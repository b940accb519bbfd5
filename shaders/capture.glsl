// Table 1, step 1: where a body first touches the water, fixHeight <- h[t] inside its disc
// (sphere_contact.cpp applyCaptures). Reads fixHeight and writes the other fix target.
uniform sampler2D u_state;   // r = h[t]
uniform sampler2D u_fix;     // r = fixHeight
uniform float u_size;        // L, metres
uniform float u_spacing;     // L / (N - 1), computed on the CPU
uniform int u_count;
uniform uint u_zeroBits;      // always 0: see exact()
uniform vec4 u_disks[16];    // x, z, radius, unused
out vec4 o_fix;

// NOTE: no `precise` in GLSL ES 3.00: a value passed through an integer XOR with a uniform
// the compiler cannot see through is never fused into a multiply-add nor reassociated, so
// every product and sum below rounds as in sphere_contact.cpp.
float exact(float v) { return uintBitsToFloat(floatBitsToUint(v) ^ u_zeroBits); }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  // World position as HeightField::worldX computes it.
  float wx = -0.5 * u_size + exact(float(p.x) * u_spacing);
  float wz = -0.5 * u_size + exact(float(p.y) * u_spacing);
  float fix = texelFetch(u_fix, p, 0).r;
  for (int k = 0; k < u_count; ++k) {
    vec4 disk = u_disks[k];
    float dx = wx - disk.x, dz = wz - disk.y;
    if (exact(dx * dx) + exact(dz * dz) <= exact(disk.z * disk.z)) fix = texelFetch(u_state, p, 0).r;
  }
  o_fix = vec4(fix, 0.0, 0.0, 0.0);
}
