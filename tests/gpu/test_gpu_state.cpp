// The GPU water's state: readback and upload round trips, a lost context rebuilt from a
// snapshot, the normals pass on either backend's texture, precision support, bad input.
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/scene.h"
#include "gpu/field_uploader.h"
#include "gpu/gl_program.h"
#include "gpu/gpu_pass.h"
#include "gpu/gpu_water.h"
#include "gpu_test_env.h"

namespace sumyeon::test {
namespace {

constexpr int kN = 64;
constexpr float kSize = 20.0f;

TEST(GpuState, WriteThenReadIsExact) {
  SUMYEON_REQUIRE_GL();
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  FieldState s = bumpyState(kN, kSize);
  gpu.writeState(s);
  FieldState r = gpu.readState();
  ASSERT_EQ(r.n, kN);
  EXPECT_EQ(maxAbsDiff(s.current, r.current), 0.0);
  EXPECT_EQ(maxAbsDiff(s.previous, r.previous), 0.0);
  EXPECT_EQ(maxAbsDiff(s.fixHeight, r.fixHeight), 0.0);
  std::vector<float> h;
  gpu.readHeights(h);
  EXPECT_EQ(maxAbsDiff(s.current, h), 0.0);
}

TEST(GpuState, WriteOfAnotherGridResizes) {
  SUMYEON_REQUIRE_GL();
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  FieldState s = bumpyState(40, kSize);
  gpu.writeState(s);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  EXPECT_EQ(gpu.n(), 40);
  EXPECT_EQ(maxAbsDiff(s.current, gpu.readState().current), 0.0);
}

TEST(GpuState, BadInputIsRefusedWithAMessage) {
  SUMYEON_REQUIRE_GL();
  GpuWater tiny(1, kSize, GpuPrecision::Float32);
  EXPECT_FALSE(tiny.ok());
  EXPECT_NE(tiny.error().find("grid"), std::string::npos) << tiny.error();
  tiny.convolve(StepOptions{});  // must not crash
  FieldUploader up;
  EXPECT_NE(up.upload(std::vector<float>(10, 0.0f), 4), "");
}

// One error contract for both backends: a state of the wrong size is refused with a message,
// the water is left as it was, and the backend goes on working.
TEST(GpuState, BothBackendsRefuseAWrongSizedStateAlike) {
  SUMYEON_REQUIRE_GL();
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  CpuWater cpu(kN, kSize);
  FieldState good = bumpyState(kN, kSize);
  for (WaterBackend* w : {static_cast<WaterBackend*>(&cpu), static_cast<WaterBackend*>(&gpu)}) {
    ASSERT_EQ(w->writeState(good), "") << w->name();
    for (int which = 0; which < 4; ++which) {
      FieldState bad = good;
      if (which == 0) bad.previous.pop_back();
      if (which == 1) bad.current.push_back(0.0f);
      if (which == 2) bad.fixHeight.clear();
      if (which == 3) bad.n = kN + 1;
      std::string e = w->writeState(bad);
      EXPECT_NE(e.find("writeState"), std::string::npos) << w->name() << ": " << e;
      FieldState now = w->readState();
      EXPECT_EQ(now.n, kN) << w->name();
      EXPECT_EQ(now.current, good.current) << w->name() << " changed by a refused state";
    }
    w->convolve(StepOptions{});  // still working: the next pass runs
    std::vector<float> h;
    w->readHeights(h);
    EXPECT_NE(h, good.current) << w->name();
  }
  EXPECT_TRUE(gpu.ok()) << gpu.error();
  std::vector<float> a, b;
  cpu.readHeights(a);
  gpu.readHeights(b);
  EXPECT_EQ(a, b);  // and both took the same step
}

// A lost context mid-flight: forget the GL objects, rebuild, restore the last snapshot;
// the water and the fish in the air go on exactly as if nothing had happened.
TEST(GpuState, AbandonRebuildWriteStateContinuesIdentically) {
  SUMYEON_REQUIRE_GL();
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 96), "");
  applyScenarioPreset(p, Scenario::Fish);
  ASSERT_EQ(p.set(ParamId::Damping, 0.99), "");  // long-lived waves, so there is much to compare
  auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  GpuWater* gpuWater = water.get();
  Scene cpu(p), gpu(p, std::move(water));
  cpu.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  gpu.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  for (int k = 0; k < 40; ++k) { cpu.step(); gpu.step(); }
  ASSERT_EQ(gpu.history()[0].contacts, 1);  // the fish is in the air: it left, not yet back
  ASSERT_FALSE(gpu.history()[0].touching);
  FieldState snapshot = gpu.water().readState();
  // NOTE: a real loss deletes the objects itself; here they leak, which is the point.
  gpuWater->abandonGlObjects();
  ASSERT_TRUE(gpuWater->rebuild()) << gpuWater->error();
  EXPECT_EQ(maxAbs(gpuWater->readState().current), 0.0);  // rebuilt at rest
  gpuWater->writeState(snapshot);
  for (int k = 0; k < 120; ++k) { cpu.step(); gpu.step(); }
  std::vector<float> hc, hg;
  cpu.heights(hc);
  gpu.heights(hg);
  std::printf("[ measured ] after rebuild: peak %.6g, max |cpu - gpu| %.3g, fish contacts %d\n",
              maxAbs(hc), maxAbsDiff(hc, hg), gpu.history()[0].contacts);
  EXPECT_GT(maxAbs(hc), 2e-4);
  EXPECT_LE(maxAbsDiff(hc, hg), kRelativeTolerance * maxAbs(hc));
  EXPECT_EQ(gpu.history()[0].contacts, cpu.history()[0].contacts);
  EXPECT_GE(cpu.history()[0].contacts, 2);  // it came back down after the loss
}

