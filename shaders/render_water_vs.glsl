// The water surface: a grid over [0,1]^2 displaced by h[t] from the height texture (r), with
// normals from the field's central differences.
layout(location = 0) in vec3 a_position;  // (u, 0, v)

uniform sampler2D u_height;  // r = h[t], one texel per field vertex, row = z, column = x
uniform mat4 u_viewProj;
uniform float u_size;        // side of the square, metres
uniform int u_meshCells;     // cells per side of this grid mesh
uniform float u_normalDu;    // a coarser mesh's normals: differences over its spacing (uv)

out vec3 v_world;
out vec3 v_normal;

float texelHeight(ivec2 p) { return heightTexel(u_height, p); }
float heightAt(vec2 uv) { return heightBilinear(u_height, uv); }

void main() {
  vec2 uv = a_position.xz;
  int n = textureSize(u_height, 0).x;
  float du = 1.0 / float(n - 1);
  float h, dx, dz;
  if (u_meshCells == n - 1) {
    // One vertex per texel: five fetches (a software rasteriser feels every one).
    ivec2 p = ivec2(round(uv * float(n - 1)));
    h = texelHeight(p);
    dx = texelHeight(p + ivec2(1, 0)) - texelHeight(p - ivec2(1, 0));
    dz = texelHeight(p + ivec2(0, 1)) - texelHeight(p - ivec2(0, 1));
  } else {
    h = heightAt(uv);
    du = u_normalDu;
    dx = heightAt(uv + vec2(du, 0.0)) - heightAt(uv - vec2(du, 0.0));
    dz = heightAt(uv + vec2(0.0, du)) - heightAt(uv - vec2(0.0, du));
  }
  v_normal = normalize(vec3(-dx, 2.0 * u_size * du, -dz));
  v_world = vec3((uv.x - 0.5) * u_size, h, (uv.y - 0.5) * u_size);
  gl_Position = u_viewProj * vec4(v_world, 1.0);
}
