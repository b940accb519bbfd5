// The wave lab (wave_lab.h) on both backends (issue 22): walls, slits, a block and a disc,
// media of every shape, point sources (one moving), a line source and every waveform, on a
// Scene over CpuWater and one over GpuWater: h[t] and h[t-1] must be the same bits at every
// check, through a move, a removal and an addition (each a new field to upload) and a lost
// context (the field uploaded anew).
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/mirrored_water.h"
#include "core/scene.h"
#include "gpu/gl.h"
#include "gpu/gpu_water.h"
#include "gpu_test_env.h"
#if SUMYEON_TEST_APP
#include "app/app.h"
#endif

namespace sumyeon::test {
namespace {

struct Case {
  int grid;
  const char* kernel;    // "8" | "iso"
  const char* boundary;  // "absorb" | "reflect"
};

std::string caseName(const Case& c) {
  return "grid" + std::to_string(c.grid) + "_k" + c.kernel + "_" + c.boundary;
}
void PrintTo(const Case& c, std::ostream* os) { *os << caseName(c); }

Params paramsFor(const Case& c) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, c.grid), "");
  EXPECT_EQ(p.setText(ParamId::Kernel, c.kernel), "");
  EXPECT_EQ(p.setText(ParamId::Boundary, c.boundary), "");
  EXPECT_EQ(p.set(ParamId::Damping, 0.998), "");  // long-lived waves: much to compare
  return p;
}

// The frequency whose waves are `cells` cells long on open water (so every source passes
// checkLabItem's 4-cell limit at any grid), and their phase speed.
double frequencyFor(const Params& p, double cells) {
  double lambda = cells * p.size() / (p.grid() - 1.0);
  return phaseSpeedAt(lambda, p) / lambda;
}

LabItem segment(LabKind kind, double x0, double z0, double x1, double z1) {
  LabItem it;
  it.kind = kind;
  it.x0 = x0, it.z0 = z0, it.x1 = x1, it.z1 = z1;
  return it;
}
LabItem medium(MediumShape shape, double s) {
  LabItem it;
  it.kind = LabKind::Medium;
  it.shape = shape;
  it.s = s;
  return it;
}

// The lab on the 20 m square: every kind and shape, five point sources and a line source.
std::vector<LabItem> labFor(const Params& p) {
  std::vector<LabItem> items;
  items.push_back(segment(LabKind::Wall, -6, -8, -1, -3));  // diagonal, thinnest
  LabItem slits = segment(LabKind::Slits, -9, 3, -1, 3);
  slits.n = 2, slits.w = 0.8, slits.d = 2.4, slits.t = 0.3;
  items.push_back(slits);
  items.push_back(segment(LabKind::Block, 5, -9, 7, -7));
  LabItem disc;
  disc.kind = LabKind::Disc, disc.x0 = 6, disc.z0 = 6, disc.r = 1.2;
  items.push_back(disc);
  LabItem box = medium(MediumShape::Box, 0.6);
  box.x0 = -9, box.z0 = -2, box.x1 = -5, box.z1 = 1;
  items.push_back(box);
  LabItem mdisc = medium(MediumShape::Disc, 0.7);
  mdisc.x0 = 2, mdisc.z0 = -5, mdisc.r = 1.5;
  items.push_back(mdisc);
  LabItem lens = medium(MediumShape::Lens, 0.5);
  lens.x0 = 0, lens.z0 = 5, lens.r = 2, lens.w = 1.5;
  items.push_back(lens);
  LabItem prism = medium(MediumShape::Prism, 0.8);
  prism.x0 = 3, prism.z0 = 0, prism.x1 = 7, prism.z1 = 0, prism.x2 = 5, prism.z2 = 3;
  items.push_back(prism);
  LabItem ramp = medium(MediumShape::Ramp, 0.45);
  ramp.x0 = 0, ramp.z0 = 7, ramp.x1 = 0, ramp.z1 = 10;
  items.push_back(ramp);
  double f8 = frequencyFor(p, 8), f12 = frequencyFor(p, 12);
  LabItem sine;
  sine.kind = LabKind::Source, sine.x0 = 0.13, sine.z0 = -2.71, sine.f = f8, sine.a = 0.02;
  items.push_back(sine);
  LabItem moving = sine;  // the Doppler source: a third of its waves' speed, off the grid's points
  double lambda12 = 12.0 * p.size() / (p.grid() - 1.0);
  moving.x0 = -3.3, moving.z0 = -0.47, moving.f = f12, moving.wave = Waveform::Packet;
  moving.vx = 0.3 * phaseSpeedAt(lambda12, p), moving.vz = 0.1 * phaseSpeedAt(lambda12, p), moving.phase = 30;
  items.push_back(moving);
  LabItem pulse = sine;
  pulse.x0 = 4.4, pulse.z0 = 2.2, pulse.wave = Waveform::Pulse, pulse.f = f12, pulse.start = 0.4, pulse.a = -0.03;
  items.push_back(pulse);
  LabItem line = segment(LabKind::LineSource, -7.1, -6.2, -2.3, 8.4);  // diagonal, across media
  line.f = f12, line.a = 0.01, line.phase = -90, line.stop = 3.0;
  items.push_back(line);
  LabItem onLine = sine;  // its footprint overlaps the line's: the drives' order shows
  onLine.x0 = -4.62, onLine.z0 = 1.23, onLine.f = f8, onLine.a = 0.015, onLine.phase = 45;
  items.push_back(onLine);
  return items;
}

