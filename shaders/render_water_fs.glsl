// Water shading: Fresnel mix of the sky's reflection and the refracted view of the pool's
// floor and walls (ray-traced against the pool box), water absorption, the sun's glint and
// the caustics on the floor. From below (u_underwater): the sky through Snell's window, the
// pool reflected beyond it (total internal reflection), fogged by the water to the eye.
in vec3 v_world;
in vec3 v_normal;

uniform vec3 u_eye;
uniform vec3 u_sun;    // unit vector toward the sun
uniform float u_size;  // side of the pool, metres
uniform float u_depth; // floor below the rest level, metres
uniform sampler2D u_skyMap;
uniform sampler2D u_caustics;  // r = the floor's brightness (render_caustics_fs.glsl)
uniform int u_causticsOn;      // 0: the floor lit evenly (brightness 1)
uniform float u_causticDecode; // the caustics texture's scale (1 float, 4 RGBA8)
uniform vec2 u_causticShift;   // where flat water sends the sunlight (Caustics::flatShift)
uniform int u_underwater;      // 1: the eye is below the surface

out vec4 o_color;

// NOTE: the same mapping as render_sky_fs.glsl and render_skymap_fs.glsl.

vec3 sky(vec3 d) { return texture(u_skyMap, skyUv(d)).rgb; }

// The pool's floor or wall seen along `dir` from a point in the water, lit by the sun
// (through the caustics on the floor) and the sky.
vec3 poolColor(vec3 origin, vec3 dir, out float travel) {
  float h = 0.5 * u_size;
  vec3 t3 = (vec3(sign(dir.x) * h, -u_depth, sign(dir.z) * h) - origin) / dir;
  t3 = mix(t3, vec3(1e6), vec3(lessThan(abs(dir), vec3(1e-6))));
  travel = max(min(t3.x, min(t3.y, t3.z)), 0.0);
  vec3 p = origin + dir * travel;
  float sun = max(u_sun.y, 0.0);
  if (travel == t3.y) {
    float edge = min(h - abs(p.x), h - abs(p.z));  // darker where the walls meet the floor
    float caustic = u_causticsOn == 1
        ? causticAt(u_caustics, p.xz, u_size, u_causticShift, u_causticDecode) : 1.0;
    return tiles(p.xz, 1.0) * (0.80 + 0.20 * smoothstep(0.0, 2.0, edge)) * floorLight(sun, caustic);
  }
  vec2 wall = travel == t3.x ? p.zy : p.xy;
  return tiles(wall, 1.0) * 0.75 * (0.55 + 0.45 * sun);
}

vec3 fromAbove(vec3 n, vec3 view) {
  if (dot(n, view) > 0.0) n = -n;  // grazing views of a steep crater wall
  float cosine = max(dot(-view, n), 0.0);
  float fresnel = 0.02 + 0.98 * pow(1.0 - cosine, 5.0);  // Schlick, water F0 = 0.02
  vec3 reflected = sky(reflect(view, n));
  float travel;
  vec3 floorColor = poolColor(v_world, refract(view, n, 1.0 / WATER_IOR), travel);
  // Light through water loses red first: the pool looks teal, deeper looks darker.
  vec3 refracted = throughWater(floorColor, travel);
  vec3 color = mix(refracted, reflected, fresnel);
  float glint = max(dot(reflect(view, n), u_sun), 0.0);
  return color + vec3(1.0, 0.9, 0.7) * (8.0 * pow(glint, 20000.0) + 0.03 * pow(glint, 800.0));
}

vec3 fromBelow(vec3 n, vec3 view) {
  if (dot(n, view) > 0.0) n = -n;  // the normal toward the eye: down
  float travel;
  vec3 reflected = throughWater(poolColor(v_world, reflect(view, n), travel), travel);
  vec3 out_ = refract(view, n, WATER_IOR);
  // Total internal reflection outside Snell's window (48.6 degrees from the vertical).
  if (dot(out_, out_) == 0.0) return reflected;
  float cosine = max(dot(out_, -n), 0.0);  // Schlick on the air side's angle
  float fresnel = 0.02 + 0.98 * pow(1.0 - cosine, 5.0);
  vec3 sunlit = vec3(1.0, 0.9, 0.7) * 8.0 * pow(max(dot(out_, u_sun), 0.0), 2000.0);
  return mix(sky(out_) + sunlit, reflected, fresnel);
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 view = normalize(v_world - u_eye);
  vec3 color = u_underwater == 1 ? throughWater(fromBelow(n, view), length(v_world - u_eye))
                                 : fromAbove(n, view);
  color = toneMap(color);   // soft tone map
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
}
