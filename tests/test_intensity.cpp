// The wave lab's time-averaged intensity (core/intensity.h, issue 22 item 4): the scene's
// accumulator against the mean of h^2 computed here from the fields it stepped through, the
// action rows' checks, the line read of the mean, and the d sin(theta) = m lambda lines.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/action_table.h"
#include "core/intensity.h"
#include "core/scene.h"
#include "core/scene_actions.h"

using namespace sumyeon;

namespace {

constexpr double kPi = 3.14159265358979323846;

Params smallLab(int grid = 48) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, grid), "");
  EXPECT_EQ(p.set(ParamId::Size, grid - 1.0), "");  // 1 m cells
  EXPECT_EQ(p.set(ParamId::Damping, 1.0), "");
  return p;
}

ActionResult run(Scene& scene, const char* name, ActionValues values) {
  SceneActionHost host(scene);
  return runAction(name, host, scene.params(), ActionInput{std::move(values), "", ""});
}

void twoSources(Scene& scene) {
  ASSERT_EQ(run(scene, "source", {{"x", -4}, {"z", 0}, {"f", 0.5}, {"a", 0.02}}).error, "");
  ASSERT_EQ(run(scene, "source", {{"x", 4}, {"z", 0}, {"f", 0.5}, {"a", 0.02}}).error, "");
}

}  // namespace

// The mean the scene keeps is the mean of h^2, per cell, over the steps after `from`: here
// summed from the field after each step.
TEST(Intensity, MeanIsTheMeanOfHSquaredOverTheSteps) {
  Params p = smallLab();
  Scene scene(p);
  twoSources(scene);
  for (int s = 0; s < 5; ++s) scene.step();
  ASSERT_EQ(run(scene, "startIntensity", {{"from", 12}}).error, "");
  EXPECT_TRUE(scene.intensityOn());
  EXPECT_EQ(scene.intensityFrom(), 12);
  size_t cells = static_cast<size_t>(p.grid()) * p.grid();
  std::vector<double> sum(cells, 0.0);
  int counted = 0;
  while (scene.steps() < 60) {
    scene.step();
    if (scene.steps() <= 12) continue;
    const float* h = scene.water().currentData();
    for (size_t i = 0; i < cells; ++i) sum[i] += static_cast<double>(h[i]) * h[i];
    ++counted;
  }
  std::vector<float> mean;
  ASSERT_EQ(scene.intensity(mean), 48);
  ASSERT_EQ(counted, 48);
  ASSERT_EQ(mean.size(), cells);
  double peak = 0;
  for (size_t i = 0; i < cells; ++i) {
    float expected = static_cast<float>(sum[i] / counted);
    ASSERT_EQ(mean[i], expected) << "cell " << i;
    peak = std::max(peak, static_cast<double>(mean[i]));
  }
  EXPECT_GT(peak, 1e-5);  // the sources made waves

  // Started again now: the mean restarts; reset() starts it again from step 0.
  ASSERT_EQ(run(scene, "startIntensity", {}).error, "");
  EXPECT_EQ(scene.intensityFrom(), 60);
  EXPECT_EQ(scene.intensitySteps(), 0);
  scene.step();
  EXPECT_EQ(scene.intensitySteps(), 1);
  scene.reset();
  EXPECT_EQ(scene.intensitySteps(), 0);
  scene.step();
  EXPECT_EQ(scene.intensitySteps(), 1);
}

TEST(Intensity, RefusesWhatItCannotDo) {
  Scene scene(smallLab());
  for (int s = 0; s < 5; ++s) scene.step();
  EXPECT_EQ(run(scene, "startIntensity", {{"from", 3}}).error,
            "from: step 3 has passed (the water is at step 5); give -1 (now) or a step from 5");
  EXPECT_NE(run(scene, "startIntensity", {{"from", -2}}).error.find("from: '-2' is out of range"), std::string::npos)
      << run(scene, "startIntensity", {{"from", -2}}).error;
  EXPECT_NE(run(scene, "startIntensity", {{"from", 2.5}}).error.find("from"), std::string::npos);
  EXPECT_FALSE(scene.intensityOn());
  EXPECT_EQ(run(scene, "intensityLine", {{"row", 3}}).error,
            "intensityLine: the intensity is not being measured; start it first (startIntensity)");
  ASSERT_EQ(run(scene, "startIntensity", {}).error, "");
  EXPECT_EQ(run(scene, "intensityLine", {{"x0", 0}, {"z0", 0}, {"x1", 1}}).error.rfind("intensityLine: z1 is missing", 0), 0u);
  EXPECT_EQ(run(scene, "intensityLine", {{"row", 48}}).error, "intensityLine: row '48' is out of range: an integer in [0, 47] (the grid is 48)")
      << run(scene, "intensityLine", {{"row", 48}}).error;
}

