// Probes on the GPU (core/probes.h, gpu/gpu_probes.h): the ring read back once a "frame"
// gives every step's heights, the CPU's to float rounding, with frames of 1, 3 and 200 steps
// (a ring that fills within a frame), and a probe added and one removed on the way.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

using namespace sumyeon;

TEST(ProbesOnTheGpu, EveryStepAsOnTheCpu) {
  SUMYEON_REQUIRE_GL();
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 80), "");
  ASSERT_EQ(p.set(ParamId::Size, 12), "");
  auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  ASSERT_TRUE(water->ok()) << water->error();
  GpuWater* gpuWater = water.get();
  Scene cpu(p), gpu(p, std::move(water));
  LabItem src;
  src.kind = LabKind::Source;
  src.x0 = 1.3, src.z0 = -0.8, src.f = 1.5, src.a = 0.02;
  for (Scene* s : {&cpu, &gpu}) {
    std::string e;
    ASSERT_GE(s->addLabItem(src, &e), 0) << e;
    ASSERT_EQ(s->addProbe(0.41, -2.17, &e), 0) << e;
    ASSERT_EQ(s->addProbe(-1.9, 1.33, &e), 1) << e;
  }
  int steps = 0;
  auto frame = [&](int n) {
    for (int k = 0; k < n; ++k) { cpu.step(); gpu.step(); }
    gpuWater->endFrame();
    steps += n;
  };
  for (int f = 0; f < 40; ++f) frame(f % 2 ? 3 : 1);
  frame(200);  // more than the ring's 128 rows in one frame
  for (Scene* s : {&cpu, &gpu}) { std::string e; ASSERT_EQ(s->addProbe(2.2, 2.9, &e), 2) << e; }
  for (int f = 0; f < 20; ++f) frame(2);
  for (Scene* s : {&cpu, &gpu}) ASSERT_TRUE(s->removeProbe(0));
  for (int f = 0; f < 10; ++f) frame(3);
  const ProbeRecorder& a = cpu.probeLog();
  const ProbeRecorder& b = gpu.probeLog(true);
  ASSERT_EQ(a.steps(), b.steps());
  // None lost where the probes changed: the rows in flight keep the layout they were asked under.
  EXPECT_EQ(static_cast<int>(a.steps().size()), steps);
  ASSERT_EQ(a.probes().size(), 2u);
  double worst = 0, peak = 0;
  for (size_t k = 0; k < 2; ++k) {
    std::vector<float> ha = a.heights(k), hb = b.heights(k);
    ASSERT_EQ(ha.size(), hb.size());
    for (size_t i = 0; i < ha.size(); ++i) {
      if (std::isnan(ha[i])) { EXPECT_TRUE(std::isnan(hb[i])) << i; continue; }
      worst = std::max(worst, static_cast<double>(std::fabs(ha[i] - hb[i])));
      peak = std::max(peak, static_cast<double>(std::fabs(ha[i])));
    }
  }
  std::printf("[ measured ] probes on the gpu: %zu steps, peak %.4g m, worst difference %.3g m\n", a.steps().size(), peak, worst);
  EXPECT_GT(peak, 1e-3);
  EXPECT_LE(worst, 1e-6 * std::max(1.0, peak));
}
