// The background: each pixel's view ray looked up in the sky map, plus the sun's disc.
in vec2 v_ndc;

uniform mat4 u_inverseViewProj;
uniform vec3 u_sun;  // unit vector toward the sun
uniform sampler2D u_skyMap;

out vec4 o_color;

// NOTE: the same mapping as render_water_fs.glsl and render_skymap_fs.glsl.

void main() {
  vec4 nearPoint = u_inverseViewProj * vec4(v_ndc, -1.0, 1.0);
  vec4 farPoint = u_inverseViewProj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(farPoint.xyz / farPoint.w - nearPoint.xyz / nearPoint.w);
  vec3 color = texture(u_skyMap, skyUv(dir)).rgb;
  color += vec3(1.0, 0.9, 0.7) * 8.0 * pow(max(dot(dir, u_sun), 0.0), 2000.0);
  color = toneMap(color);
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
}
