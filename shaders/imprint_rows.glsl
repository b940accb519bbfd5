// The rim's sums, first level (sphere_contact.cpp applyImprints): fragment (0, j) sums, left
// to right, the changes the imprint made to h[t] (r) and h[t-1] (g) along row u_box.z + j
// of the footprint box (cols u_box.x .. u_box.y), in float, in the CPU's order.
uniform sampler2D u_before;  // the state before the imprint
uniform sampler2D u_after;   // the state after it
uniform ivec4 u_box;         // c0, c1, r0, r1
out vec4 o_sum;


void main() {
  int row = u_box.z + int(gl_FragCoord.y);
  float c = 0.0, g = 0.0;
  for (int col = u_box.x; col <= u_box.y; ++col) {
    vec2 a = texelFetch(u_after, ivec2(col, row), 0).rg;
    vec2 b = texelFetch(u_before, ivec2(col, row), 0).rg;
    c = exact(c + exact(a.r - b.r));
    g = exact(g + exact(a.g - b.g));
  }
  o_sum = vec4(c, g, 0.0, 0.0);
}
