// The rim's sums, second level: one fragment adds the row sums of imprint_rows.glsl, bottom
// row first, as the CPU does.
uniform sampler2D u_rows;
uniform int u_count;         // rows of the footprint box
out vec4 o_sum;


void main() {
  float c = 0.0, g = 0.0;
  for (int j = 0; j < u_count; ++j) {
    vec2 s = texelFetch(u_rows, ivec2(0, j), 0).rg;
    c = exact(c + s.r);
    g = exact(g + s.g);
  }
  o_sum = vec4(c, g, 0.0, 0.0);
}
