// The convolution pass (equations 1-2) against HeightField::step, pass by pass.
#include <cstdio>

#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

struct Case {
  Kernel kernel;
  Boundary boundary;
  const char* name;
  FilterWeights weights = presetWeights(Kernel::Eight);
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

INSTANTIATE_TEST_SUITE_P(
    AllFilters, ConvolvePass,
    ::testing::Values(Case{Kernel::Eight, Boundary::Reflect, "k8_reflect"},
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
                           FilterWeights{0.11f, 0.23f, 0.17f, 0.29f, 0.05f, 0.31f, 0.19f, 0.37f, 0.28f}}),
    [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace sumyeon::test
