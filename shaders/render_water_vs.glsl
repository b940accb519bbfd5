// The water surface: a grid over [0,1]^2 displaced by h[t] from the height texture (r), with
// normals from the field's central differences; both scaled by the view's exaggeration.
layout(location = 0) in vec3 a_position;  // (u, 0, v)

uniform sampler2D u_height;  // r = h[t], one texel per field vertex, row = z, column = x
uniform mat4 u_viewProj;
uniform float u_size;        // side of the square, metres
uniform float u_normalDu;    // a coarser mesh's normals: differences over its spacing (uv)
uniform float u_exaggeration;  // the drawn heights (and so the slopes) times this (view option)

out vec3 v_world;
out vec3 v_normal;

float texelHeight(ivec2 p) { return heightTexel(u_height, p); }

void main() {
  vec2 uv = a_position.xz;
  int fieldCells = textureSize(u_height, 0).x - 1;
  // NOTE: five fetches a vertex and one code path (a software rasteriser runs every branch's
  // code, masked): the height at the nearest texel, the slopes over k texels each side, k the
  // mesh's spacing in texels (1 where the mesh is the field's own), so a coarsened mesh's
  // normals follow the surface it draws instead of aliasing ripples it cannot show.
  int k = max(1, int(round(u_normalDu * float(fieldCells))));
  ivec2 p = ivec2(round(uv * float(fieldCells)));
  float h = texelHeight(p);
  float dx = texelHeight(p + ivec2(k, 0)) - texelHeight(p - ivec2(k, 0));
  float dz = texelHeight(p + ivec2(0, k)) - texelHeight(p - ivec2(0, k));
  float du = float(k) / float(fieldCells);
  v_normal = normalize(vec3(-dx * u_exaggeration, 2.0 * u_size * du, -dz * u_exaggeration));
  vec2 xz = worldOfUv(uv, u_size);
  v_world = vec3(xz.x, h * u_exaggeration, xz.y);
  gl_Position = u_viewProj * vec4(v_world, 1.0);
}
