// The pool's floor and walls seen from under the water (render_mesh_vs.glsl places them):
// the tiles, the sun through the caustics on the floor (past the bodies' shadows), and the
// water between them and the eye.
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
  vec3 blur = fwidth(p) / TILE;
  // NOTE: as render_water_fs.glsl's poolColor, one code path for the floor and the walls.
  bool onFloor = abs(v_normal.y) > 0.5, alongX = abs(v_normal.x) > 0.5;
  vec2 face = onFloor ? p.xz : (alongX ? p.zy : p.xy);
  float faceBlur = onFloor ? max(blur.x, blur.z) : max(alongX ? blur.z : blur.x, blur.y);
  float caustic = u_causticsOn == 1 ? causticAt(u_caustics, p.xz, u_size, u_causticShift, u_causticDecode) : 1.0;
  float edge = min(h - abs(p.x), h - abs(p.z));  // darker where the walls meet the floor
  float light = onFloor ? (0.80 + 0.20 * smoothstep(0.0, 2.0, edge)) * floorLight(sun, caustic * floorShadow(p.xz))
                        : 0.75 * (0.55 + 0.45 * sun);
  vec3 color = tiles(face, TILE, faceBlur) * light;
  color = throughWater(color, length(p - u_eye));
  color = toneMap(color);
  o_color = vec4(pow(color, vec3(1.0 / 1.5)), 1.0);
}
