// Compiled before every shader body (src/gpu/glsl_shared.h puts the version line, the
// precisions and the shared sizes SUMYEON_* above it). Helpers shared by several passes.

// NOTE: no `precise` in GLSL ES 3.00: a value passed through an integer XOR with a uniform
// the compiler cannot see through (always 0) is never fused into a multiply-add nor
// reassociated, so every product and sum rounds as the core's C++ does.
uniform uint u_zeroBits;
float exact(float v) { return uintBitsToFloat(floatBitsToUint(v) ^ u_zeroBits); }

// World x (or z) of vertex index i, as HeightField::worldX computes it: -L/2 + i * spacing.
float worldAt(int i, float size, float spacing) { return -0.5 * size + exact(float(i) * spacing); }

// The sky map's texture coordinates for a direction (equirectangular).
vec2 skyUv(vec3 d) { return vec2(atan(d.x, d.z) / 6.2831853 + 0.5, asin(clamp(d.y, -1.0, 1.0)) / 3.1415927 + 0.5); }

// The soft tone map of every lit surface.
vec3 toneMap(vec3 color) { return 1.0 - exp(-1.2 * color); }
