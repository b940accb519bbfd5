// The caustics pass (after Evan Wallace's webgl-water): a grid over the water square (and a
// slack of cells around it) whose vertices follow a sunlight ray refracted at the surface
// down to the floor. Drawn into the caustics texture, whose square is the floor shifted by
// where flat water would send the light (u_shift), so flat water draws the grid unchanged.
layout(location = 0) in vec3 a_position;  // (u, 0, v) in [0, 1]

uniform sampler2D u_height;  // r = h[t], one texel per field vertex
uniform float u_size;        // side of the square, metres
uniform float u_depth;       // floor below the rest level, metres
uniform vec2 u_origin;       // the grid's first vertex, in cells from the square's corner
uniform int u_gridCells;     // the grid's cells a side (the square's and the slack each side)
uniform vec3 u_sun;          // unit vector toward the sun
uniform vec2 u_shift;        // where flat water sends the light, from its entry (Caustics::flatShift)
uniform int u_cells;         // cells a side over the square

out vec2 v_before;  // where the light meets the floor through flat water (shifted back)
out vec2 v_after;   // where it meets the floor through these waves (shifted back)

void main() {
  vec2 uv = (u_origin + a_position.xz * float(u_gridCells)) / float(u_cells);
  int fieldCells = textureSize(u_height, 0).x - 1;
  // NOTE: five fetches a vertex, one code path (a software rasteriser runs every branch's
  // code): the height at the nearest texel, the slopes over k texels each side, k the grid's
  // spacing in texels (1 where the grid is the field's own), so ripples shorter than two of
  // its cells do not alias into a checkerboard of light.
  int k = max(1, int(round(float(fieldCells) / float(u_cells))));
  ivec2 p = ivec2(round(uv * float(fieldCells)));
  float h = heightTexel(u_height, p);
  float dx = heightTexel(u_height, p + ivec2(k, 0)) - heightTexel(u_height, p - ivec2(k, 0));
  float dz = heightTexel(u_height, p + ivec2(0, k)) - heightTexel(u_height, p - ivec2(0, k));
  float du = float(k) / float(fieldCells);
  vec3 n = normalize(vec3(-dx, 2.0 * u_size * du, -dz));
  vec3 ray = refract(-u_sun, n, 1.0 / WATER_IOR);
  vec2 entry = worldOfUv(uv, u_size);
  // From the surface point (entry, h) down to the floor at -depth.
  vec2 floorHit = entry + ray.xz * ((h + u_depth) / max(-ray.y, 1e-3));
  v_before = entry;
  v_after = floorHit - u_shift;
  gl_Position = vec4(v_after / (0.5 * u_size), 0.0, 1.0);
}
