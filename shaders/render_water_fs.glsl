// Water shading: Fresnel mix of the reflection (the sky, or the pool's walls where they rise
// above the water) and the refracted view of the pool's floor and walls (ray-traced against
// the pool box along the refracted ray, so the waves bend the tiles), water absorption, the
// sun's highlight on the wave slopes, the caustics and the bodies' shadows on the floor. From
// below (u_underwater): the sky through Snell's window, the pool reflected beyond it (total
// internal reflection), fogged by the water to the eye.
// NOTE: one code path for both sides, one pool ray and one sky ray: a software rasteriser
// (SwiftShader, llvmpipe) runs the code of every branch, masked, so each is paid once.
in vec3 v_world;
in vec3 v_normal;

uniform vec3 u_eye;
uniform vec3 u_sun;    // unit vector toward the sun
uniform float u_size;  // side of the pool, metres
uniform float u_depth; // floor below the rest level, metres
uniform float u_deck;  // the deck (the walls' top) above the rest level, metres
uniform sampler2D u_skyMap;
uniform sampler2D u_caustics;  // r = the floor's brightness (render_caustics_fs.glsl)
uniform int u_causticsOn;      // 0: the floor lit evenly (brightness 1)
uniform float u_causticDecode; // the caustics texture's scale (1 float, 4 RGBA8)
uniform vec2 u_causticShift;   // where flat water sends the sunlight (Caustics::flatShift)
uniform int u_underwater;      // 1: the eye is below the surface
#ifdef SUMYEON_INTENSITY
// The intensity view (core/intensity.h): r = the sum of h^2 a texel; times u_intensityScale
// the mean over the lab's reference a^2 / 2. Drawn on a log scale of 3 decades.
uniform sampler2D u_intensity;
uniform float u_intensityScale;

// The mean at world (x, z), bilinear between the four texels around it.
float intensityAt(vec2 xz) {
  ivec2 size = textureSize(u_intensity, 0);
  vec2 c = clamp(gridOfWorld(xz, u_size, vec2(size - 1)), vec2(0.0), vec2(size - 1));
  ivec2 i = min(ivec2(floor(c)), size - 2);
  vec2 f = c - vec2(i);
  float a = texelFetch(u_intensity, i, 0).r, b = texelFetch(u_intensity, i + ivec2(1, 0), 0).r;
  float d = texelFetch(u_intensity, i + ivec2(0, 1), 0).r, e = texelFetch(u_intensity, i + ivec2(1, 1), 0).r;
  return mix(mix(a, b, f.x), mix(d, e, f.x), f.y) * u_intensityScale;
}
// Dark (weak) to bright (strong): navy, blue, teal, yellow, white.
vec3 intensityRamp(float t) {
  vec3 c = mix(vec3(0.02, 0.03, 0.10), vec3(0.10, 0.25, 0.75), smoothstep(0.0, 0.25, t));
  c = mix(c, vec3(0.10, 0.70, 0.65), smoothstep(0.20, 0.42, t));
  c = mix(c, vec3(1.00, 0.85, 0.20), smoothstep(0.42, 0.68, t));
  return mix(c, vec3(1.0), smoothstep(0.80, 1.0, t));
}
#endif

out vec4 o_color;

// NOTE: the same mapping as render_sky_fs.glsl and render_skymap_fs.glsl.

vec3 sky(vec3 d) { return texture(u_skyMap, skyUv(d)).rgb; }

const vec3 SUN_COLOR = vec3(1.0, 0.92, 0.78);

