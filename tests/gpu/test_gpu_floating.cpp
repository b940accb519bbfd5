// The floating bodies on both backends (issue 10): the water each floater feels comes from
// WaterBackend::requestSamples/takeSamples, read in place on the CPU and by a gather pass with
// an asynchronous pixel-pack readback on the GPU. Waiting for the samples, the two backends
// must give the same trajectories (within 1 mm over 10 s); without waiting (the page's frame
// loop) the GPU answers when its fence says so (on llvmpipe that is by the next step; in a
// browser often a frame later) and the floaters still ride the same waves.
#include <memory>

#include "core/scene.h"
#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

Params floatParams(int grid) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, grid), "");
  EXPECT_EQ(p.set(ParamId::Size, 12.0), "");
  return p;
}

void populate(Scene& s) {
  FloatSpec buoy{BodyKind::Buoy, 2.0f, 0.5f, 0.0f, std::nullopt, glm::vec3(0.0f)};
  FloatSpec boat{BodyKind::Boat, -2.5f, -1.0f, 60.0f, std::nullopt, glm::vec3(0.0f)};
  FloatSpec duck{BodyKind::Duck, 0.5f, -2.5f, -90.0f, 0.6f, glm::vec3(0.5f, 0.0f, 0.0f)};  // thrown in
  for (const FloatSpec& f : {buoy, boat, duck}) ASSERT_GE(s.addFloater(f), 0);
  s.dropSphere({0.0f, 0.5f, 0.4f, 2.0f, 1500.0f});
}

// The largest distance between the same body's positions, over every step.
double runBoth(Scene& cpu, Scene& gpu, int steps, double& moved) {
  double worst = 0.0;
  moved = 0.0;
  std::vector<glm::vec3> start;
  for (const Body& b : cpu.bodies()) start.push_back(b.position);
  for (int k = 0; k < steps; ++k) {
    cpu.step();
    gpu.step();
    EXPECT_EQ(cpu.bodies().size(), gpu.bodies().size());
    for (size_t i = 0; i < std::min(cpu.bodies().size(), gpu.bodies().size()); ++i) {
      const Body &a = cpu.bodies()[i], &b = gpu.bodies()[i];
      if (a.motion != Motion::Float) continue;
      worst = std::max(worst, static_cast<double>(glm::length(a.position - b.position)));
      moved = std::max(moved, static_cast<double>(glm::length(a.position - start[i])));
    }
  }
  return worst;
}

TEST(GpuFloating, TrajectoriesMatchTheCpuWithin1mmOver10s) {
  SUMYEON_REQUIRE_GL();
  for (int grid : {96, 128}) {
    Params p = floatParams(grid);
    auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
    ASSERT_TRUE(water->ok()) << water->error();
    Scene cpu(p, std::make_unique<CpuWater>(p.grid(), p.size()));
    Scene gpu(p, std::move(water));
    populate(cpu);
    populate(gpu);
    double moved = 0.0;
    double worst = runBoth(cpu, gpu, 600, moved);
    EXPECT_LT(worst, 1e-3) << "grid " << grid;
    EXPECT_GT(moved, 0.05) << "the floaters moved (the wave reached them)";
    EXPECT_EQ(gpu.lateSamples(), 0);
    std::printf("grid %d: CPU vs GPU floaters within %.3g m over 10 s (moved up to %.3f m)\n", grid, worst, moved);
  }
}

TEST(GpuFloating, WithoutWaitingTheWavesStillCarryTheFloaters) {
  SUMYEON_REQUIRE_GL();
  Params p = floatParams(128);
  auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  ASSERT_TRUE(water->ok()) << water->error();
  Scene cpu(p, std::make_unique<CpuWater>(p.grid(), p.size()));
  Scene gpu(p, std::move(water));
  gpu.setSampleWait(false);
  populate(cpu);
  populate(gpu);
  double moved = 0.0;
  double worst = runBoth(cpu, gpu, 600, moved);
  // The answer comes when the fence says so, a step late or more where the GPU is slower than
  // the steps: then not bit for bit, but the same waves carry the floaters the same way.
  EXPECT_LT(worst, 0.05);
  EXPECT_GT(moved, 0.05);
  for (const Body& b : gpu.bodies()) EXPECT_TRUE(std::isfinite(b.position.y) && b.sampled);
  std::printf("no wait: %d of 600 steps went on with older samples; within %.3g m of the CPU\n", gpu.lateSamples(), worst);
}

}  // namespace
// floatCoupling pressure (core/float_pressure.h): the displace pass (shaders/displace.glsl)
// gives the CPU's bits, with a thrown duck and a drop, and with more pressing spheres than one
// pass takes (14 boats: 84 spheres, two batches), on an odd and an even grid.
TEST(GpuFloating, ThePressurePassGivesTheCpusBits) {
  SUMYEON_REQUIRE_GL();
  for (int grid : {96, 129})
    for (bool crowd : {false, true}) {
      Params p = floatParams(grid);
      ASSERT_EQ(p.setText(ParamId::FloatCoupling, "pressure"), "");
      auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
      ASSERT_TRUE(water->ok()) << water->error();
      Scene cpu(p, std::make_unique<CpuWater>(p.grid(), p.size()));
      Scene gpu(p, std::move(water));
      for (Scene* s : {&cpu, &gpu}) {
        if (!crowd) {
          populate(*s);
          continue;
        }
        for (int k = 0; k < 14; ++k)
          ASSERT_GE(s->addFloater({BodyKind::Boat, -4.5f + 1.3f * (k % 7), k < 7 ? -2.0f : 2.0f, 20.0f * k, std::nullopt, glm::vec3(0.0f)}), 0);
      }
      std::vector<float> a, b;
      size_t differing = 0;
      for (int k = 1; k <= 240; ++k) {
        cpu.step();
        gpu.step();
        if (k % 40) continue;
        cpu.heights(a);
        gpu.heights(b);
        ASSERT_EQ(a.size(), b.size());
        for (size_t i = 0; i < a.size(); ++i) differing += a[i] != b[i];
      }
      EXPECT_EQ(differing, 0u) << "grid " << grid << (crowd ? ", 14 boats" : "");
      float deepest = 0.0f;
      for (float v : a) deepest = std::min(deepest, v);
      EXPECT_LT(deepest, -0.05f) << "the hulls press the water";
      std::printf("pressure, grid %d%s: %zu differing heights in 6 checks; deepest %.3f m\n", grid, crowd ? ", 14 boats" : "",
                  differing, deepest);
    }
}

}  // namespace sumyeon::test