int differingCells(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  int count = 0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    count += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
  return count;
}

// Cells of other bits between the two scenes' h[t] and h[t-1].
int differing(Scene& cpu, Scene& gpu) {
  FieldState a = cpu.water().readState(), b = gpu.water().readState();
  return differingCells(a.current, b.current) + differingCells(a.previous, b.previous);
}

void addAll(Scene& scene, const std::vector<LabItem>& items, std::vector<int>& ids) {
  ids.clear();
  for (const LabItem& it : items) {
    std::string e;
    ids.push_back(scene.addLabItem(it, &e));
    EXPECT_EQ(e, "") << labKindName(it.kind);
  }
}

class LabOnBothBackends : public ::testing::TestWithParam<Case> {};

TEST_P(LabOnBothBackends, GpuKeepsTheCpusBits) {
  SUMYEON_REQUIRE_GL();
  const Case c = GetParam();
  Params p = paramsFor(c);
  auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  ASSERT_TRUE(water->ok()) << water->error();
  GpuWater* gpuWater = water.get();
  Scene cpu(p), gpu(p, std::move(water));
  std::vector<LabItem> items = labFor(p);
  std::vector<int> idsCpu, idsGpu;
  addAll(cpu, items, idsCpu);
  addAll(gpu, items, idsGpu);
  ASSERT_EQ(idsCpu, idsGpu);
  ASSERT_FALSE(cpu.labField().wall.empty());
  ASSERT_FALSE(cpu.labField().speed2.empty());
  int diff = 0, firstDiff = -1, checks = 0;
  double peak = 0.0;
  std::vector<float> h;
  const int steps = 320;
  for (int k = 1; k <= steps; ++k) {
    cpu.step();
    gpu.step();
    if (k == 80) {  // the wall moves: a new field
      EXPECT_EQ(cpu.moveLabItem(idsCpu[0], 0.55, 0.31), "");
      EXPECT_EQ(gpu.moveLabItem(idsGpu[0], 0.55, 0.31), "");
    }
    if (k == 140) {  // the disc goes, a block comes
      EXPECT_TRUE(cpu.removeLabItem(idsCpu[3]));
      EXPECT_TRUE(gpu.removeLabItem(idsGpu[3]));
      LabItem block = segment(LabKind::Block, 1, 1, 2.3, 1.6);
      EXPECT_GE(cpu.addLabItem(block), 0);
      EXPECT_GE(gpu.addLabItem(block), 0);
    }
    if (k == 200) {  // a lost context: the GPU's objects are gone, the water restored from a snapshot
      FieldState snapshot = gpu.water().readState();
      gpuWater->abandonGlObjects();
      ASSERT_TRUE(gpuWater->rebuild()) << gpuWater->error();
      ASSERT_EQ(gpuWater->writeState(snapshot), "");
    }
    if (k % 20 != 0) continue;
    int d = differing(cpu, gpu);
    ++checks;
    if (d && firstDiff < 0) firstDiff = k;
    diff += d;
    cpu.heights(h);
    peak = std::max(peak, maxAbs(h));
  }
  std::printf("[ measured ] lab %s, %d steps: %d cells of other bits in %d checks (first at step %d), peak %.4g m, "
              "%d field uploads\n", caseName(c).c_str(), steps, diff, checks, firstDiff, peak, gpuWater->labUploads());
  EXPECT_EQ(diff, 0) << "first at step " << firstDiff;
  EXPECT_GT(peak, 5e-3) << "the sources made waves";
  // The field went up at the first step, after the move, after the removal and addition (one
  // upload for both: they came between the same two steps) and after the lost context.
  EXPECT_EQ(gpuWater->labUploads(), 4);
}