// The pool's floor or wall seen along `dir` from a point in the water, lit by the sun
// (through the caustics on the floor, past the bodies' shadows) and the sky.
vec3 poolColor(vec3 origin, vec3 dir, out float travel) {
  float h = 0.5 * u_size;
  vec3 t3 = (vec3(sign(dir.x) * h, -u_depth, sign(dir.z) * h) - origin) / dir;
  t3 = mix(t3, vec3(1e6), vec3(lessThan(abs(dir), vec3(1e-6))));
  travel = max(min(t3.x, min(t3.y, t3.z)), 0.0);
  vec3 p = origin + dir * travel;
  vec3 blur = fwidth(p) / TILE;
  float sun = max(u_sun.y, 0.0);
  bool onFloor = travel == t3.y, alongX = travel == t3.x;
  vec2 face = onFloor ? p.xz : (alongX ? p.zy : p.xy);
  float faceBlur = onFloor ? max(blur.x, blur.z) : max(alongX ? blur.z : blur.x, blur.y);
  float caustic = u_causticsOn == 1 ? causticAt(u_caustics, p.xz, u_size, u_causticShift, u_causticDecode) : 1.0;
  float edge = min(h - abs(p.x), h - abs(p.z));  // darker where the walls meet the floor
  float light = onFloor ? (0.80 + 0.20 * smoothstep(0.0, 2.0, edge)) * floorLight(sun, caustic * floorShadow(p.xz))
                        : 0.75 * (0.55 + 0.45 * sun);
  return tiles(face, TILE, faceBlur) * light;
}

// What a ray going up from the surface at `origin` meets: a pool wall where it rises above
// the water (up to the deck: its stone, as render_mesh_fs.glsl's ground, plainer), else the
// sky.
vec3 upward(vec3 origin, vec3 r) {
  float h = 0.5 * u_size;
  vec2 t2 = (vec2(sign(r.x), sign(r.z)) * h - origin.xz) / r.xz;
  t2 = mix(t2, vec2(1e6), vec2(lessThan(abs(r.xz), vec2(1e-6))));
  float y = origin.y + r.y * max(min(t2.x, t2.y), 0.0);
  vec3 wall = vec3(0.66, 0.62, 0.55) * (0.45 + 0.35 * max(u_sun.y, 0.0));
  return r.y > 0.0 && y < u_deck ? wall : sky(r);
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 view = normalize(v_world - u_eye);
  bool below = u_underwater == 1;
  // The normal toward the eye: up from above (a grazing view of a steep crater wall may see
  // its back), down from below.
  if (dot(n, view) > 0.0) n = -n;
  // Into the pool: refracted in from above, reflected back from below.
  float travel;
  vec3 pool = poolColor(v_world, below ? reflect(view, n) : refract(view, n, 1.0 / WATER_IOR), travel);
  // Light through water loses red first: the pool looks teal, deeper looks darker.
  pool = throughWater(pool, travel);
  // Into the air: reflected from above, refracted out from below, where outside Snell's
  // window (48.6 degrees from the vertical) there is none: total internal reflection.
  vec3 out_ = below ? refract(view, n, WATER_IOR) : reflect(view, n);
  bool mirror = below && dot(out_, out_) == 0.0;
  // Schlick (water F0 = 0.02) on the air side's angle.
  float cosine = max(below ? dot(out_, -n) : dot(-view, n), 0.0);
  float k = 1.0 - cosine, k2 = k * k;
  float fresnel = mirror ? 1.0 : 0.02 + 0.98 * k2 * k2 * k;
  vec3 air = upward(v_world, mirror ? vec3(0.0, 1.0, 0.0) : out_);
  // The sun: calm water mirrors it (a narrow lobe, the sun's own small image), a sloping one
  // takes a broad lobe (the ripples the mesh cannot hold scatter it), so the highlight runs
  // along the waves instead of sitting on the water as a glowing disc.
  float g = mirror ? 0.0 : max(dot(out_, u_sun), 0.0);
  float rough = smoothstep(0.02, 0.16, length(n.xz));
  float lobe = mix(4.0 * pow(g, 2500.0), 1.2 * pow(g, 90.0), rough);
  vec3 sunlit = SUN_COLOR * lobe;
  vec3 color = below ? throughWater(mix(air + 2.0 * sunlit, pool, fresnel), length(v_world - u_eye))
                     : mix(pool, air, fresnel) + sunlit * (0.25 + fresnel);
  color = toneMap(color);   // soft tone map
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
#ifdef SUMYEON_INTENSITY
  // The mean of h^2 as a colour (bright = strong), the waves' light kept on it a little.
  float t = clamp(1.0 + log(max(intensityAt(v_world.xz), 1e-12)) / (3.0 * log(10.0)), 0.0, 1.0);
  o_color.rgb = mix(o_color.rgb, intensityRamp(t), 0.82);
#endif
}