TEST(Support, Float32TargetsOnThisContext) {
  SUMYEON_REQUIRE_GL();
  GpuSupport s = detectGpuSupport();
  std::printf("[ measured ] GL_RENDERER %s; %s\n", s.renderer.c_str(), s.reason.c_str());
  EXPECT_FALSE(s.renderer.empty());
  EXPECT_TRUE(s.float32) << s.reason;
  EXPECT_FALSE(s.reason.empty());
}

TEST(Support, HalfFloatTargetsRunTheSameSteps) {
  SUMYEON_REQUIRE_GL();
  if (!detectGpuSupport().float16) FAIL() << "RG16F render targets are not complete here";
  GpuWater half(kN, kSize, GpuPrecision::Float16);
  ASSERT_TRUE(half.ok()) << half.error();
  CpuWater cpu(kN, kSize);
  FieldState s = bumpyState(kN, kSize);
  cpu.writeState(s);
  half.writeState(s);
  for (int k = 0; k < 60; ++k) { cpu.convolve(StepOptions{}); half.convolve(StepOptions{}); }
  std::vector<float> hc, hh;
  cpu.readHeights(hc);
  half.readHeights(hh);
  double rel = maxAbsDiff(hc, hh) / maxAbs(hc);
  std::printf("[ measured ] RG16F after 60 steps: max |cpu - half| / peak %.3g\n", rel);
  EXPECT_GT(rel, 0.0);    // it really is half precision
  EXPECT_LT(rel, 0.05);   // and still the same wave
}

TEST(Programs, MissingShaderIsNamedInTheError) {
  SUMYEON_REQUIRE_GL();
  GlProgram program;
  std::string e = program.build("fullscreen", "no_such_shader");
  EXPECT_NE(e.find("no_such_shader"), std::string::npos) << e;
  EXPECT_EQ(program.id(), 0u);
  EXPECT_NE(shaderSource("convolve"), nullptr);  // embedded at build time
}

TEST(Passes, RestoreTheCallersGlState) {
  SUMYEON_REQUIRE_GL();
  GpuWater gpu(kN, kSize, GpuPrecision::Float32);
  RenderTarget mine;
  ASSERT_EQ(createTarget(mine, 8, 8, GL_RGBA8, GL_RGBA, nullptr), "");
  glBindFramebuffer(GL_FRAMEBUFFER, mine.framebuffer);
  glViewport(1, 2, 3, 4);
  glEnable(GL_BLEND);
  gpu.convolve(StepOptions{});
  gpu.imprint({{0.0f, 0.0f, 0.0f, 1.0f, -1.0f, 0.0f}});
  gpu.capture({{0.0f, 0.0f, 1.0f}});
  GLint fb = 0, vp[4] = {0, 0, 0, 0};
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &fb);
  glGetIntegerv(GL_VIEWPORT, vp);
  EXPECT_EQ(static_cast<GLuint>(fb), mine.framebuffer);
  EXPECT_EQ(vp[0], 1); EXPECT_EQ(vp[1], 2); EXPECT_EQ(vp[2], 3); EXPECT_EQ(vp[3], 4);
  EXPECT_TRUE(glIsEnabled(GL_BLEND));
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  destroyTarget(mine);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(Bench, PassesTakeMeasurableTime) {
  SUMYEON_REQUIRE_GL();
  GpuWater gpu(128, kSize, GpuPrecision::Float32);
  double conv = gpu.benchmarkPass(false, 5), copy = gpu.benchmarkPass(true, 5);
  std::printf("[ measured ] 128^2 on this context: convolve %.4f ms, copy %.4f ms\n", conv, copy);
  EXPECT_GT(conv, 0.0);
  EXPECT_GT(copy, 0.0);
}

}  // namespace
}  // namespace sumyeon::test
