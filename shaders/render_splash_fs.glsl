// A droplet: a small lit sphere on its point sprite (gl_PointCoord). Round with a soft edge
// about a pixel wide (the corners of the sprite are left untouched); its side toward the sun
// lit, a sharp highlight, and a rim that reflects the sky (Fresnel), clear in the middle.
in float v_pixels;
in float v_fade;

uniform vec3 u_sunView;  // toward the sun, in view space (unit)

out vec4 o_color;

void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  p.y = -p.y;  // gl_PointCoord's y runs down the screen
  float r = length(p);
  float edge = 1.0 - smoothstep(1.0 - 2.0 / v_pixels, 1.0, r);
  if (edge <= 0.0) discard;
  vec3 n = vec3(p, sqrt(max(1.0 - r * r, 0.0)));  // toward the eye: +z in view space
  float facing = n.z;
  float fresnel = 0.04 + 0.96 * pow(1.0 - facing, 4.0);
  float diffuse = max(dot(n, u_sunView), 0.0);
  vec3 toEye = vec3(0.0, 0.0, 1.0);
  float highlight = pow(max(dot(reflect(-u_sunView, n), toEye), 0.0), 60.0);
  vec3 body = vec3(0.80, 0.92, 0.97) * (0.70 + 0.30 * diffuse);
  vec3 rim = vec3(0.92, 0.96, 1.0);
  vec3 color = mix(body, rim, fresnel) + vec3(1.0, 0.97, 0.9) * highlight;
  float alpha = (0.35 + 0.55 * fresnel + 0.6 * highlight) * edge * v_fade;
  o_color = vec4(min(color, vec3(1.0)), min(alpha, 1.0));
}
