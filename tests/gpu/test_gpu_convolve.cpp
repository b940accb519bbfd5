// The convolution pass (equations 1-2) against HeightField::step, pass by pass.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

struct Case {
  Kernel kernel;
  Boundary boundary;
  const char* name;
  FilterWeights weights = presetWeights(Kernel::Eight);
  bool grows = false;  // a filter whose waves grow (so they never die out)
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ConvolvePass : public ::testing::TestWithParam<Case> {};

TEST_P(ConvolvePass, MatchesCpuStepByStep) {
  SUMYEON_REQUIRE_GL();
  const int n = 96;
  const float size = 20.0f;
  StepOptions o{GetParam().kernel, 0.97f, GetParam().boundary, 12, GetParam().weights};
  CpuWater cpu(n, size);
  GpuWater gpu(n, size, GpuPrecision::Float32);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  FieldState start = bumpyState(n, size);
  cpu.writeState(start);
  gpu.writeState(start);
  double worst = 0.0, peak = 0.0;
  for (int k = 0; k < 150; ++k) {
    cpu.convolve(o);
    gpu.convolve(o);
    if (k % 10 != 9) continue;
    std::vector<float> hc, hg;
    cpu.readHeights(hc);
    gpu.readHeights(hg);
    peak = maxAbs(hc);
    worst = std::max(worst, maxAbsDiff(hc, hg) / peak);
  }
  std::printf("[ measured ] convolve %s: peak %.6g, max |cpu - gpu| / peak %.3g\n",
              GetParam().name, peak, worst);
  EXPECT_GT(peak, 1e-3);
  EXPECT_LE(worst, kRelativeTolerance);
}

const Case kCases[] = {
    Case{Kernel::Eight, Boundary::Reflect, "k8_reflect"},
    Case{Kernel::Eight, Boundary::Absorb, "k8_absorb"},
    Case{Kernel::Four, Boundary::Reflect, "k4_reflect"},
    Case{Kernel::Four, Boundary::Absorb, "k4_absorb"},
    Case{Kernel::Iso, Boundary::Reflect, "iso_reflect", isoWeights(0.8)},
    Case{Kernel::Iso, Boundary::Absorb, "iso_absorb", isoWeights(0.5)},
    Case{Kernel::Iwave, Boundary::Absorb, "iwave_absorb", iwaveWeights(1.0)},
    Case{Kernel::Custom, Boundary::Reflect, "custom_reflect",
         FilterWeights{0.1f, 0.3f, 0.2f, 0.35f, 0.1f, 0.35f, 0.2f, 0.3f, 0.1f}},
    Case{Kernel::Custom, Boundary::Absorb, "custom8_absorb", presetWeights(Kernel::Eight)},
    // All nine weights differ (so any swapped index shows); this one grows
    // (1.197 a step at Dp 0.97), which the relative comparison does not mind.
    Case{Kernel::Custom, Boundary::Absorb, "asymmetric_absorb",
         FilterWeights{0.11f, 0.23f, 0.17f, 0.29f, 0.05f, 0.31f, 0.19f, 0.37f, 0.28f}, true}};
std::string caseName(const ::testing::TestParamInfo<Case>& info) { return info.param.name; }
INSTANTIATE_TEST_SUITE_P(AllFilters, ConvolvePass, ::testing::ValuesIn(kCases), caseName);

// Issue 20: equation (2)'s flush (|h[t+1]| < 2^-64 stored as 0) on both paths. Before it, a
// dying wave decayed into subnormals, which the CPU kept and the GPU flushed, so the two fields
// parted in the last bits; now no stored height is ever subnormal, and a long run at Dp 0.95
// gives the CPU's bits on the GPU all the way until the waves have died out (to 0, or for some
// filters to a few cells just above 2^-64 that the flush keeps going: kernel 4, iso 0.5).
int differingCells(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  int count = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    count += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
  return count;
}

class DyingWaves : public ::testing::TestWithParam<Case> {};

TEST_P(DyingWaves, KeepTheCpusBitsToTheEnd) {
  SUMYEON_REQUIRE_GL();
  const Case& c = GetParam();
  const int n = 32;
  const float size = 20.0f;
  StepOptions o{c.kernel, 0.95f, c.boundary, 6, c.weights};
  CpuWater cpu(n, size);
  GpuWater gpu(n, size, GpuPrecision::Float32);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  FieldState start = bumpyState(n, size);
  cpu.writeState(start);
  gpu.writeState(start);
  // |lambda| = sqrt(0.95) a step: 0.25 m is below 2^-64 after ln(0.25 / 2^-64) / ln(1 / sqrt(0.95))
  // = 1690 steps (iwave, 1.0 below its bound, a little later).
  const int steps = 2200;
  int differing = 0, firstDiffering = -1;
  for (int k = 1; k <= steps; ++k) {
    cpu.convolve(o);
    gpu.convolve(o);
    if (k % 100 != 0) continue;
    FieldState a = cpu.readState(), b = gpu.readState();
    int d = differingCells(a.current, b.current) + differingCells(a.previous, b.previous);
    if (d && firstDiffering < 0) firstDiffering = k;
    differing += d;
  }
  std::vector<float> h;
  cpu.readHeights(h);
  int zeros = 0;
  for (float v : h) zeros += v == 0.0f;
  std::printf("[ measured ] %s, Dp 0.95, %d steps: %d cells of other bits (first at step %d); then %d of %d "
              "cells 0, peak %g\n", c.name, steps, differing, firstDiffering, zeros, n * n, maxAbs(h));
  EXPECT_EQ(differing, 0) << "first at step " << firstDiffering;
  EXPECT_LT(maxAbs(h), 0x1p-56) << "the waves have died out";
  EXPECT_GT(zeros, n * n * 9 / 10);
}

std::vector<Case> dyingCases() {
  std::vector<Case> out;
  for (const Case& c : kCases)
    if (!c.grows) out.push_back(c);
  return out;
}
INSTANTIATE_TEST_SUITE_P(StableFilters, DyingWaves, ::testing::ValuesIn(dyingCases()), caseName);

}  // namespace
}  // namespace sumyeon::test
