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
#include "core/row_pool.h"
#include "core/step_isa.h"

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
  // stepMcells: `threads` threads at the chosen width; singleMcells: one thread at that width;
  // baseMcells: one thread at the base width (SSE2 on x86-64), the step before issue 11.
  double stepMcells, copyMcells, singleMcells, baseMcells;
};

// NOTE: each run starts from a fresh field: a long run at Dp < 1 decays into subnormal
// floats, which x86 computes many times slower (a benchmark artefact, not the step's speed).
void fill(HeightField& field) {
  field.clear();
  for (size_t i = 0; i < field.current().size(); ++i)
    field.current()[i] = static_cast<float>(i % 97) * 1e-3f;
}

Row measure(int n, StepOptions options, double budget, int threads, StepIsa isa) {
  HeightField field(n, 10.0f);
  double cells = static_cast<double>(n) * n;
  options.threads = 1;
  setStepIsa(StepIsa::Base);
  fill(field);
  double base = rate([&] { field.step(options); }, budget);
  setStepIsa(isa);
  fill(field);
  double single = isa == StepIsa::Base ? base : rate([&] { field.step(options); }, budget);
  options.threads = threads;
  fill(field);
  double steps = threads > 1 ? rate([&] { field.step(options); }, budget) : single;
  size_t bytes = static_cast<size_t>(n) * n * 6;
  std::vector<unsigned char> src(bytes, 1), dst(bytes, 0);
  double copies = rate([&] {
    std::memcpy(dst.data(), src.data(), bytes);
    src[0] ^= dst[bytes - 1];  // keep the copy observable
  }, budget);
  return {n, steps * cells / 1e6, copies * cells / 1e6, single * cells / 1e6, base * cells / 1e6};
}

}  // namespace

int main(int argc, char** argv) {
  double budget = 0.5;
  std::vector<int> grids = {256, 512, 1024, 2048, 4096};
  int threads = stepThreads();
  StepIsa isa = bestStepIsa();
  for (int i = 1; i < argc; i += 2) {
    std::string flag = argv[i];
    if (i + 1 >= argc) { std::fprintf(stderr, "water-bench: %s needs a value\n", argv[i]); return 2; }
    if (flag == "--seconds") budget = std::atof(argv[i + 1]);
    else if (flag == "--grid") grids = {std::atoi(argv[i + 1])};
    else if (flag == "--threads") threads = std::atoi(argv[i + 1]);
    else if (flag == "--vector") {
      if (!stepIsaByName(argv[i + 1], isa)) {
        std::fprintf(stderr, "water-bench: --vector must be base, avx2 or avx512\n");
        return 2;
      }
      if (!stepIsaSupported(isa)) {
        std::fprintf(stderr, "water-bench: --vector %s is not supported by this CPU (best: %s)\n", argv[i + 1],
                     stepIsaName(bestStepIsa()));
        return 2;
      }
    }
    else { std::fprintf(stderr, "water-bench: unknown flag %s (use --seconds S, --grid N, --threads T, --vector W)\n", argv[i]); return 2; }
  }
  if (threads < 1 || threads > 64) { std::fprintf(stderr, "water-bench: --threads must be in [1, 64]\n"); return 2; }
#ifdef __EMSCRIPTEN__
  threads = 1;  // the WASM build is single-threaded
#endif
  if (!(budget > 0.0 && budget <= 60.0)) { std::fprintf(stderr, "water-bench: --seconds must be in (0, 60]\n"); return 2; }
  for (int n : grids)
    if (n < 8 || n > 8192) { std::fprintf(stderr, "water-bench: --grid must be in [8, 8192]\n"); return 2; }
#ifdef __EMSCRIPTEN__
  const char* build = "wasm";
#else
  const char* build = "native";
#endif
  StepOptions options;  // 8-neighbour, absorbing border: the playground's default
  // NOTE: Dp 1, the same arithmetic as any Dp: at Dp < 1 a run of thousands of steps decays
  // into subnormal floats, which x86 computes many times slower (an artefact of the bench).
  options.damping = 1.0f;
  std::printf("build %s, kernel 8, Dp 1, absorb border (sponge %d), %d thread%s, vector %s (best here: %s)\n",
              build, options.sponge, threads, threads == 1 ? "" : "s", stepIsaName(isa),
              stepIsaName(bestStepIsa()));
  std::printf("ratio: step / memcpy; speedup: step / (1 thread, vector base), the step before issue 11\n");
  std::printf("%6s %16s %16s %8s %18s %18s %10s\n", "grid", "step Mcells/s", "memcpy Mcells/s", "ratio",
              "1 thread Mcells/s", "1 thr base Mc/s", "speedup");
  for (int n : grids) {
    Row r = measure(n, options, budget, threads, isa);
    std::printf("%6d %16.1f %16.1f %8.2f %18.1f %18.1f %10.2f\n", r.n, r.stepMcells, r.copyMcells,
                r.stepMcells / r.copyMcells, r.singleMcells, r.baseMcells, r.stepMcells / r.baseMcells);
  }
  return 0;
}
