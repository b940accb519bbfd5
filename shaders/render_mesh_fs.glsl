// Lit solids with a pattern per kind: 0 plain (metal), 1 the deck and walls (paving near the
// pool, grass beyond), 2 the fish (dark back, silver belly). Fog toward the horizon.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_local;

uniform vec3 u_color;
uniform int u_pattern;
uniform float u_shine;    // specular strength
uniform vec3 u_eye;
uniform vec3 u_sun;       // unit vector toward the sun
uniform float u_halfSize; // half the pool's side, metres
uniform int u_underwater; // 1: the eye is below the surface (water, not air, to the eye)

out vec4 o_color;

float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }

vec3 ground(vec3 p, vec3 n) {
  vec2 q = abs(n.y) > 0.5 ? p.xz : (abs(n.x) > 0.5 ? p.zy : p.xy);
  vec2 slab = vec2(0.9, 0.45);
  vec2 cell = floor(q / slab + vec2(0.5 * floor(q.y / slab.y), 0.0));
  vec2 f = abs(fract(q / slab + vec2(0.5 * floor(q.y / slab.y), 0.0)) - 0.5);
  float joint = smoothstep(0.46, 0.49, max(f.x, f.y));
  vec3 stone = vec3(0.66, 0.62, 0.55) * (0.9 + 0.1 * hash(cell));
  stone = mix(stone, stone * 0.6, joint);
  float edge = max(abs(p.x), abs(p.z)) - u_halfSize;
  vec3 grass = vec3(0.22, 0.38, 0.16) * (0.85 + 0.3 * hash(floor(p.xz * 2.0)));
  return abs(n.y) > 0.5 ? mix(stone, grass, smoothstep(3.5, 4.0, edge)) : stone;
}

void main() {
  vec3 n = normalize(v_normal);
  vec3 base = u_color;
  if (u_pattern == 1) base = ground(v_world, n);
  if (u_pattern == 2) base = mix(vec3(0.82, 0.84, 0.86), u_color, smoothstep(-0.02, 0.05, v_local.y));
  vec3 view = normalize(v_world - u_eye);
  float diffuse = max(dot(n, u_sun), 0.0);
  float sky = 0.5 + 0.5 * n.y;
  vec3 color = base * (vec3(0.30, 0.34, 0.40) * sky + vec3(1.0, 0.93, 0.82) * diffuse);
  color += u_shine * pow(max(dot(reflect(view, n), u_sun), 0.0), 40.0);
  if (u_underwater == 1) {
    color = throughWater(color, length(v_world - u_eye));
  } else {
    // NOTE: a clear day: the far deck and grass only begin to fade into the sky map's horizon
    // (render_skymap_fs.glsl HORIZON, seen a little dimmer below it).
    float fog = 1.0 - exp(-length(v_world - u_eye) / (40.0 * u_halfSize));
    color = mix(color, vec3(0.55, 0.71, 0.92), fog);
  }
  color = toneMap(color);
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
}
