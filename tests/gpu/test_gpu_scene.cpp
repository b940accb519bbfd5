// Equivalence of the two backends on the paper's experiments (section V): the same Params
// and bodies drive a Scene on CpuWater and one on GpuWater; h[t] must agree to float32
// rounding, 1e-5 of the field's peak, for each filter, each border, cannon and fish.
#include <cstdio>
#include <memory>
#include <string>

#include "core/mirrored_water.h"
#include "core/scene.h"
#include "gpu_equivalence.h"
#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

struct Case {
  Scenario scenario;
  const char* kernel;    // "4" | "8" | "iso" | "custom" | "iwave"
  const char* boundary;  // "reflect" | "absorb"
};

std::string caseName(const Case& c) {
  return std::string(scenarioName(c.scenario)) + "_k" + c.kernel + "_" + c.boundary;
}

// gtest prints the parameter in the test's CTest name: make it words, not bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << caseName(c); }

Params paramsFor(const Case& c) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, 128), "");
  EXPECT_EQ(p.setText(ParamId::Kernel, c.kernel), "");
  if (std::string(c.kernel) == "custom") {
    // A filter symmetric only under the half turn (sum 2; stable at Dp 1).
    const double w[9] = {0.1, 0.3, 0.2, 0.35, 0.1, 0.35, 0.2, 0.3, 0.1};
    EXPECT_EQ(p.setWeights(w, 9), "");
  }
  EXPECT_EQ(p.setText(ParamId::Boundary, c.boundary), "");
  applyScenarioPreset(p, c.scenario);  // cannon: AF 0, Dp 0.95; fish: AF -0.3, Dp 0.90
  return p;
}

void startBodies(Scene& scene, Scenario s) {
  if (s == Scenario::Cannon) scene.fire();
  else scene.jumpFish(fishFrom(scene.params(), 0.0f, 0.0f, 0.0f));
}

class SceneEquivalence : public ::testing::TestWithParam<Case> {};

TEST_P(SceneEquivalence, GpuMatchesCpu) {
  SUMYEON_REQUIRE_GL();
  const Case c = GetParam();
  Params p = paramsFor(c);
  auto gpuWater = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  ASSERT_TRUE(gpuWater->ok()) << gpuWater->error();
  Scene cpu(p, std::make_unique<CpuWater>(p.grid(), p.size()));
  Scene gpu(p, std::move(gpuWater));
  startBodies(cpu, c.scenario);
  startBodies(gpu, c.scenario);
  double worst = 0.0, peak = 0.0;
  std::vector<float> hc, hg;
  for (int k = 0; k < 200; ++k) {
    cpu.step();
    gpu.step();
    if (k % 20 != 19) continue;
    cpu.heights(hc);
    gpu.heights(hg);
    double stepPeak = maxAbs(hc);
    if (stepPeak > 0.0) worst = std::max(worst, maxAbsDiff(hc, hg) / stepPeak);
    peak = std::max(peak, stepPeak);
  }
  ASSERT_FALSE(cpu.history().empty());
  ASSERT_TRUE(cpu.history()[0].firstImpact.has_value()) << "the body never met the water";
  int impact = cpu.history()[0].firstImpact->step;
  ASSERT_TRUE(gpu.history()[0].firstImpact.has_value());
  EXPECT_EQ(gpu.history()[0].firstImpact->step, impact);
  std::printf("[ measured ] %s: impact step %d, peak |h| %.6g m, max |cpu - gpu| / peak %.3g\n",
              caseName(c).c_str(), impact, peak, worst);
  EXPECT_GT(peak, 1e-3) << "the field stayed flat: nothing was compared";
  EXPECT_LE(worst, kRelativeTolerance);
}

INSTANTIATE_TEST_SUITE_P(
    Presets, SceneEquivalence,
    ::testing::Values(Case{Scenario::Cannon, "8", "reflect"}, Case{Scenario::Cannon, "8", "absorb"},
                      Case{Scenario::Cannon, "4", "reflect"}, Case{Scenario::Cannon, "4", "absorb"},
                      Case{Scenario::Fish, "8", "reflect"}, Case{Scenario::Fish, "8", "absorb"},
                      Case{Scenario::Fish, "4", "reflect"}, Case{Scenario::Fish, "4", "absorb"},
                      Case{Scenario::Cannon, "iso", "absorb"}, Case{Scenario::Fish, "custom", "reflect"},
                      Case{Scenario::Cannon, "iwave", "reflect"}),
    [](const ::testing::TestParamInfo<Case>& info) { return caseName(info.param); });

