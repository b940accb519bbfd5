// A droplet: a soft white disc, brighter at its centre.
out vec4 o_color;

void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(p, p);
  if (r2 > 1.0) discard;
  o_color = vec4(vec3(0.92, 0.96, 1.0), 0.85 * (1.0 - r2 * r2));
}
