// The sky along each pixel's view ray: horizon haze, a deeper zenith, the sun's glow and disc.
in vec2 v_ndc;

uniform mat4 u_inverseViewProj;
uniform vec3 u_sun;  // unit vector toward the sun

out vec4 o_color;

// NOTE: the same sky as render_water_fs.glsl; keep the two in step.
vec3 sky(vec3 d) {
  vec3 horizon = vec3(0.74, 0.84, 0.93), zenith = vec3(0.12, 0.34, 0.74);
  vec3 c = mix(horizon, zenith, pow(max(d.y, 0.0), 0.5));
  float s = max(dot(d, u_sun), 0.0);
  c += vec3(1.0, 0.86, 0.62) * (0.30 * pow(s, 12.0) + 60.0 * pow(s, 1500.0));
  return d.y < 0.0 ? mix(horizon, vec3(0.42, 0.46, 0.40), min(-d.y * 3.0, 1.0)) : c;
}

void main() {
  vec4 nearPoint = u_inverseViewProj * vec4(v_ndc, -1.0, 1.0);
  vec4 farPoint = u_inverseViewProj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
  vec3 color = 1.0 - exp(-1.15 * sky(dir));
  o_color = vec4(pow(color, vec3(1.0 / 1.6)), 1.0);
}
