// The caustics pass (after Evan Wallace's webgl-water): a grid over the water square (and a
// margin around it) whose vertices follow a sunlight ray refracted at the surface down to
// the floor. Drawn into the caustics texture, whose square is the floor shifted by where
// flat water would send the light (u_shift), so flat water draws the grid unchanged.
layout(location = 0) in vec3 a_position;  // (u, 0, v) in [0, 1]

uniform sampler2D u_height;  // r = h[t], one texel per field vertex
uniform float u_size;        // side of the square, metres
uniform float u_depth;       // floor below the rest level, metres
uniform float u_margin;      // the grid spans [-margin, 1 + margin] of the square
uniform vec3 u_sun;          // unit vector toward the sun
uniform vec2 u_shift;        // where flat water sends the light, from its entry (Caustics::flatShift)

out vec2 v_before;  // where the light meets the floor through flat water (shifted back)
out vec2 v_after;   // where it meets the floor through these waves (shifted back)

void main() {
  vec2 uv = mix(vec2(-u_margin), vec2(1.0 + u_margin), a_position.xz);
  float du = 1.0 / float(textureSize(u_height, 0).x - 1);
  float h = heightBilinear(u_height, uv);
  float dx = heightBilinear(u_height, uv + vec2(du, 0.0)) - heightBilinear(u_height, uv - vec2(du, 0.0));
  float dz = heightBilinear(u_height, uv + vec2(0.0, du)) - heightBilinear(u_height, uv - vec2(0.0, du));
  vec3 n = normalize(vec3(-dx, 2.0 * u_size * du, -dz));
  vec3 ray = refract(-u_sun, n, 1.0 / WATER_IOR);
  vec2 entry = (uv - 0.5) * u_size;
  // From the surface point (entry, h) down to the floor at -depth.
  vec2 floorHit = entry + ray.xz * ((h + u_depth) / max(-ray.y, 1e-3));
  v_before = entry;
  v_after = floorHit - u_shift;
  gl_Position = vec4(v_after / (0.5 * u_size), 0.0, 1.0);
}
