// Compiled before every shader body (src/gpu/glsl_shared.h puts the version line, the
// precisions and the shared sizes SUMYEON_* above it). Helpers shared by several passes.

// NOTE: no `precise` in GLSL ES 3.00: a value passed through an integer XOR with a uniform
// the compiler cannot see through (always 0) is never fused into a multiply-add nor
// reassociated, so every product and sum rounds as the core's C++ does.
uniform uint u_zeroBits;
float exact(float v) { return uintBitsToFloat(floatBitsToUint(v) ^ u_zeroBits); }

// World x (or z) of vertex index i, as core/grid_coords.h vertexAt computes it: -L/2 + i * spacing
// (SUMYEON_GRID_ORIGIN is its kGridOrigin, -1/2). No other shader maps a vertex to metres.
float worldAt(int i, float size, float spacing) { return SUMYEON_GRID_ORIGIN * size + exact(float(i) * spacing); }
// The inverse, as grid_coords.h gridCoord: the fractional vertex index of world x, not clamped.
float gridCoord(float x, float size, float spacing) { return (x - SUMYEON_GRID_ORIGIN * size) / spacing; }
// The drawing's form of the same rule, by texture coordinate (uv in [0, 1]^2 over the square,
// vertex i of n at i / (n - 1)): the point in metres, and the fractional vertex of world xz on
// a grid of `cells` cells a side (grid_coords.h gridCoordLine, in floats).
vec2 worldOfUv(vec2 uv, float size) { return (uv + SUMYEON_GRID_ORIGIN) * size; }
vec2 gridOfWorld(vec2 xz, float size, vec2 cells) { return (xz / size - SUMYEON_GRID_ORIGIN) * cells; }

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

// --- Drawing: the water's heights, the pool's tiles, the caustics and the water's colour ---

// Water's refractive index (air 1): refract(d, n, 1.0 / WATER_IOR) enters the water.
const float WATER_IOR = 1.333;

// h[t] at texel p of a height texture (r), the border clamped.
float heightTexel(sampler2D field, ivec2 p) {
  ivec2 n = textureSize(field, 0);
  return texelFetch(field, clamp(p, ivec2(0), n - 1), 0).r;
}

// NOTE: float textures need not be filterable (OES_texture_float_linear): bilinear by hand,
// so a mesh coarser than the field still follows it. uv in [0, 1]^2 over the field.
float heightBilinear(sampler2D field, vec2 uv) {
  vec2 p = uv * vec2(textureSize(field, 0) - 1);
  ivec2 i = ivec2(floor(p));
  vec2 f = p - vec2(i);
  float a = heightTexel(field, i), b = heightTexel(field, i + ivec2(1, 0));
  float c = heightTexel(field, i + ivec2(0, 1)), d = heightTexel(field, i + ivec2(1, 1));
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}

// The pool's tiles: side TILE metres, small beside the 3 m depth so that the waves' bending
// of the floor seen through them shows.
const float TILE = 0.5;

// Square tiles of side `scale` with darker grout between them (the pool's floor and walls).
// `blur`: the tile units one pixel spans (fwidth of p / scale, taken by the caller where the
// control flow is uniform): the grout line is antialiased and fades to its share of the
// colour where it would be thinner than a pixel, so distant tiles do not shimmer.
vec3 tiles(vec2 p, float scale, float blur) {
  vec2 q = p / scale;
  vec2 f = abs(fract(q) - 0.5);
  float w = clamp(blur, 0.002, 0.5);
  float grout = smoothstep(0.475 - w, 0.475 + w, max(f.x, f.y));
  grout = mix(grout, 0.1, smoothstep(0.04, 0.25, w));
  vec2 cell = floor(q);
  float shade = 0.93 + 0.07 * fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);
  return mix(vec3(0.78, 0.88, 0.90) * shade, vec3(0.30, 0.40, 0.46), grout);
}

// The caustics' brightness (1 = flat water) at floor point xz of a pool of side `size`. The
// texture's square is the floor shifted by `shift`, where sunlight through flat water lands
// relative to where it entered (Caustics::flatShift), so flat water maps the square onto
// itself; `decode` undoes the texture's scale (1 for a float texture, 4 for RGBA8). Outside
// the stored square the light comes through water the texture does not hold: 1.
// NOTE: one bilinear tap at a coordinate eased within each texel (smoothstep on its fraction):
// the brightness and its slope are continuous, so a magnified texel (the adaptive frame
// budget's coarser textures) is a smooth bump, not a square or a diamond, for the price of one
// fetch (a B-spline's four cost a software rasteriser 10% of a frame).
float causticAt(sampler2D caustics, vec2 xz, float size, vec2 shift, float decode) {
  vec2 uv = (xz - shift) / size + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 1.0;
  vec2 side = vec2(textureSize(caustics, 0));
  vec2 p = uv * side + 0.5, i = floor(p), f = p - i;
  f = f * f * (3.0 - 2.0 * f);
  return decode * texture(caustics, (i + f - 0.5) / side).r;
}

// The floor's light: the sky's and the sun's (0.55 + 0.45 sun.y, the look without caustics),
// of which the sun's share, SUN_SHARE, comes through the caustics (brightness 1: unchanged).
// NOTE: under a clear sky the sun gives about three quarters of the light on the ground.
const float SUN_SHARE = 0.75;
float floorLight(float sunHeight, float caustic) {
  return (0.55 + 0.45 * sunHeight) * mix(1.0, caustic, SUN_SHARE);
}

// Light through `travel` metres of water loses red first: teal, then the deep colour.
vec3 waterAbsorb(float travel) { return exp(-travel * vec3(0.42, 0.11, 0.08)); }
const vec3 WATER_DEEP = vec3(0.015, 0.12, 0.17);
vec3 throughWater(vec3 color, float travel) {
  vec3 absorb = waterAbsorb(travel);
  return color * absorb + WATER_DEEP * (1.0 - absorb);
}

// --- The bodies' shadows on the floor (render/scene_renderer.cpp fills the discs each frame) ---

// As render/water_renderer.h kShadowSpheres.
const int SHADOW_MAX = 16;
// Each body sphere's shadow on the floor, an ellipse: xy its centre (x, z metres: the
// sphere's centre carried down the sunlight's path, refracted by flat water), z its radius
// across the light, w the width of its soft edge (wider the farther the sphere is above the
// floor); u_shadowLong[i] how much longer it is along u_shadowAxis, the light's way across
// the floor (1 / the cosine of its slant there).
uniform vec4 u_shadowDiscs[SHADOW_MAX];
uniform float u_shadowLong[SHADOW_MAX];
uniform vec2 u_shadowAxis;
uniform int u_shadowCount;  // how many are in use (0: no bodies, no cost)

// The share of the direct sunlight that reaches floor point xz past the bodies (1: unshaded),
// darker by a smooth function of the distance to each shadow's centre. A body never takes all
// of the light: the water scatters some in.
// NOTE: the count is the loop's bound, not SHADOW_MAX with a break: a constant bound is
// unrolled, and a software rasteriser runs every copy, masked, whatever the count.
float floorShadow(vec2 xz) {
  float light = 1.0;
  for (int i = 0; i < u_shadowCount; ++i) {
    vec4 s = u_shadowDiscs[i];
    vec2 rel = xz - s.xy;
    float along = dot(rel, u_shadowAxis);
    float d = sqrt(max(dot(rel, rel) - along * along * (1.0 - 1.0 / (u_shadowLong[i] * u_shadowLong[i])), 0.0));
    light *= 0.2 + 0.8 * smoothstep(s.z - s.w, s.z + s.w, d);
  }
  return light;
}