// The context-loss snapshot's CPU copy (core/mirrored_water.h) follows the GPU water: after
// the cannon's and the fish's runs its three fields are the GPU's to the backends' rounding,
// read back at the end (h[t], h[t-1], and fixHeight, Table 1's captured heights).
TEST(MirroredGpu, TheCopyHoldsTheGpuStateForCannonAndFish) {
  SUMYEON_REQUIRE_GL();
  double fixSeen = 0.0;
  for (Scenario s : {Scenario::Cannon, Scenario::Fish}) {
    Params p = paramsFor(Case{s, "8", "absorb"});
    auto gpuWater = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
    ASSERT_TRUE(gpuWater->ok()) << gpuWater->error();
    auto owned = std::make_unique<MirroredWater>(std::move(gpuWater), p.grid(), p.size());
    MirroredWater* water = owned.get();
    Scene scene(p, std::move(owned));
    startBodies(scene, s);
    double worst[3] = {0, 0, 0}, peaks[3] = {0, 0, 0};
    for (int k = 1; k <= 200; ++k) {
      scene.step();
      if (k % 50 != 0) continue;
      FieldState gpu = water->primary().readState(), copy;
      water->copyMirror(copy);
      const std::vector<float>* g[] = {&gpu.current, &gpu.previous, &gpu.fixHeight};
      const std::vector<float>* c[] = {&copy.current, &copy.previous, &copy.fixHeight};
      for (int f = 0; f < 3; ++f) {
        double stepPeak = maxAbs(*g[f]);
        peaks[f] = std::max(peaks[f], stepPeak);
        if (stepPeak > 0.0) worst[f] = std::max(worst[f], maxAbsDiff(*g[f], *c[f]) / stepPeak);
      }
    }
    std::printf("[ measured ] %s: copy vs gpu, relative h[t] %.3g, h[t-1] %.3g, fix %.3g (peaks %.3g %.3g %.3g)\n",
                scenarioName(s), worst[0], worst[1], worst[2], peaks[0], peaks[1], peaks[2]);
    EXPECT_GT(peaks[0], 1e-3) << scenarioName(s) << ": waves to compare";
    fixSeen = std::max(fixSeen, peaks[2]);
    for (int f = 0; f < 3; ++f) EXPECT_LE(worst[f], kRelativeTolerance) << scenarioName(s) << " field " << f;
  }
  EXPECT_GT(fixSeen, 0.0) << "a body's captured heights to compare (the fish's, in contact at a sampled step)";
}

}  // namespace
}  // namespace sumyeon::test

namespace sumyeon::test {
namespace {

// The helper the web glue calls for the browser suite gives the numbers the tests above see.
TEST(CompareBackends, ReportsTheSameCriterionForTheBrowserSuite) {
  SUMYEON_REQUIRE_GL();
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 128), "");
  applyScenarioPreset(p, Scenario::Cannon);
  EquivalenceResult cannon = compareBackends(p, Scenario::Cannon, 160);
  EquivalenceResult dent = compareBackends(p, Scenario::None, 100);
  std::printf("[ measured ] compareBackends cannon %s\n[ measured ] compareBackends dent %s\n",
              toJson(cannon).c_str(), toJson(dent).c_str());
  EXPECT_EQ(cannon.error, "");
  // The impact it reports is the CPU scene's own.
  Scene reference(p);
  reference.fire();
  for (int k = 0; k < 160; ++k) reference.step();
  ASSERT_TRUE(reference.history()[0].firstImpact.has_value());
  EXPECT_EQ(cannon.impactStep, reference.history()[0].firstImpact->step);
  EXPECT_GT(cannon.peak, 1e-3);
  EXPECT_LE(cannon.relative, kRelativeTolerance);
  EXPECT_GT(dent.peak, 1e-3);
  EXPECT_LE(dent.relative, kRelativeTolerance);
  EXPECT_EQ(dent.impactStep, -1);
}

// The filter lab on the GPU backend: an allowed unstable filter is stopped at the same step
// on both backends, before any NaN, with the same report.
TEST(FilterLab, AllowedBlowUpStopsAtTheSameStepOnTheGpu) {
  SUMYEON_REQUIRE_GL();
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 64), "");
  ASSERT_EQ(p.set(ParamId::Damping, 1.0), "");
  ASSERT_EQ(p.setText(ParamId::Boundary, "reflect"), "");
  ASSERT_EQ(p.setText(ParamId::Kernel, "iso"), "");
  ASSERT_EQ(p.set(ParamId::IsoSpeed, 1.0), "");
  ASSERT_FALSE(p.checkConsistency().empty());
  ASSERT_EQ(p.setText(ParamId::AllowUnstable, "yes"), "");
  auto gpuWater = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  ASSERT_TRUE(gpuWater->ok()) << gpuWater->error();
  Scene cpu(p, std::make_unique<CpuWater>(p.grid(), p.size()));
  Scene gpu(p, std::move(gpuWater));
  cpu.addDent(0.0f, 0.0f, 0.01f, 1.0f);
  gpu.addDent(0.0f, 0.0f, 0.01f, 1.0f);
  std::vector<float> h;
  for (int k = 0; k < 200 && gpu.stopped().empty(); ++k) {
    cpu.step();
    gpu.step();
    gpu.heights(h);
    for (float v : h) ASSERT_TRUE(std::isfinite(v)) << "step " << k;
  }
  std::printf("[ measured ] gpu: %s\n", gpu.stopped().c_str());
  ASSERT_FALSE(gpu.stopped().empty());
  EXPECT_EQ(gpu.steps(), cpu.steps());
  EXPECT_EQ(gpu.stopped(), cpu.stopped());
}

}  // namespace
}  // namespace sumyeon::test
