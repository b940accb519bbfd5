// The benchmark's reference: a pass-through copy of the state texel over the same targets,
// so convolve / copy measures the filter's cost above the bare read-write traffic.
uniform sampler2D u_state;
out vec4 o_state;

void main() { o_state = texelFetch(u_state, ivec2(gl_FragCoord.xy), 0); }
