// Surface normals of any height texture (r = height) by central differences (one-sided at
// the border), for shading. Output RGBA8: xyz = normal * 0.5 + 0.5 (x, y up, z = row axis).
uniform sampler2D u_height;
uniform int u_n;
uniform float u_spacing;     // metres between vertices
out vec4 o_normal;

float h(int x, int y) { return texelFetch(u_height, ivec2(x, y), 0).r; }

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int l = max(p.x - 1, 0), r = min(p.x + 1, u_n - 1);
  int u = max(p.y - 1, 0), d = min(p.y + 1, u_n - 1);
  float dhdx = (h(r, p.y) - h(l, p.y)) / (float(r - l) * u_spacing);
  float dhdz = (h(p.x, d) - h(p.x, u)) / (float(d - u) * u_spacing);
  vec3 normal = normalize(vec3(-dhdx, 1.0, -dhdz));
  o_normal = vec4(normal * 0.5 + 0.5, 1.0);
}
