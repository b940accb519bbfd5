// The wave lab's time-averaged intensity (core/intensity.h): the sum of h[t]^2 so far plus
// this step's, per texel, ping-ponged between two float targets (GpuWater::addSquares), so
// nothing is read back until the mean is asked for.
uniform sampler2D u_state;  // r = h[t]
uniform sampler2D u_sum;    // r = the sum of h^2 over the steps before
out vec4 o_sum;

void main() {
  ivec2 c = ivec2(gl_FragCoord.xy);
  float h = texelFetch(u_state, c, 0).r;
  o_sum = vec4(texelFetch(u_sum, c, 0).r + h * h, 0.0, 0.0, 1.0);
}
