// water-bench: the core's step rate against a memory-bandwidth reference, per grid size.
// A step reads h[t] and h[t-1] and writes h[t+1]: 12 bytes of traffic per cell. The reference
// moves the same 12 bytes per cell with memcpy (6 bytes per cell copied: 6 read + 6 written).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/height_field.h"

using namespace sumyeon;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Runs `work` until `budget` seconds have passed (at least 3 times); returns calls/second.
template <class F>
double rate(F&& work, double budget) {
  work();  // warm the caches and the page tables
  int calls = 0;
  auto t0 = Clock::now();
  double elapsed = 0.0;
  do {
    work();
    ++calls;
    elapsed = seconds(t0, Clock::now());
  } while (elapsed < budget || calls < 3);
  return calls / elapsed;
}

struct Row {
  int n;
  double stepMcells, copyMcells;
};

Row measure(int n, const StepOptions& options, double budget) {
  HeightField field(n, 10.0f);
  for (size_t i = 0; i < field.current().size(); ++i)
    field.current()[i] = static_cast<float>(i % 97) * 1e-3f;
  double cells = static_cast<double>(n) * n;
  double steps = rate([&] { field.step(options); }, budget);
  size_t bytes = static_cast<size_t>(n) * n * 6;
  std::vector<unsigned char> src(bytes, 1), dst(bytes, 0);
  double copies = rate([&] {
    std::memcpy(dst.data(), src.data(), bytes);
    src[0] ^= dst[bytes - 1];  // keep the copy observable
  }, budget);
  return {n, steps * cells / 1e6, copies * cells / 1e6};
}

}  // namespace

int main(int argc, char** argv) {
  double budget = 0.5;
  std::vector<int> grids = {256, 512, 1024, 2048};
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--seconds") budget = std::atof(argv[i + 1]);
    else if (flag == "--grid") grids = {std::atoi(argv[i + 1])};
    else { std::fprintf(stderr, "water-bench: unknown flag %s (use --seconds S, --grid N)\n", argv[i]); return 2; }
  }
  if (!(budget > 0.0 && budget <= 60.0)) { std::fprintf(stderr, "water-bench: --seconds must be in (0, 60]\n"); return 2; }
  for (int n : grids)
    if (n < 8 || n > 8192) { std::fprintf(stderr, "water-bench: --grid must be in [8, 8192]\n"); return 2; }
#ifdef __EMSCRIPTEN__
  const char* build = "wasm";
#else
  const char* build = "native";
#endif
  StepOptions options;  // 8-neighbour, absorbing border: the playground's default
  std::printf("build %s, kernel 8, absorb border (sponge %d)\n", build, options.sponge);
  std::printf("%6s %16s %16s %8s\n", "grid", "step Mcells/s", "memcpy Mcells/s", "ratio");
  for (int n : grids) {
    Row r = measure(n, options, budget);
    std::printf("%6d %16.1f %16.1f %8.2f\n", r.n, r.stepMcells, r.copyMcells, r.stepMcells / r.copyMcells);
  }
  return 0;
}
