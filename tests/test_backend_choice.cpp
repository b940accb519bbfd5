// Which water backend `auto` takes (src/app/backend_choice.h): the GPU path where float render
// targets work, except on a software rasteriser, where the CPU core is faster; an explicit
// choice is kept wherever it can run. Renderer names as real browsers and drivers report them.
#include <gtest/gtest.h>

#include "app/backend_choice.h"

namespace sumyeon {
namespace {

const char* kSwiftShader = "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero) (0x0000C0DE)), SwiftShader driver)";
const char* kLlvmpipe = "llvmpipe (LLVM 15.0.6, 256 bits)";
const char* kIntel = "ANGLE (Intel, Mesa Intel(R) UHD Graphics 620 (KBL GT2), OpenGL 4.6)";
const char* kNvidia = "ANGLE (NVIDIA, NVIDIA GeForce RTX 3060 Direct3D11 vs_5_0 ps_5_0, D3D11)";

GlCaps caps(const char* renderer, bool float32 = true, bool float16 = true) {
  GlCaps c;
  c.renderer = renderer;
  c.floatTargets = float32;
  c.halfFloatTargets = float16;
  return c;
}

TEST(BackendChoice, SoftwareRasterisersByName) {
  for (const char* r : {kSwiftShader, kLlvmpipe, "softpipe", "Microsoft Basic Render Driver", "Google SwiftShader"})
    EXPECT_TRUE(isSoftwareRenderer(r)) << r;
  for (const char* r : {kIntel, kNvidia, "Apple M1", "AMD Radeon Pro 560X OpenGL Engine", "Adreno (TM) 640", "", "unknown"})
    EXPECT_FALSE(isSoftwareRenderer(r)) << r;
}

TEST(BackendChoice, AutoTakesTheCpuCoreOnASoftwareRasteriser) {
  for (const char* r : {kSwiftShader, kLlvmpipe}) {
    BackendChoice c = chooseBackend(Backend::Auto, caps(r), true);
    EXPECT_EQ(c.backend, Backend::Cpu) << r;
    EXPECT_NE(c.reason.find("software rasteriser"), std::string::npos) << c.reason;
    EXPECT_NE(c.reason.find("backend=gpu"), std::string::npos) << c.reason;  // how to get the GPU path anyway
  }
}

TEST(BackendChoice, AutoTakesTheGpuPathOnAHardwareGpu) {
  for (const char* r : {kIntel, kNvidia}) {
    BackendChoice c = chooseBackend(Backend::Auto, caps(r), true);
    EXPECT_EQ(c.backend, Backend::Gpu) << r;
    EXPECT_FALSE(c.halfFloat);
    BackendChoice half = chooseBackend(Backend::Auto, caps(r, false, true), true);
    EXPECT_EQ(half.backend, Backend::Gpu) << r;
    EXPECT_TRUE(half.halfFloat);
    EXPECT_EQ(chooseBackend(Backend::Auto, caps(r, false, false), true).backend, Backend::Cpu) << r;
  }
}

TEST(BackendChoice, AnExplicitChoiceIsKeptWhereItCanRun) {
  BackendChoice gpu = chooseBackend(Backend::Gpu, caps(kSwiftShader), true);
  EXPECT_EQ(gpu.backend, Backend::Gpu);
  EXPECT_NE(gpu.reason.find("asked for"), std::string::npos) << gpu.reason;
  BackendChoice half = chooseBackend(Backend::Gpu, caps(kSwiftShader, false, true), true);
  EXPECT_EQ(half.backend, Backend::Gpu);
  EXPECT_TRUE(half.halfFloat);
  EXPECT_EQ(chooseBackend(Backend::Cpu, caps(kNvidia), true).backend, Backend::Cpu);
  // Where the GPU path cannot run, the CPU core, with the reason.
  GlCaps none = caps(kNvidia);
  none.webgl2 = false;
  BackendChoice c = chooseBackend(Backend::Gpu, none, true);
  EXPECT_EQ(c.backend, Backend::Cpu);
  EXPECT_NE(c.reason.find("no WebGL2"), std::string::npos) << c.reason;
  EXPECT_EQ(chooseBackend(Backend::Gpu, caps(kNvidia), false).backend, Backend::Cpu);
}

}  // namespace
}  // namespace sumyeon

namespace sumyeon {
namespace {

// Where the GPU water's context-loss snapshot comes from (mirrorSnapshot): `auto` mirrors on
// a software rasteriser up to grid 1024 only; an explicit choice holds on every renderer.
TEST(SnapshotChoice, AutoMirrorsOnASoftwareRasteriserUpToGrid1024) {
  for (const char* r : {kSwiftShader, kLlvmpipe}) {
    for (int grid : {8, 128, 256, 512, 1023, 1024}) EXPECT_TRUE(mirrorSnapshot(SnapshotSource::Auto, r, grid)) << r << " " << grid;
    for (int grid : {1025, 2048, 4096}) EXPECT_FALSE(mirrorSnapshot(SnapshotSource::Auto, r, grid)) << r << " " << grid;
  }
  for (const char* r : {kIntel, kNvidia, ""})
    for (int grid : {8, 256, 1024, 4096}) EXPECT_FALSE(mirrorSnapshot(SnapshotSource::Auto, r, grid)) << r << " " << grid;
}

TEST(SnapshotChoice, AnExplicitChoiceHoldsEverywhere) {
  for (const char* r : {kSwiftShader, kNvidia}) {
    for (int grid : {8, 256, 4096}) {
      EXPECT_TRUE(mirrorSnapshot(SnapshotSource::Mirror, r, grid)) << r << " " << grid;
      EXPECT_FALSE(mirrorSnapshot(SnapshotSource::Read, r, grid)) << r << " " << grid;
    }
  }
}

TEST(SnapshotChoice, TheParameterNamesItsChoices) {
  Params p;
  EXPECT_EQ(p.snapshotSource(), SnapshotSource::Auto);
  EXPECT_EQ(p.setText(ParamId::Snapshot, "mirror"), "");
  EXPECT_EQ(p.snapshotSource(), SnapshotSource::Mirror);
  EXPECT_EQ(p.setText(ParamId::Snapshot, "read"), "");
  EXPECT_EQ(p.snapshotSource(), SnapshotSource::Read);
  std::string e = p.setText(ParamId::Snapshot, "copy");
  EXPECT_NE(e.find("snapshot"), std::string::npos) << e;
  EXPECT_NE(e.find("auto|read|mirror"), std::string::npos) << e;
  EXPECT_EQ(p.snapshotSource(), SnapshotSource::Read) << "a refused value changes nothing";
}

}  // namespace
}  // namespace sumyeon
