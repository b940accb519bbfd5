// The chunked snapshot's frozen copy (issue 11): h[t], h[t-1] and fixHeight of every vertex
// in one RGBA texel of the imprint's working target, read back a band of rows per frame.
uniform sampler2D u_state;
uniform sampler2D u_fix;
out vec4 o_packed;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec2 s = texelFetch(u_state, p, 0).rg;
  o_packed = vec4(s.r, s.g, texelFetch(u_fix, p, 0).r, 0.0);
}
