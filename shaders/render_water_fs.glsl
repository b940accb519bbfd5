// Water shading: Fresnel mix of the sky's reflection and the refracted view of the pool's
// floor and walls (ray-traced against the pool box), water absorption, and the sun's glint.
in vec3 v_world;
in vec3 v_normal;

uniform vec3 u_eye;
uniform vec3 u_sun;    // unit vector toward the sun
uniform float u_size;  // side of the pool, metres
uniform float u_depth; // floor below the rest level, metres
uniform sampler2D u_skyMap;

out vec4 o_color;

// NOTE: the same mapping as render_sky_fs.glsl and render_skymap_fs.glsl.

vec3 sky(vec3 d) { return texture(u_skyMap, skyUv(d)).rgb; }

// Square tiles of side `scale` with darker grout between them.
vec3 tiles(vec2 p, float scale) {
  vec2 f = abs(fract(p / scale) - 0.5);
  float grout = smoothstep(0.47, 0.49, max(f.x, f.y));
  vec2 cell = floor(p / scale);
  float shade = 0.94 + 0.06 * fract(sin(dot(cell, vec2(12.9898, 78.233))) * 43758.5453);
  return mix(vec3(0.80, 0.86, 0.84) * shade, vec3(0.42, 0.48, 0.50), grout);
}

// The pool's floor or wall seen along `dir` from a point on the surface.
vec3 poolColor(vec3 origin, vec3 dir, out float travel) {
  float h = 0.5 * u_size;
  vec3 t3 = (vec3(sign(dir.x) * h, -u_depth, sign(dir.z) * h) - origin) / dir;
  t3 = mix(t3, vec3(1e6), vec3(lessThan(abs(dir), vec3(1e-6))));
  travel = max(min(t3.x, min(t3.y, t3.z)), 0.0);
  vec3 p = origin + dir * travel;
  if (travel == t3.y) {
    float edge = min(h - abs(p.x), h - abs(p.z));  // darker where the walls meet the floor
    return tiles(p.xz, 1.0) * (0.80 + 0.20 * smoothstep(0.0, 2.0, edge));
  }
  vec2 wall = travel == t3.x ? p.zy : p.xy;
  return tiles(wall, 1.0) * 0.75;
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 view = normalize(v_world - u_eye);
  if (dot(n, view) > 0.0) n = -n;  // grazing views of a steep crater wall
  float cosine = max(dot(-view, n), 0.0);
  float fresnel = 0.02 + 0.98 * pow(1.0 - cosine, 5.0);  // Schlick, water F0 = 0.02

  vec3 reflected = sky(reflect(view, n));
  float travel;
  vec3 floorColor = poolColor(v_world, refract(view, n, 1.0 / 1.333), travel);
  // Light through water loses red first: the pool looks teal, deeper looks darker.
  vec3 absorb = exp(-travel * vec3(0.42, 0.11, 0.08));
  vec3 deep = vec3(0.015, 0.12, 0.17);
  vec3 refracted = floorColor * absorb * (0.55 + 0.45 * max(u_sun.y, 0.0)) + deep * (1.0 - absorb);

  vec3 color = mix(refracted, reflected, fresnel);
  float glint = max(dot(reflect(view, n), u_sun), 0.0);
  color += vec3(1.0, 0.9, 0.7) * (8.0 * pow(glint, 20000.0) + 0.03 * pow(glint, 800.0));
  color = toneMap(color);   // soft tone map
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
}
