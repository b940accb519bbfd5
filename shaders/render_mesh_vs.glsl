// Solid objects: the deck and pool walls, the cannon, every body and the wave lab's solids
// (and, with render_pool_fs.glsl, the pool seen from under the water).
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;
uniform mat4 u_viewProj;

out vec3 v_world;
out vec3 v_normal;
out vec3 v_local;

void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_local = a_position;
  gl_Position = u_viewProj * world;
}
