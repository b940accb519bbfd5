// Compiled before every shader body (src/gpu/glsl_shared.h puts the version line, the
// precisions and the shared sizes SUMYEON_* above it). Helpers shared by several passes.

// NOTE: no `precise` in GLSL ES 3.00: a value passed through an integer XOR with a uniform
// the compiler cannot see through (always 0) is never fused into a multiply-add nor
// reassociated, so every product and sum rounds as the core's C++ does.
uniform uint u_zeroBits;
float exact(float v) { return uintBitsToFloat(floatBitsToUint(v) ^ u_zeroBits); }

// World x (or z) of vertex index i, as HeightField::worldX computes it: -L/2 + i * spacing.
float worldAt(int i, float size, float spacing) { return -0.5 * size + exact(float(i) * spacing); }

// Equation (1) at vertex p of the r channel of `field` (n x n), with the border clamped (the
// reflecting edge), in height_field.cpp's exact order: kernel 8 and 4 their own sums, 0 any
// 3x3 filter `w` (row-major C(i,j): each row's products left to right, then the rows).
float fieldAt(sampler2D field, int x, int y) { return texelFetch(field, ivec2(x, y), 0).r; }
float equationOne(sampler2D f, ivec2 p, int n, int kernel, float w[9]) {
  int l = max(p.x - 1, 0), r = min(p.x + 1, n - 1);
  int u = max(p.y - 1, 0), d = min(p.y + 1, n - 1);
  if (kernel == 0) {
    float up = exact(exact(exact(w[0] * fieldAt(f, l, u)) + exact(w[1] * fieldAt(f, p.x, u))) + exact(w[2] * fieldAt(f, r, u)));
    float mid = exact(exact(exact(w[3] * fieldAt(f, l, p.y)) + exact(w[4] * fieldAt(f, p.x, p.y))) + exact(w[5] * fieldAt(f, r, p.y)));
    float dn = exact(exact(exact(w[6] * fieldAt(f, l, d)) + exact(w[7] * fieldAt(f, p.x, d))) + exact(w[8] * fieldAt(f, r, d)));
    return exact(exact(up + mid) + dn);
  }
  if (kernel == 8) {
    float up = exact(exact(fieldAt(f, l, u) + fieldAt(f, p.x, u)) + fieldAt(f, r, u));
    float mid = exact(fieldAt(f, l, p.y) + fieldAt(f, r, p.y));
    float dn = exact(exact(fieldAt(f, l, d) + fieldAt(f, p.x, d)) + fieldAt(f, r, d));
    return 0.25 * exact(exact(up + mid) + dn);
  }
  return 0.5 * exact(exact(fieldAt(f, p.x, u) + fieldAt(f, p.x, d)) + exact(fieldAt(f, l, p.y) + fieldAt(f, r, p.y)));
}

// The soft footprint edge (sphere_contact.h smoothCoverage): 3u^2 - 2u^3 clamped to [0, 1].
float coverage(float u) {
  if (!(u > 0.0)) return 0.0;
  if (u >= 1.0) return 1.0;
  return exact(exact(u * u) * exact(3.0 - exact(2.0 * u)));
}

// The sky map's texture coordinates for a direction (equirectangular).
vec2 skyUv(vec3 d) { return vec2(atan(d.x, d.z) / 6.2831853 + 0.5, asin(clamp(d.y, -1.0, 1.0)) / 3.1415927 + 0.5); }

// The soft tone map of every lit surface.
vec3 toneMap(vec3 color) { return 1.0 - exp(-1.2 * color); }
