// The time-averaged intensity on the GPU (gpu_intensity.cpp, shaders/intensity.glsl): the
// sums of h^2 a pass adds each step, read back once, against the CPU's sums in double over
// the same (bit-identical) fields: within float32 rounding of the sum. Through a reset, a
// restart and a lost context (the sums start again, the mean stays a mean).
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "core/scene.h"
#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

Params labParams() {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, 64), "");
  EXPECT_EQ(p.set(ParamId::Damping, 0.998), "");
  return p;
}

void addSources(Scene& scene) {
  const Params& p = scene.params();
  double lambda = 10.0 * p.size() / (p.grid() - 1.0), f = phaseSpeedAt(lambda, p) / lambda;
  for (double x : {-2.0, 2.0}) {
    LabItem s;
    s.kind = LabKind::Source, s.x0 = x, s.z0 = -3, s.f = f, s.a = 0.02;
    std::string e;
    ASSERT_GE(scene.addLabItem(s, &e), 0) << e;
  }
  LabItem wall;
  wall.kind = LabKind::Slits, wall.x0 = -10, wall.z0 = 1, wall.x1 = 10, wall.z1 = 1, wall.n = 2, wall.w = 0.8, wall.d = 3;
  ASSERT_GE(scene.addLabItem(wall), 0);
}

// The largest difference of the two means, relative to the largest mean.
double relativeDiff(const std::vector<float>& a, const std::vector<float>& b, double& peak) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0;
  peak = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    d = std::max(d, std::fabs(static_cast<double>(a[i]) - b[i]));
    peak = std::max(peak, static_cast<double>(std::fabs(a[i])));
  }
  return peak > 0 ? d / peak : d;
}

TEST(IntensityOnTheGpu, SumsOfHSquaredMatchTheCpus) {
  SUMYEON_REQUIRE_GL();
  Params p = labParams();
  auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  ASSERT_TRUE(water->ok()) << water->error();
  GpuWater* gpuWater = water.get();
  Scene cpu(p), gpu(p, std::move(water));
  addSources(cpu);
  addSources(gpu);
  ASSERT_EQ(cpu.startIntensity(40), "");
  ASSERT_EQ(gpu.startIntensity(40), "");
  for (int k = 0; k < 400; ++k) { cpu.step(); gpu.step(); }
  std::vector<float> a, b;
  ASSERT_EQ(cpu.intensity(a), 360);
  ASSERT_EQ(gpu.intensity(b), 360);
  ASSERT_NE(gpuWater->squaresTexture(), 0u);
  double peak = 0, rel = relativeDiff(a, b, peak);
  std::printf("[ measured ] intensity, grid 64, 360 steps: GPU against CPU %.3g of the peak mean %.4g m^2\n", rel, peak);
  EXPECT_GT(peak, 1e-5);
  // 360 float32 additions, each rounding to 2^-24 of the sum: measured 3e-7 of the peak.
  EXPECT_LT(rel, 1e-5);

  // Started again: both restart; then a lost context takes the GPU's sums, which start again
  // from zero with their count (a mean of the steps since).
  ASSERT_EQ(cpu.startIntensity(), "");
  ASSERT_EQ(gpu.startIntensity(), "");
  for (int k = 0; k < 50; ++k) { cpu.step(); gpu.step(); }
  ASSERT_EQ(gpu.intensity(b), 50);
  cpu.intensity(a);
  EXPECT_LT(relativeDiff(a, b, peak), 1e-4);
  FieldState snapshot = gpu.water().readState();
  gpuWater->abandonGlObjects();
  ASSERT_TRUE(gpuWater->rebuild()) << gpuWater->error();
  ASSERT_EQ(gpuWater->writeState(snapshot), "");
  EXPECT_EQ(gpu.intensitySteps(), 0);
  for (int k = 0; k < 10; ++k) gpu.step();
  EXPECT_EQ(gpu.intensity(b), 10);
  EXPECT_GT(maxAbs(b), 0.0);
  gpu.reset();
  EXPECT_EQ(gpu.intensitySteps(), 0);
}

}  // namespace
}  // namespace sumyeon::test
