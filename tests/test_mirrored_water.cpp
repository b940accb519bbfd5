// The mirrored water (core/mirrored_water.h, issue 11 item 3): a CPU copy that follows every
// call of a primary water, the context-loss snapshot's source on a software rasteriser. With a
// CPU primary the copy must be the same floats as a plain CpuWater driven by its own Scene
// with the same bodies, step for step: a call not passed on (capture, imprint, convolve, a
// dent, a written state, a reset at a new grid) shows as a difference. The GPU primary's
// copy is checked against the GPU in tests/gpu/test_gpu_scene.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/mirrored_water.h"
#include "core/scene.h"

namespace sumyeon {
namespace {

std::unique_ptr<MirroredWater> mirroredCpu(const Params& p) {
  return std::make_unique<MirroredWater>(std::make_unique<CpuWater>(p.grid(), p.size()), p.grid(), p.size());
}

// The index of the first float that differs (-1: none), over all three fields.
long firstDifference(const FieldState& a, const FieldState& b) {
  if (a.n != b.n) return -2;
  const std::vector<float>* fa[] = {&a.current, &a.previous, &a.fixHeight};
  const std::vector<float>* fb[] = {&b.current, &b.previous, &b.fixHeight};
  for (int f = 0; f < 3; ++f) {
    if (fa[f]->size() != fb[f]->size()) return -3;
    for (size_t i = 0; i < fa[f]->size(); ++i)
      if ((*fa[f])[i] != (*fb[f])[i]) return static_cast<long>(f * fa[f]->size() + i);
  }
  return -1;
}

double peak(const std::vector<float>& h) {
  double m = 0.0;
  for (float v : h) m = std::max(m, static_cast<double>(std::fabs(v)));
  return m;
}

class MirrorFollows : public ::testing::TestWithParam<int> {};

TEST_P(MirrorFollows, EveryCallOfTheCannonTheFishTheDropsAndAFloater) {
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, GetParam()), "");
  ASSERT_EQ(p.set(ParamId::Sponge, 4), "");
  Scene plain(p, std::make_unique<CpuWater>(p.grid(), p.size()));
  auto owned = mirroredCpu(p);
  MirroredWater* water = owned.get();
  Scene mirrored(p, std::move(owned));
  for (Scene* s : {&plain, &mirrored}) {
    s->fire();
    s->jumpFish(fishFrom(p, -2.0f, 1.0f, 40.0f));
    s->dropSphere({3.0f, -3.0f, 0.4f, 2.0f, 2000.0f});
    s->addFloater(FloatSpec{BodyKind::Buoy, -4.0f, -4.0f, 0.0f, {}, glm::vec3(0.0f)});
    s->addDent(1.0f, 2.0f, 0.1f, 1.5f);
  }
  FieldState copy;
  for (int k = 1; k <= 240; ++k) {
    plain.step();
    mirrored.step();
    if (k % 40 != 0) continue;
    water->copyMirror(copy);
    FieldState want = plain.water().readState();
    ASSERT_EQ(firstDifference(copy, want), -1) << "the copy left the plain water at step " << k;
    ASSERT_EQ(firstDifference(water->primary().readState(), want), -1) << "the primary, step " << k;
  }
  EXPECT_GE(plain.impacts(), 2) << "the bodies met the water";
  EXPECT_GT(peak(copy.current), 1e-3) << "waves to compare";
  double fixPeak = peak(copy.fixHeight);
  EXPECT_GT(fixPeak, 0.0) << "a body's captured heights (Table 1 step 1) are in the copy";
  EXPECT_GT(water->takeMirrorMs(), 0.0) << "the copy's passes are timed";
  EXPECT_EQ(water->takeMirrorMs(), 0.0) << "each pass is counted once";
}

INSTANTIATE_TEST_SUITE_P(Grids, MirrorFollows, ::testing::Values(48, 101, 128));

TEST(MirroredWater, WriteStateAndResetReachTheCopy) {
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 32), "");
  ASSERT_EQ(p.set(ParamId::Sponge, 4), "");
  MirroredWater water(std::make_unique<CpuWater>(32, p.size()), 32, p.size());
  FieldState s = FieldState::atRest(32);
  for (size_t i = 0; i < s.current.size(); ++i) {
    s.current[i] = 0.001f * static_cast<float>(i % 97);
    s.previous[i] = -0.002f * static_cast<float>(i % 89);
    s.fixHeight[i] = 0.003f * static_cast<float>(i % 83);
  }
  ASSERT_EQ(water.writeState(s), "");
  FieldState copy;
  water.copyMirror(copy);
  EXPECT_EQ(firstDifference(copy, s), -1);
  // A refused state (a field of the wrong size) changes neither the primary nor the copy.
  FieldState bad = s;
  bad.previous.pop_back();
  EXPECT_NE(water.writeState(bad), "");
  water.copyMirror(copy);
  EXPECT_EQ(firstDifference(copy, s), -1);
  EXPECT_EQ(firstDifference(water.primary().readState(), s), -1);
  // A reset at another grid: both at rest, at the new size.
  water.reset(40, p.size());
  water.copyMirror(copy);
  EXPECT_EQ(firstDifference(copy, FieldState::atRest(40)), -1);
  EXPECT_EQ(water.primary().readState().n, 40);
}

TEST(MirroredWater, ReadsComeFromThePrimary) {
  // A primary whose fields differ from the copy's (written behind the wrapper's back): every
  // read must answer with the primary's values, so the drawn water is what the API reads.
  Params p;
  auto primary = std::make_unique<CpuWater>(16, p.size());
  CpuWater* raw = primary.get();
  MirroredWater water(std::move(primary), 16, p.size());
  FieldState s = FieldState::atRest(16);
  s.current.assign(s.current.size(), 0.25f);
  ASSERT_EQ(raw->writeState(s), "");
  std::vector<float> h;
  water.readHeights(h);
  EXPECT_EQ(h[7], 0.25f);
  EXPECT_EQ(water.readState().current[9], 0.25f);
  EXPECT_EQ(water.currentData()[3], 0.25f);
  FieldState copy;
  water.copyMirror(copy);
  EXPECT_EQ(copy.current[7], 0.0f) << "the copy only follows calls made through the wrapper";
}

}  // namespace
}  // namespace sumyeon
