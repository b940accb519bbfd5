// water-gpu-bench: the GPU convolution pass (equations 1-2, 8-neighbour, absorbing border)
// against a pass-through copy shader over the same RG32F targets, per grid size, in a hidden
// ES 3.0 context. Prints GL_RENDERER with the figures.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gpu/gpu_water.h"
#include "gpu/headless_gl.h"

using namespace sumyeon;

namespace {

struct Row {
  int n;
  double convolveMs, copyMs;
};

// Best of `rounds` timings of `iterations` passes each (the first round warms up).
Row measure(int n, int iterations, int rounds, std::string& error) {
  GpuWater water(n, 20.0f, GpuPrecision::Float32);
  if (!water.ok()) { error = water.error(); return {n, 0.0, 0.0}; }
  FieldState start = water.readState();
  for (size_t i = 0; i < start.current.size(); ++i)
    start.current[i] = static_cast<float>(i % 97) * 1e-3f;  // as water-bench does
  water.writeState(start);
  Row row{n, 1e30, 1e30};
  for (int r = 0; r < rounds; ++r) {
    row.convolveMs = std::min(row.convolveMs, water.benchmarkPass(false, iterations));
    row.copyMs = std::min(row.copyMs, water.benchmarkPass(true, iterations));
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> grids = {256, 512, 1024};
  int iterations = 50, rounds = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--grid") grids = {std::atoi(argv[i + 1])};
    else if (flag == "--iterations") iterations = std::atoi(argv[i + 1]);
    else if (flag == "--rounds") rounds = std::atoi(argv[i + 1]);
    else { std::fprintf(stderr, "water-gpu-bench: unknown flag %s (use --grid N, --iterations K, --rounds R)\n", argv[i]); return 2; }
  }
  if (argc % 2 == 0) { std::fprintf(stderr, "water-gpu-bench: flag %s needs a value\n", argv[argc - 1]); return 2; }
  for (int n : grids)
    if (n < 8 || n > 4096) { std::fprintf(stderr, "water-gpu-bench: --grid must be in [8, 4096]\n"); return 2; }
  if (iterations < 1 || iterations > 100000) { std::fprintf(stderr, "water-gpu-bench: --iterations must be in [1, 100000]\n"); return 2; }
  if (rounds < 1 || rounds > 100) { std::fprintf(stderr, "water-gpu-bench: --rounds must be in [1, 100]\n"); return 2; }
  HeadlessGl gl;
  if (!gl.ok()) { std::fprintf(stderr, "water-gpu-bench: %s\n", gl.error().c_str()); return 1; }
  std::printf("GL_RENDERER %s\n", gl.renderer().c_str());
  std::printf("kernel 8, absorb border, RG32F, %d passes per timing, best of %d\n", iterations, rounds);
  std::printf("%6s %14s %14s %14s %8s\n", "grid", "convolve ms", "copy ms", "Mcells/s", "ratio");
  for (int n : grids) {
    std::string error;
    Row r = measure(n, iterations, rounds, error);
    if (!error.empty()) { std::fprintf(stderr, "water-gpu-bench: %s\n", error.c_str()); return 1; }
    double mcells = static_cast<double>(n) * n / (r.convolveMs * 1e3);
    std::printf("%6d %14.4f %14.4f %14.1f %8.2f\n", n, r.convolveMs, r.copyMs, mcells,
                r.convolveMs / r.copyMs);
  }
  return 0;
}
