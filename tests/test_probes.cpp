// Probes (issue 22 item 4, core/probes.h): a probe's recorded series is the field sampled by
// hand at its point (bilinear, written here from the grid's geometry, not the code's), at
// every step; the table's counts, limits and refusals; the window; reset, setups.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/action_table.h"
#include "core/scene.h"
#include "core/scene_actions.h"
#include "core/setup.h"

using namespace sumyeon;

namespace {

Params probeParams(int grid, double size) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, grid), "");
  EXPECT_EQ(p.set(ParamId::Size, size), "");
  return p;
}

// The height at world (x, z) of the n x n field h over a square of side `size`, by hand:
// vertex (i, j) sits at x = -size/2 + i size/(n-1), z = -size/2 + j size/(n-1); row j is z.
double byHand(const std::vector<float>& h, int n, double size, double x, double z) {
  double cell = size / (n - 1);
  double gx = (x + size / 2) / cell, gz = (z + size / 2) / cell;
  int i = static_cast<int>(std::floor(gx)), j = static_cast<int>(std::floor(gz));
  double u = gx - i, v = gz - j;
  auto at = [&](int c, int r) { return static_cast<double>(h[static_cast<size_t>(r) * n + c]); };
  return at(i, j) * (1 - u) * (1 - v) + at(i + 1, j) * u * (1 - v) + at(i, j + 1) * (1 - u) * v + at(i + 1, j + 1) * u * v;
}

ActionResult act(Scene& scene, const char* name, ActionValues values) {
  SceneActionHost host(scene);
  ActionInput in;
  in.values = std::move(values);
  return runAction(name, host, scene.params(), in);
}

}  // namespace

TEST(Probes, SeriesIsTheFieldSampledByHandEveryStep) {
  const int n = 48;
  const double size = 10;
  Scene scene(probeParams(n, size));
  // An off-centre source and dent, so the field is not symmetric in x and z.
  ASSERT_EQ(act(scene, "source", {{"x", 1.6}, {"z", -0.9}, {"f", 1.2}, {"a", 0.02}}).error, "");
  scene.addDent(-2.0f, 1.1f, 0.1f, 1.0f);
  const double px[2] = {0.37, -1.13}, pz[2] = {-1.91, 2.46};  // not on vertices
  for (int k = 0; k < 2; ++k) {
    ActionResult r = act(scene, "probe", {{"x", px[k]}, {"z", pz[k]}});
    ASSERT_EQ(r.error, "");
    EXPECT_EQ(r.id, k);
  }
  std::vector<std::vector<double>> expected(2);
  std::vector<float> h;
  double peak = 0;
  for (int s = 0; s < 90; ++s) {
    scene.step();
    scene.heights(h);
    for (int k = 0; k < 2; ++k) expected[k].push_back(byHand(h, n, size, px[k], pz[k]));
    peak = std::max(peak, std::fabs(expected[0].back()));
  }
  ASSERT_GT(peak, 1e-3);  // the wave reached the probe
  const ProbeRecorder& log = scene.probeLog();
  std::vector<int> steps = log.steps();
  ASSERT_EQ(steps.size(), 90u);
  for (int s = 0; s < 90; ++s) EXPECT_EQ(steps[s], s + 1);
  for (int k = 0; k < 2; ++k) {
    std::vector<float> got = log.heights(k);
    ASSERT_EQ(got.size(), 90u);
    for (int s = 0; s < 90; ++s) EXPECT_NEAR(got[s], expected[k][s], 1e-6) << "probe " << k << " step " << s + 1;
    EXPECT_FLOAT_EQ(log.latest(k), static_cast<float>(expected[k].back()));
  }
}

