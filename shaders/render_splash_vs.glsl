// Spray droplets as points whose size follows their distance, like spheres would.
layout(location = 0) in vec4 a_drop;  // xyz: position (m), w: radius (m)

uniform mat4 u_viewProj;
uniform float u_pixelsPerMetre;  // at unit distance

void main() {
  gl_Position = u_viewProj * vec4(a_drop.xyz, 1.0);
  gl_PointSize = clamp(2.0 * a_drop.w * u_pixelsPerMetre / gl_Position.w, 1.5, 24.0);
}