// intensityLine: a row is the mean's own floats; a segment's point the bilinear mix of the
// four cells around it (written here).
TEST(Intensity, LineReadsTheMean) {
  Params p = smallLab();
  Scene scene(p);
  twoSources(scene);
  ASSERT_EQ(run(scene, "startIntensity", {}).error, "");
  for (int s = 0; s < 40; ++s) scene.step();
  std::vector<float> mean;
  scene.intensity(mean);
  int n = p.grid();
  ActionResult row = run(scene, "intensityLine", {{"row", 30}});
  ASSERT_EQ(row.error, "");
  ASSERT_EQ(row.samples.size(), static_cast<size_t>(n));
  for (int c = 0; c < n; ++c) EXPECT_EQ(row.samples[c], mean[static_cast<size_t>(30) * n + c]);
  ActionResult seg = run(scene, "intensityLine", {{"x0", -10.3}, {"z0", 6.2}, {"x1", 12.1}, {"z1", 9.7}, {"samples", 9}});
  ASSERT_EQ(seg.error, "");
  ASSERT_EQ(seg.samples.size(), 9u);
  for (int k = 0; k < 9; ++k) {
    double x = -10.3 + (12.1 + 10.3) * k / 8.0, z = 6.2 + (9.7 - 6.2) * k / 8.0;
    double c = x + 0.5 * (n - 1), r = z + 0.5 * (n - 1);
    int c0 = static_cast<int>(std::floor(c)), r0 = static_cast<int>(std::floor(r));
    double u = c - c0, v = r - r0;
    auto at = [&](int cc, int rr) { return static_cast<double>(mean[static_cast<size_t>(rr) * n + cc]); };
    double expected = (1 - v) * ((1 - u) * at(c0, r0) + u * at(c0 + 1, r0)) + v * ((1 - u) * at(c0, r0 + 1) + u * at(c0 + 1, r0 + 1));
    EXPECT_NEAR(seg.samples[k], expected, 1e-6 * std::fabs(expected) + 1e-12) << k;
  }
}

// The theory lines: sin(theta_m) = m lambda / d from the slits' centre, on the side away from
// the source, for |m lambda / d| < 1; none for one source or two out of phase.
TEST(Intensity, TheoryLinesOfTheDoubleSlit) {
  Params p = smallLab(97);
  std::vector<LabItem> lab;
  LabItem slits;
  slits.kind = LabKind::Slits;
  slits.x0 = -48, slits.z0 = -10, slits.x1 = 48, slits.z1 = -10, slits.n = 2, slits.w = 3, slits.d = 20;
  LabItem source;
  source.kind = LabKind::LineSource;
  double f = phaseSpeedAt(8.0, p) / 8.0;  // waves about 8 m long: m = 0, +-1, +-2 through slits 20 m apart
  source.x0 = -48, source.z0 = -40, source.x1 = 48, source.z1 = -40, source.f = f;
  lab = {source, slits};
  double lambda = sourceWavelength(f, p);
  ASSERT_NEAR(lambda, 8.0, 0.1);
  std::vector<TheoryLine> lines = theoryLines(lab, p);
  int most = static_cast<int>(std::floor(20 / lambda));
  ASSERT_EQ(most, 2);
  ASSERT_EQ(lines.size(), static_cast<size_t>(2 * most + 1)) << "lambda " << lambda;
  for (const TheoryLine& l : lines) {
    EXPECT_DOUBLE_EQ(l.x0, 0.0);
    EXPECT_DOUBLE_EQ(l.z0, -10.0);
    double dx = l.x1 - l.x0, dz = l.z1 - l.z0;
    EXPECT_GT(dz, 0) << "away from the source (at z = -40)";
    double angle = std::atan2(dx, dz), expected = std::asin(l.m * lambda / 20);
    EXPECT_NEAR(angle, expected, 1e-9) << "m " << l.m;
    EXPECT_NEAR(std::max(std::fabs(l.x1), std::fabs(l.z1)), 48.0, 1e-6) << "to the square's edge";
  }
  // One source: none; two in antiphase: none; two in phase: both sides of their axis.
  LabItem a;
  a.kind = LabKind::Source, a.x0 = -9, a.f = f;
  EXPECT_TRUE(theoryLines({a}, p).empty());
  LabItem b = a;
  b.x0 = 9, b.phase = 180;
  EXPECT_TRUE(theoryLines({a, b}, p).empty());
  b.phase = 0;
  std::vector<TheoryLine> two = theoryLines({a, b}, p);
  int m2 = static_cast<int>(std::floor(18 / lambda));
  EXPECT_EQ(m2, 2);
  EXPECT_EQ(two.size(), static_cast<size_t>(2 * (2 * m2 + 1)));
  for (const TheoryLine& l : two) {
    double s = (l.x1 - l.x0) / std::hypot(l.x1 - l.x0, l.z1 - l.z0);
    EXPECT_NEAR(s, l.m * lambda / 18, 1e-9);
  }
  EXPECT_NEAR(intensityReference({a}), 0.5 * a.a * a.a, 1e-15);
  (void)kPi;
}
