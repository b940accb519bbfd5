// The line read (issue 11, core/line_read.h): gathers the four corners of a few cells into a
// tiny target, so a cross-section reads back N texels, never the field. Texel k of the target
// (row-major over its width) holds h[t] at (col, row), (col + 1, row), (col, row + 1) and
// (col + 1, row + 1) of cell k, clamped to the grid: the same order as cornersFromField().
uniform sampler2D u_state;
uniform highp isampler2D u_cells;  // RG32I: (col, row) of each cell
uniform int u_n;
uniform int u_width;
uniform int u_count;
uniform int u_row0;  // the target's row where this gather starts (the probes' ring); else 0
out vec4 o_corners;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy) - ivec2(0, u_row0);
  if (t.y * u_width + t.x >= u_count) { o_corners = vec4(0.0); return; }
  ivec2 c = clamp(texelFetch(u_cells, t, 0).rg, ivec2(0), ivec2(u_n - 1));
  ivec2 c1 = min(c + 1, ivec2(u_n - 1));
  o_corners = vec4(texelFetch(u_state, c, 0).r, texelFetch(u_state, ivec2(c1.x, c.y), 0).r,
                   texelFetch(u_state, ivec2(c.x, c1.y), 0).r, texelFetch(u_state, c1, 0).r);
}