TEST(Probes, CountsLimitsAndRefusalsWithTheTablesMessage) {
  Scene scene(probeParams(32, 10));
  EXPECT_EQ(act(scene, "probe", {{"x", 0}}).error, "z: missing (probe takes x, z)");
  EXPECT_EQ(act(scene, "probe", {{"z", 0}}).error, "x: missing (probe takes x, z)");
  std::string off = act(scene, "probe", {{"x", 6}, {"z", 0}}).error;
  EXPECT_NE(off.find("x: '6' is out of range [-5, 5] m"), std::string::npos) << off;
  EXPECT_NE(act(scene, "probe", {{"x", 0}, {"z", 0}, {"y", 1}}).error.find("'y' is not a known key"), std::string::npos);
  EXPECT_TRUE(scene.probes().empty());
  for (int k = 0; k < kMaxProbes; ++k) EXPECT_EQ(act(scene, "probe", {{"x", k * 0.5}, {"z", 0}}).id, k);
  ActionResult ninth = act(scene, "probe", {{"x", 0}, {"z", 1}});
  EXPECT_EQ(ninth.id, -1);
  EXPECT_EQ(ninth.error, "probe: at most 8 probes at once; remove one first");
  EXPECT_EQ(scene.probes().size(), 8u);
  EXPECT_EQ(act(scene, "removeProbe", {{"id", 42}}).error, "id: 42 is not a probe");
  EXPECT_EQ(act(scene, "removeProbe", {{"id", 3}}).error, "");
  ASSERT_EQ(scene.probes().size(), 7u);
  for (const ProbePoint& p : scene.probes()) EXPECT_NE(p.id, 3);
  EXPECT_EQ(act(scene, "probe", {{"x", 0}, {"z", 1}}).id, 8);  // ids are not reused
  EXPECT_EQ(act(scene, "clearProbes", {}).error, "");
  EXPECT_TRUE(scene.probes().empty());
}

TEST(Probes, WindowResetClearLabAndALateProbe) {
  Scene scene(probeParams(16, 10));
  scene.addDent(0.5f, 0.5f, 0.1f, 1.5f);
  ASSERT_EQ(act(scene, "probe", {{"x", 0.2}, {"z", 0.3}}).error, "");
  for (int s = 0; s < 5; ++s) scene.step();
  ASSERT_EQ(act(scene, "probe", {{"x", -0.2}, {"z", 0.1}}).error, "");  // placed at step 5
  scene.step();
  const ProbeRecorder& log = scene.probeLog();
  ASSERT_EQ(log.size(), 6);
  std::vector<float> late = log.heights(1);
  for (int s = 0; s < 5; ++s) EXPECT_TRUE(std::isnan(late[s])) << s;
  EXPECT_FALSE(std::isnan(late[5]));
  for (int s = 6; s < kProbeWindow + 10; ++s) scene.step();
  EXPECT_EQ(scene.probeLog().size(), kProbeWindow);
  EXPECT_EQ(scene.probeLog().steps().front(), 11);
  EXPECT_EQ(scene.probeLog().steps().back(), kProbeWindow + 10);
  scene.clearLab();  // probes are not lab items
  EXPECT_EQ(scene.probes().size(), 2u);
  scene.reset();  // probes stay, the recording starts again at step 1
  EXPECT_EQ(scene.probes().size(), 2u);
  EXPECT_EQ(scene.probeLog().size(), 0);
  scene.step();
  EXPECT_EQ(scene.probeLog().steps(), std::vector<int>{1});
}

TEST(Probes, SetupsCarryThem) {
  Scene scene(probeParams(64, 20));
  ASSERT_EQ(act(scene, "probe", {{"x", 1.5}, {"z", -2}}).error, "");
  ASSERT_EQ(act(scene, "probe", {{"x", -3}, {"z", 4.25}}).error, "");
  std::string text = setupText(setupOf(scene.params(), scene.lab(), scene.probes()));
  EXPECT_NE(text.find("\"probes\": [[1.5, -2], [-3, 4.25]]"), std::string::npos) << text;
  sumyeon::Setup s;
  ASSERT_EQ(parseSetup(text, s), "");
  Scene other(probeParams(64, 20));
  ASSERT_EQ(act(other, "probe", {{"x", 0}, {"z", 0}}).error, "");
  SceneActionHost host(other);
  ASSERT_EQ(runSetupActions(s, host, other.params()), "");
  ASSERT_EQ(other.probes().size(), 2u);  // the setup's replace the scene's
  EXPECT_EQ(other.probes()[0].x, 1.5);
  EXPECT_EQ(other.probes()[1].z, 4.25);
  sumyeon::Setup many;
  std::string nine = "{\"params\": {\"grid\": 64}, \"probes\": [[0,0],[0,0],[0,0],[0,0],[0,0],[0,0],[0,0],[0,0],[0,0]]}";
  EXPECT_EQ(parseSetup(nine, many), "setup: probes: 9 given; at most 8");
}
