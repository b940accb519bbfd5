// Table 1, step 1: where a body first touches the water, fixHeight <- h[t] inside its disc
// (sphere_contact.cpp applyCaptures). Reads fixHeight and writes the other fix target.
uniform sampler2D u_state;   // r = h[t]
uniform sampler2D u_fix;     // r = fixHeight
uniform float u_size;        // L, metres
uniform float u_spacing;     // L / (N - 1), computed on the CPU
uniform int u_count;
uniform vec4 u_disks[SUMYEON_DISKS];    // x, z, radius, unused
out vec4 o_fix;


void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  // World position as HeightField::worldX computes it.
  float wx = worldAt(p.x, u_size, u_spacing);
  float wz = worldAt(p.y, u_size, u_spacing);
  float fix = texelFetch(u_fix, p, 0).r;
  for (int k = 0; k < u_count; ++k) {
    vec4 disk = u_disks[k];
    float dx = wx - disk.x, dz = wz - disk.y;
    if (exact(dx * dx) + exact(dz * dz) <= exact(disk.z * disk.z)) fix = texelFetch(u_state, p, 0).r;
  }
  o_fix = vec4(fix, 0.0, 0.0, 0.0);
}
