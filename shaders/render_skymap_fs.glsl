// The sky rendered once into a latitude-longitude map (u: azimuth, v: elevation), sampled by
// the background and by the water's reflection: a clear blue sky, deep at the zenith and pale
// at the horizon, the sun's glow, scattered white clouds from value noise, and below the
// horizon the far land. The sun's disc is added where it is sampled.
in vec2 v_ndc;

uniform vec3 u_sun;  // unit vector toward the sun

out vec4 o_color;

float hash(vec2 p) { return fract(sin(dot(p, vec2(127.1, 311.7))) * 43758.5453); }

float noise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  vec2 s = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), s.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), s.x), s.y);
}

float clouds(vec2 p) {
  float sum = 0.0, amplitude = 0.5;
  for (int octave = 0; octave < 5; ++octave) {
    sum += amplitude * noise(p);
    p = p * 2.03 + vec2(17.0, 9.0);
    amplitude *= 0.5;
  }
  return sum;
}

// NOTE: the horizon colour is also the solids' distance fog (render_mesh_fs.glsl SKY_HORIZON).
const vec3 HORIZON = vec3(0.60, 0.78, 1.02), ZENITH = vec3(0.10, 0.30, 0.78);

void main() {
  float azimuth = (v_ndc.x * 0.5 + 0.5) * 6.2831853 - 3.1415927;
  float elevation = v_ndc.y * 1.5707963;
  vec3 d = vec3(sin(azimuth) * cos(elevation), sin(elevation), cos(azimuth) * cos(elevation));
  float s = max(dot(d, u_sun), 0.0);
  vec3 c;
  if (d.y >= 0.0) {
    // Pale only in a thin band over the horizon: a clear sky, not a haze.
    c = mix(HORIZON, ZENITH, pow(d.y, 0.42));
    c += vec3(1.0, 0.88, 0.70) * (0.22 * pow(s, 16.0) + 0.18 * pow(s, 180.0));
    // Clouds on a plane above: the projection squeezes them toward the horizon.
    vec2 p = d.xz / (d.y + 0.10) * 0.8;
    float density = clouds(p + vec2(3.1, -1.7));
    float cover = smoothstep(0.56, 0.76, density) * smoothstep(0.0, 0.15, d.y);
    // Lit tops toward the sun, a greyer underside where they are thick.
    vec3 cloud = mix(vec3(0.86, 0.89, 0.94), vec3(1.06, 1.03, 0.98), 0.5 + 0.5 * pow(s, 3.0));
    cloud *= 1.0 - 0.22 * smoothstep(0.70, 0.90, density);
    c = mix(c, cloud, 0.92 * cover);
  } else {
    // The far land: green fading into the horizon's haze.
    vec3 land = vec3(0.25, 0.36, 0.20) * (0.85 + 0.3 * noise(d.xz / max(-d.y, 0.02) * 2.0));
    c = mix(HORIZON * 0.9, land, smoothstep(0.0, 0.08, -d.y));
  }
  o_color = vec4(c, 1.0);
}
