// The pool's floor and walls seen from under the water (render_mesh_vs.glsl places them):
// the tiles, the sun through the caustics on the floor, and the water between them and the
// eye.
in vec3 v_world;
in vec3 v_normal;
in vec3 v_local;

uniform vec3 u_eye;
uniform vec3 u_sun;     // unit vector toward the sun
uniform float u_size;   // side of the pool, metres
uniform float u_depth;  // floor below the rest level, metres
uniform sampler2D u_caustics;
uniform int u_causticsOn;
uniform float u_causticDecode;
uniform vec2 u_causticShift;  // Caustics::flatShift

out vec4 o_color;

void main() {
  vec3 p = v_world;
  float h = 0.5 * u_size, sun = max(u_sun.y, 0.0);
  vec3 color;
  if (abs(v_normal.y) > 0.5) {
    float edge = min(h - abs(p.x), h - abs(p.z));  // as render_water_fs.glsl's poolColor
    float caustic = u_causticsOn == 1
        ? causticAt(u_caustics, p.xz, u_size, u_causticShift, u_causticDecode) : 1.0;
    color = tiles(p.xz, 1.0) * (0.80 + 0.20 * smoothstep(0.0, 2.0, edge)) * floorLight(sun, caustic);
  } else {
    color = tiles(abs(v_normal.x) > 0.5 ? p.zy : p.xy, 1.0) * 0.75 * (0.55 + 0.45 * sun);
  }
  color = throughWater(color, length(p - u_eye));
  color = toneMap(color);
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
}
