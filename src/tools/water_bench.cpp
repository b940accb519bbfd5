// water-bench: the core's step rate against a memory-bandwidth reference, per grid size.
// A step reads h[t] and h[t-1] and writes h[t+1]: 12 bytes of traffic per cell. The reference
// moves the same 12 bytes per cell with memcpy (6 bytes per cell copied: 6 read + 6 written).
// Then two rows: a wave lab medium against the uniform step, and a field decayed at Dp 0.95
// against the live one (--decayed).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/det_math.h"
#include "core/height_field.h"
#include "core/wave_lab.h"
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

// NOTE: each run starts from a fresh field (the table runs at Dp 1): before equation (2)'s
// flush (height_field.h) a long run at Dp < 1 decayed into subnormal floats, which x86
// computes many times slower; the "dp 0.95 decayed" row below measures that case.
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

// The "dp 0.95 decayed" row (issue 20): the step while the waves of a drop are alive and after
// they have died out. A drop: a cosine dent (water-sim --drop), 0.1 m deep, radius 1 m, at the
// centre of the 10 m square, in both time levels. Alive: the kSample steps right after it;
// decayed: the kSample steps after the waves died (every cell of both levels 0, looked at every
// 100 steps, or kDecaySteps steps, whichever comes first). Each sample restarts from its saved
// state, so the measurement does not itself decay the waves; only the steps are timed, and the
// two kinds of sample take turns, so that a machine's changing load falls on both alike.
constexpr int kSample = 200, kDecaySteps = 4000;

struct Decay {
  double aliveMcells, decayedMcells;
  int steps;             // steps taken until the waves had died (kDecaySteps: the cap)
  size_t nonzero;        // cells of h[t] not 0 then
};

struct Levels {
  std::vector<float> cur, prev;
};

// Seconds of kSample steps from `start`.
double sample(HeightField& field, const StepOptions& options, const Levels& start) {
  field.current() = start.cur;
  field.previous() = start.prev;
  auto t0 = Clock::now();
  for (int k = 0; k < kSample; ++k) field.step(options);
  return seconds(t0, Clock::now());
}

bool allZero(const HeightField& field) {
  for (float v : field.current()) if (v != 0.0f) return false;
  for (float v : field.previous()) if (v != 0.0f) return false;
  return true;
}

Decay measureDecay(int n, StepOptions options, double budget, int threads, StepIsa isa) {
  options.damping = 0.95f;
  options.threads = threads;
  setStepIsa(isa);
  HeightField field(n, 10.0f);
  const float depth = 0.1f, radius = 1.0f;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      float x = field.worldX(col), z = field.worldZ(row);
      float d = std::sqrt(x * x + z * z);
      if (!(d < radius)) continue;
      size_t i = static_cast<size_t>(row) * n + col;
      // det::cos (det_math.h): native and WASM start from the same bits.
      field.current()[i] = field.previous()[i] =
          -depth * 0.5f * (1.0f + static_cast<float>(det::cos(det::kPi * d / radius)));
    }
  Decay r{};
  const Levels alive{field.current(), field.previous()};
  while (r.steps < kDecaySteps && !(r.steps % 100 == 0 && allZero(field))) {
    field.step(options);
    ++r.steps;
  }
  for (float v : field.current()) r.nonzero += v != 0.0f;
  const Levels decayed{field.current(), field.previous()};
  sample(field, options, alive);  // warm the caches
  double aliveSeconds = 0.0, decayedSeconds = 0.0;
  int samples = 0;
  do {
    aliveSeconds += sample(field, options, alive);
    decayedSeconds += sample(field, options, decayed);
    ++samples;
  } while (aliveSeconds + decayedSeconds < 2.0 * budget || samples < 3);
  double cells = static_cast<double>(samples) * kSample * n * n / 1e6;
  r.aliveMcells = cells / aliveSeconds;
  r.decayedMcells = cells / decayedSeconds;
  return r;
}

// water-bench's flags, checked: 0 to run, else the exit code (1 for --help: 0 then).
struct BenchArgs {
  double budget = 0.5;
  std::vector<int> grids = {256, 512, 1024, 2048, 4096};
  int threads = stepThreads();
  int decayGrid = 256;  // the "dp 0.95 decayed" row's grid; 0: no such row
  StepIsa isa = bestStepIsa();
  bool help = false;
};

// One flag and its value into `a`; false (the reason printed) if refused.
bool benchFlag(const std::string& flag, const char* value, BenchArgs& a) {
  if (flag == "--seconds") a.budget = std::atof(value);
  else if (flag == "--grid") a.grids = {std::atoi(value)};
  else if (flag == "--threads") a.threads = std::atoi(value);
  else if (flag == "--decayed") a.decayGrid = std::atoi(value);
  else if (flag == "--vector") {
    if (!stepIsaByName(value, a.isa)) {
      std::fprintf(stderr, "water-bench: --vector must be base, avx2 or avx512\n");
      return false;
    }
    if (!stepIsaSupported(a.isa)) {
      std::fprintf(stderr, "water-bench: --vector %s is not supported by this CPU (best: %s)\n", value,
                   stepIsaName(bestStepIsa()));
      return false;
    }
  }
  else { std::fprintf(stderr, "water-bench: unknown flag %s (use --seconds S, --grid N, --threads T, --vector W, --decayed N; --help)\n", flag.c_str()); return false; }
  return true;
}

