// Table 1 on the GPU, pass by pass: the capture pass (step 1) and the imprint pass (steps 4
// and 6) against applyCaptures / applyImprints on the same field, value for value.
#include <cstdio>

#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

constexpr int kN = 96;
constexpr float kSize = 20.0f;

int cellsChanged(const std::vector<float>& before, const std::vector<float>& after) {
  int count = 0;
  for (size_t i = 0; i < before.size(); ++i) count += before[i] != after[i];
  return count;
}

TEST(CapturePass, MatchesApplyCapturesOverSeveralPasses) {
  SUMYEON_REQUIRE_GL();
  CpuWater cpu(kN, kSize);
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  FieldState start = bumpyState(kN, kSize);
  cpu.writeState(start);
  gpu.writeState(start);
  // 20 discs: more than one pass holds (16), some off the grid's edge, one tiny.
  std::vector<CaptureDisk> disks;
  for (int k = 0; k < 20; ++k)
    disks.push_back({-9.5f + 1.0f * k, 4.0f - 0.6f * k, 0.3f + 0.05f * k});
  disks.push_back({0.0f, 0.0f, 0.01f});
  cpu.capture(disks);
  gpu.capture(disks);
  FieldState c = cpu.readState(), g = gpu.readState();
  int changed = cellsChanged(start.fixHeight, c.fixHeight);
  double diff = maxAbsDiff(c.fixHeight, g.fixHeight);
  std::printf("[ measured ] capture: %d cells captured, max |cpu - gpu| %.3g\n", changed, diff);
  EXPECT_GT(changed, 200);
  EXPECT_EQ(diff, 0.0);
  EXPECT_EQ(maxAbsDiff(c.current, g.current), 0.0);  // h[t] untouched
}

std::vector<Imprint> mixedImprints() {
  // Overlapping dents and bulges with different AF and travel, in the order the scene would
  // list them.
  return {
      {1.0f, -0.1f, -2.0f, 0.8f, -1.0f, 0.0f, -0.08f},   {1.3f, -0.25f, -2.2f, 0.6f, -1.0f, -0.3f, -0.08f},
      {-3.0f, 0.05f, 3.0f, 1.2f, 1.0f, 0.4f, 0.05f},     {-3.4f, 0.2f, 3.1f, 0.9f, 1.0f, -0.3f, 0.05f},
      {-3.2f, -0.05f, 2.8f, 0.5f, -1.0f, 0.2f, -0.02f},  {9.8f, 0.0f, 9.8f, 0.7f, -1.0f, 0.0f, -0.1f},
      {5.0f, 0.4f, -5.0f, 0.3f, 1.0f, 0.0f, 0.1f}};       // the last one floats above: no effect
}

TEST(ImprintPass, MatchesApplyImprintsForEveryFormEdgeAndRim) {
  SUMYEON_REQUIRE_GL();
  const char* forms[] = {"offset", "push", "body", "share"};
  for (int form = 0; form < 4; ++form)
    for (Kernel kernel : {Kernel::Four, Kernel::Eight, Kernel::Custom})
      for (float softness : {0.0f, 3.0f})
        for (bool keep : {false, true}) {
          CpuWater cpu(kN, kSize);
          GpuWater gpu(kN, kSize, GpuPrecision::Float32);
          ASSERT_TRUE(gpu.ok()) << gpu.error();
          FieldState start = bumpyState(kN, kSize);
          cpu.writeState(start);
          gpu.writeState(start);
          ImprintOptions o;
          o.form = static_cast<AfForm>(form);
          o.kernel = kernel;
          // The general filter: all nine weights differ, so a swapped index shows.
          o.weights = FilterWeights{0.11f, 0.23f, 0.17f, 0.29f, 0.05f, 0.31f, 0.19f, 0.37f, 0.28f};
          o.softness = softness;
          o.keepVolume = keep;
          cpu.imprint(mixedImprints(), o);
          gpu.imprint(mixedImprints(), o);
          FieldState c = cpu.readState(), g = gpu.readState();
          int changed = cellsChanged(start.current, c.current);
          double dCur = maxAbsDiff(c.current, g.current), dPrev = maxAbsDiff(c.previous, g.previous);
          std::printf("[ measured ] imprint %s k%d soft %.0f %s: %d cells changed, max |cpu - gpu| "
                      "h[t] %.3g, h[t-1] %.3g\n", forms[form], kernel == Kernel::Eight ? 8 : kernel == Kernel::Four ? 4 : 0,
                      softness, keep ? "keep" : "free", changed, dCur, dPrev);
          EXPECT_GT(changed, keep ? 300 : 100);
          EXPECT_LE(dCur, kRelativeTolerance * maxAbs(c.current));
          EXPECT_LE(dPrev, kRelativeTolerance * maxAbs(c.previous));
        }
}

TEST(ImprintPass, FullUniformArrayOfImprints) {
  SUMYEON_REQUIRE_GL();
  CpuWater cpu(kN, kSize);
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  FieldState start = bumpyState(kN, kSize);
  cpu.writeState(start);
  gpu.writeState(start);
  std::vector<Imprint> many;  // kMaxImprints swept spheres along a line, as a fast shell makes
  for (int k = 0; k < kMaxImprints; ++k)
    many.push_back({-8.0f + 0.25f * k, -0.1f - 0.002f * k, 1.0f, 0.4f, -1.0f, 0.1f, -0.3f});
  ImprintOptions o;  // the playground's defaults: form body, soft edge, rim
  o.softness = 3.0f;
  o.keepVolume = true;
  cpu.imprint(many, o);
  gpu.imprint(many, o);
  FieldState c = cpu.readState(), g = gpu.readState();
  EXPECT_GT(cellsChanged(start.current, c.current), 300);
  EXPECT_LE(maxAbsDiff(c.current, g.current), kRelativeTolerance * maxAbs(c.current));
  EXPECT_LE(maxAbsDiff(c.previous, g.previous), kRelativeTolerance * maxAbs(c.previous));
}

TEST(ImprintPass, EmptyListsChangeNothing) {
  SUMYEON_REQUIRE_GL();
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  FieldState start = bumpyState(kN, kSize);
  gpu.writeState(start);
  gpu.capture({});
  gpu.imprint({});
  FieldState g = gpu.readState();
  EXPECT_EQ(maxAbsDiff(start.current, g.current), 0.0);
  EXPECT_EQ(maxAbsDiff(start.previous, g.previous), 0.0);
  EXPECT_EQ(maxAbsDiff(start.fixHeight, g.fixHeight), 0.0);
}

}  // namespace
}  // namespace sumyeon::test