const Case kCases[] = {{64, "8", "absorb"}, {97, "iso", "absorb"}, {97, "8", "reflect"}, {64, "iso", "reflect"}};
std::string testName(const ::testing::TestParamInfo<Case>& info) { return caseName(info.param); }
INSTANTIATE_TEST_SUITE_P(GridsAndKernels, LabOnBothBackends, ::testing::ValuesIn(kCases), testName);

// The walls alone hold the water at rest on the GPU too (a check with a meaning of its own:
// a wall cell is 0 at every step), and the sources alone (no field: no texture) keep the bits.
TEST(LabOnTheGpu, WallCellsStayAtRestAndSourcesAloneKeepTheBits) {
  SUMYEON_REQUIRE_GL();
  Params p = paramsFor({64, "8", "absorb"});
  auto water = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  GpuWater* gpuWater = water.get();
  Scene cpu(p), gpu(p, std::move(water));
  LabItem src;
  src.kind = LabKind::Source, src.x0 = 0.2, src.z0 = 0.1, src.f = frequencyFor(p, 10), src.a = 0.02;
  ASSERT_GE(cpu.addLabItem(src), 0);
  ASSERT_GE(gpu.addLabItem(src), 0);
  for (int k = 0; k < 150; ++k) { cpu.step(); gpu.step(); }
  EXPECT_EQ(differing(cpu, gpu), 0);
  EXPECT_EQ(gpuWater->labUploads(), 0) << "no wall, no medium: nothing to upload";
  LabItem wall = segment(LabKind::Wall, -8, 3, 0, 9);  // clear of the source's footprint
  ASSERT_GE(cpu.addLabItem(wall), 0);
  ASSERT_GE(gpu.addLabItem(wall), 0);
  for (int k = 0; k < 150; ++k) { cpu.step(); gpu.step(); }
  EXPECT_EQ(differing(cpu, gpu), 0);
  std::vector<float> h;
  gpu.heights(h);
  const LabField& f = gpu.labField();
  int walls = 0, wet = 0;
  for (size_t i = 0; i < h.size(); ++i) {
    if (!f.wall[i]) { wet += h[i] != 0.0f; continue; }
    ++walls;
    EXPECT_EQ(h[i], 0.0f) << "wall cell " << i;
  }
  EXPECT_GT(walls, 31);  // the segment is 31.5 cells long: at least one cell a column
  EXPECT_GT(wet, 64 * 64 / 4) << "the waves spread";
}

// The page's snapshot copy (MirroredWater around the GPU water) runs the lab too: the copy
// holds the GPU's bits, so a lost context restores the lab's water exactly.
TEST(LabOnTheGpu, TheMirrorFollowsTheGpuToTheBit) {
  SUMYEON_REQUIRE_GL();
  Params p = paramsFor({64, "iso", "absorb"});
  auto mirrored = std::make_unique<MirroredWater>(
      std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32), p.grid(), p.size());
  MirroredWater* mirror = mirrored.get();
  Scene scene(p, std::move(mirrored));
  std::vector<int> ids;
  addAll(scene, labFor(p), ids);
  for (int k = 0; k < 200; ++k) scene.step();
  FieldState gpu = mirror->primary().readState(), copy;
  mirror->copyMirror(copy);
  EXPECT_EQ(differingCells(gpu.current, copy.current) + differingCells(gpu.previous, copy.previous), 0);
  EXPECT_GT(maxAbs(gpu.current), 5e-3);
}

#if SUMYEON_TEST_APP
// The page's App on the GPU backend with a lab, through a lost and restored context, with
// each snapshot source: the water goes on from the snapshot with the lab's field uploaded
// anew, and after the restore it is the cpu scene's to the bit.
class LabThroughTheApp : public ::testing::TestWithParam<const char*> {};

