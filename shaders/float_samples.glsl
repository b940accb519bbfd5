// The floaters' water samples: h[t] at world points, bilinear exactly as sampleHeight()
// (water_backend.cpp) computes it, one point per texel of a small target (gpu_gather.cpp).
uniform sampler2D u_state;   // r = h[t]
uniform sampler2D u_points;  // rg = world x, z; one texel per point, row-major
uniform int u_count;         // points
uniform int u_n;             // grid vertices per side
uniform float u_size;        // L, metres
uniform float u_spacing;     // L / (N - 1), computed on the CPU
out vec4 o_height;

void main() {
  ivec2 t = ivec2(gl_FragCoord.xy);
  int width = textureSize(u_points, 0).x;
  if (t.y * width + t.x >= u_count) { o_height = vec4(0.0); return; }
  vec2 p = texelFetch(u_points, t, 0).rg;
  float last = float(u_n - 1);
  float gx = clamp(gridCoord(p.x, u_size, u_spacing), 0.0, last);
  float gz = clamp(gridCoord(p.y, u_size, u_spacing), 0.0, last);
  int x0 = min(int(gx), u_n - 2), z0 = min(int(gz), u_n - 2);
  float fx = gx - float(x0), fz = gz - float(z0);
  float h00 = texelFetch(u_state, ivec2(x0, z0), 0).r, h10 = texelFetch(u_state, ivec2(x0 + 1, z0), 0).r;
  float h01 = texelFetch(u_state, ivec2(x0, z0 + 1), 0).r, h11 = texelFetch(u_state, ivec2(x0 + 1, z0 + 1), 0).r;
  float a = h00 + fx * (h10 - h00);
  float b = h01 + fx * (h11 - h01);
  o_height = vec4(a + fz * (b - a), 0.0, 0.0, 1.0);
}
