// The sky rendered once into a latitude-longitude map (u: azimuth, v: elevation), sampled by
// the background and by the water's reflection: horizon haze, a deeper zenith, the sun's glow
// and drifting-looking clouds from value noise. The sun's disc is added where it is sampled.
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

void main() {
  float azimuth = (v_ndc.x * 0.5 + 0.5) * 6.2831853 - 3.1415927;
  float elevation = v_ndc.y * 1.5707963;
  vec3 d = vec3(sin(azimuth) * cos(elevation), sin(elevation), cos(azimuth) * cos(elevation));
  vec3 horizon = vec3(0.78, 0.86, 0.94), zenith = vec3(0.10, 0.30, 0.70);
  vec3 c = mix(horizon, zenith, pow(max(d.y, 0.0), 0.55));
  float s = max(dot(d, u_sun), 0.0);
  c += vec3(1.0, 0.85, 0.6) * (0.16 * pow(s, 24.0) + 0.10 * pow(s, 200.0));
  if (d.y > 0.0) {
    // Clouds on a plane above: the projection squeezes them toward the horizon.
    vec2 p = d.xz / (d.y + 0.08) * 0.9;
    float cover = smoothstep(0.50, 0.78, clouds(p)) * smoothstep(0.0, 0.12, d.y);
    vec3 cloud = mix(vec3(0.80, 0.83, 0.88), vec3(1.0, 0.97, 0.92), pow(s, 4.0));
    c = mix(c, cloud, 0.85 * cover);
  } else {
    c = mix(horizon, vec3(0.40, 0.45, 0.38), min(-d.y * 3.0, 1.0));
  }
  o_color = vec4(c, 1.0);
}