TEST_P(LabThroughTheApp, ContextLossKeepsTheCpusBits) {
  SUMYEON_REQUIRE_GL();
  Params p = paramsFor({64, "8", "absorb"});
  ASSERT_EQ(p.setText(ParamId::Backend, "gpu"), "");
  ASSERT_EQ(p.setText(ParamId::Snapshot, GetParam()), "");
  GlCaps caps;
  caps.floatTargets = caps.halfFloatTargets = true;
  caps.renderer = "llvmpipe";
  App app(p, caps);
  ASSERT_EQ(app.error(), "");
  ASSERT_EQ(app.stats().backend, "gpu");
  ASSERT_EQ(app.memory().snapshotSource, GetParam());
  Scene cpu(p);
  std::vector<LabItem> items = labFor(p);
  std::vector<int> ids;
  addAll(cpu, items, ids);
  addAll(app.scene(), items, ids);
  app.step(60);  // the snapshot is taken at once after a step(n)
  for (int k = 0; k < 60; ++k) cpu.step();
  app.contextLost();
  // NOTE: a real loss takes every object; here the test deletes every texture (this test's
  // App holds the only ones), so a lab texture kept past the loss would read as nothing.
  std::vector<GLuint> names(4096);
  for (size_t i = 0; i < names.size(); ++i) names[i] = static_cast<GLuint>(i + 1);
  glDeleteTextures(static_cast<GLsizei>(names.size()), names.data());
  EXPECT_EQ(app.contextRestored(), "");
  ASSERT_EQ(app.stats().backend, "gpu");
  app.step(90);
  for (int k = 0; k < 90; ++k) cpu.step();
  EXPECT_EQ(app.stats().backend, "gpu") << app.stats().reason;
  std::vector<float> hg, hc;
  app.heights(hg);
  cpu.heights(hc);
  std::printf("[ measured ] App, snapshot=%s: after the restore %d cells of other bits, peak %.4g m\n", GetParam(),
              differingCells(hc, hg), maxAbs(hc));
  EXPECT_EQ(differingCells(hc, hg), 0);
  EXPECT_GT(maxAbs(hc), 5e-3);
}

// A change of backend makes the water anew (at rest) but keeps the lab, ids and all: after
// it the water is a fresh cpu scene's with the same lab, to the bit, on each backend.
TEST(LabThroughTheApp, AChangeOfBackendKeepsTheLab) {
  SUMYEON_REQUIRE_GL();
  Params p = paramsFor({64, "8", "absorb"});
  ASSERT_EQ(p.setText(ParamId::Backend, "gpu"), "");
  GlCaps caps;
  caps.floatTargets = caps.halfFloatTargets = true;
  caps.renderer = "llvmpipe";
  App app(p, caps);
  ASSERT_EQ(app.stats().backend, "gpu");
  std::vector<LabItem> items = labFor(p);
  std::vector<int> ids;
  addAll(app.scene(), items, ids);
  app.scene().removeLabItem(ids.front());  // ids need not start at 0 nor be dense
  app.step(30);
  for (const char* backend : {"cpu", "gpu"}) {
    std::vector<LabItem> before = app.scene().lab();
    Params next = app.scene().params();
    ASSERT_EQ(next.setText(ParamId::Backend, backend), "");
    app.setParams(next);
    ASSERT_EQ(app.stats().backend, backend);
    ASSERT_EQ(app.scene().lab().size(), before.size()) << backend;
    for (size_t i = 0; i < before.size(); ++i) {
      EXPECT_EQ(app.scene().lab()[i].id, before[i].id) << backend;
      EXPECT_EQ(app.scene().lab()[i].kind, before[i].kind) << backend;
    }
    Scene fresh(next);
    for (const LabItem& it : before) ASSERT_GE(fresh.addLabItem(it), 0);
    app.step(60);
    for (int k = 0; k < 60; ++k) fresh.step();
    std::vector<float> ha, hf;
    app.heights(ha);
    fresh.heights(hf);
    EXPECT_EQ(differingCells(ha, hf), 0) << backend;
    EXPECT_GT(maxAbs(hf), 5e-3) << "the lab's sources run";
  }
}

std::string sourceName(const ::testing::TestParamInfo<const char*>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(SnapshotSources, LabThroughTheApp, ::testing::Values("read", "mirror"), sourceName);
#endif

}  // namespace
}  // namespace sumyeon::test