// The flags into `a`; false (the reason printed) if refused. --help prints the usage.
bool parseBenchArgs(int argc, char** argv, BenchArgs& a) {
  for (int i = 1; i < argc; i += 2) {
    std::string flag = argv[i];
    if (flag == "--help") {
      std::printf(
          "usage: water-bench [--seconds S] [--grid N] [--threads T] [--vector base|avx2|avx512] [--decayed N]\n"
          "  --seconds S  time per measurement, (0, 60] (default 0.5)\n"
          "  --grid N     one grid, [8, 8192] (default 256 512 1024 2048 4096)\n"
          "  --threads T  threads of the step, [1, 64] (the WASM build runs one)\n"
          "  --vector W   the native step's vector width (default: the widest this CPU runs)\n"
          "  --decayed N  grid of the 'dp 0.95 decayed' row, [8, 1024], 0 for none (default 256):\n"
          "               the step in the %d steps after a drop and in %d once its waves have died\n"
          "               out (every cell 0, or %d steps), and the ratio of their step times\n",
          kSample, kSample, kDecaySteps);
      a.help = true;
      return true;
    }
    if (i + 1 >= argc) { std::fprintf(stderr, "water-bench: %s needs a value\n", argv[i]); return false; }
    if (!benchFlag(flag, argv[i + 1], a)) return false;
  }
  if (a.decayGrid != 0 && (a.decayGrid < 8 || a.decayGrid > 1024)) {
    std::fprintf(stderr, "water-bench: --decayed must be 0 or in [8, 1024]\n");
    return false;
  }
  if (a.threads < 1 || a.threads > 64) { std::fprintf(stderr, "water-bench: --threads must be in [1, 64]\n"); return false; }
#ifdef __EMSCRIPTEN__
  a.threads = 1;  // the WASM build is single-threaded
#endif
  if (!(a.budget > 0.0 && a.budget <= 60.0)) { std::fprintf(stderr, "water-bench: --seconds must be in (0, 60]\n"); return false; }
  for (int n : a.grids)
    if (n < 8 || n > 8192) { std::fprintf(stderr, "water-bench: --grid must be in [8, 8192]\n"); return false; }
  return true;
}

}  // namespace

// The wave lab's varying speed (issue 22, item 2): the step with a medium of s = 0.5 over half
// the square against the uniform step, same grid, threads and width (target: at most 1.5x).
struct MediumCost {
  double uniformMcells, mediumMcells;
};
MediumCost measureMedium(int n, StepOptions options, double budget, int threads, StepIsa isa) {
  HeightField field(n, 10.0f);
  double cells = static_cast<double>(n) * n;
  setStepIsa(isa);
  options.threads = threads;
  fill(field);
  double uniform = rate([&] { field.step(options); }, budget);
  LabItem half;
  half.kind = LabKind::Medium;
  half.shape = MediumShape::Box;
  half.x0 = -5, half.z0 = -5, half.x1 = 0, half.z1 = 5, half.s = 0.5;
  LabField lab = rasterizeLab({half}, n, 10.0f);
  options.lab = &lab;
  fill(field);
  double medium = rate([&] { field.step(options); }, budget);
  return {uniform * cells / 1e6, medium * cells / 1e6};
}

int main(int argc, char** argv) {
  BenchArgs args;
  if (!parseBenchArgs(argc, argv, args)) return 2;
  if (args.help) return 0;
  const double budget = args.budget;
  const std::vector<int>& grids = args.grids;
  const int threads = args.threads, decayGrid = args.decayGrid;
  const StepIsa isa = args.isa;
#ifdef __EMSCRIPTEN__
  const char* build = "wasm";
#else
  const char* build = "native";
#endif
  StepOptions options;  // 8-neighbour, absorbing border: the playground's default
  // NOTE: Dp 1, the same arithmetic as any Dp (the table's rows as before issue 20); a run at
  // Dp < 1 whose waves have died is the "dp 0.95 decayed" row's.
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
  {
    int n = grids.size() == 1 ? grids[0] : 512;
    MediumCost m = measureMedium(n, options, budget, threads, isa);
    std::printf("\nmedium: the wave lab's varying speed (s = 0.5 over half the square) against the uniform step;\n"
                "medium/uniform: the ratio of their step times (issue 22's target: at most 1.5)\n");
    std::printf("%-16s %6s %18s %17s %16s\n", "run", "grid", "uniform Mcells/s", "medium Mcells/s", "medium/uniform");
    std::printf("%-16s %6d %18.1f %17.1f %16.2f\n", "medium s 0.5", n, m.uniformMcells, m.mediumMcells,
                m.uniformMcells / m.mediumMcells);
  }
  if (decayGrid) {
    // After the table, so its rows stay as they were. Same threads and vector width.
    Decay d = measureDecay(decayGrid, options, budget, threads, isa);
    std::printf("\ndp 0.95 decayed: a drop (0.1 m, radius 1 m) at Dp 0.95, kernel 8, absorb; alive: the %d steps\n"
                "after it, decayed: %d steps once its waves have died (every cell 0, or %d steps);\n"
                "decayed/alive: the ratio of their step times (issue 20's target: at most 1.5)\n",
                kSample, kSample, kDecaySteps);
    std::printf("%-16s %6s %16s %18s %14s %12s %14s\n", "run", "grid", "alive Mcells/s", "decayed Mcells/s",
                "decayed/alive", "decay steps", "nonzero cells");
    std::printf("%-16s %6d %16.1f %18.1f %14.2f %12d %14zu\n", "dp 0.95 decayed", decayGrid, d.aliveMcells,
                d.decayedMcells, d.aliveMcells / d.decayedMcells, d.steps, d.nonzero);
  }
  return 0;
}
