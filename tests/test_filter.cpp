// The filter lab (issue 13): the symbol, stability and wave speed of any 3x3 filter, checked
// against closed forms and against brute-force runs on the grid; iso's round ring; custom
// equal to the presets; bad weights refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/filter.h"
#include "core/fnv_hash.h"
#include "test_util.h"
#include "tools/sim_cli.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The largest root of lambda^2 - Dp S lambda + Dp = 0 for a real S, written out.
double closedGrowth(double s, double dp) {
  double disc = dp * dp * s * s - 4.0 * dp;
  if (disc <= 0.0) return std::sqrt(dp);
  return 0.5 * (dp * std::fabs(s) + std::sqrt(disc));
}

TEST(FilterSymbol, PresetsAndIsoSpanTheirClosedFormRanges) {
  // 4: cos kx + cos ky in [-2, 2]; 8: in [-1, 2] (src/core/README.md, The method and its formulas).
  FilterReport four = analyzeFilter(presetWeights(Kernel::Four), 1.0);
  EXPECT_NEAR(four.symbolMin, -2.0, 1e-9);
  EXPECT_NEAR(four.symbolMax, 2.0, 1e-9);
  EXPECT_TRUE(four.stable);
  EXPECT_TRUE(four.marginal);  // the checkerboard's double root: linear growth, not geometric
  FilterReport eight = analyzeFilter(presetWeights(Kernel::Eight), 1.0);
  EXPECT_NEAR(eight.symbolMin, -1.0, 1e-9);
  EXPECT_NEAR(eight.symbolMax, 2.0, 1e-9);
  EXPECT_NEAR(eight.speedAxis, std::sqrt(3.0) / 2.0, 1e-4);
  EXPECT_NEAR(four.speedAxis, std::sqrt(0.5), 1e-4);
  // iso: S = 2 + c^2 (-20 + 8 (cos kx + cos ky) + 4 cos kx cos ky) / 6, least at the
  // checkerboard: 2 - 16 c^2 / 3; the long-wave speed is c in every direction.
  for (double c : {0.3, 0.6, 0.8, 0.95}) {
    FilterReport r = analyzeFilter(isoWeights(c), 1.0);
    EXPECT_NEAR(r.sum, 2.0, 1e-12) << c;
    EXPECT_NEAR(r.symbolMax, 2.0, 1e-6) << c;
    EXPECT_NEAR(r.symbolMin, 2.0 - 16.0 * c * c / 3.0, 1e-5) << c;
    EXPECT_NEAR(r.speedAxis, c, 1e-4) << c;
    EXPECT_NEAR(r.speedDiagonal, c, 1e-4) << c;
    // Stable at Dp 1 while 2 - 16 c^2 / 3 >= -2, i.e. c <= sqrt(3)/2.
    EXPECT_EQ(r.stable, c <= std::sqrt(3.0) / 2.0) << c;
    EXPECT_NEAR(r.growth, closedGrowth(2.0 - 16.0 * c * c / 3.0, 1.0), 1e-5) << c;
  }
}

TEST(FilterSymbol, HalfTurnFilterHasItsClosedFormAtPoints) {
  // C(1,1) = C(-1,-1) = 1/2 (one diagonal only): S = cos(kx + ky); the other diagonal's
  // C(-1,1) = C(1,-1) = 1/2: S = cos(kx - ky). Row-major: index (j + 1) * 3 + (i + 1).
  FilterWeights one{}, other{};
  one[8] = one[0] = 0.5f;
  other[6] = other[2] = 0.5f;
  for (double kx : {0.3, 1.0, kPi / 3, 2.5})
    for (double ky : {-0.7, kPi / 3, 1.9}) {
      double im = 1.0;
      EXPECT_NEAR(filterSymbol(one, kx, ky, &im), std::cos(kx + ky), 1e-12);
      EXPECT_NEAR(im, 0.0, 1e-12);
      EXPECT_NEAR(filterSymbol(other, kx, ky), std::cos(kx - ky), 1e-12);
    }
  // A one-sided filter C(1,0) = 1: S = e^{-i kx}, |S| = 1 everywhere.
  FilterWeights right{};
  right[5] = 1.0f;
  double im = 0.0;
  EXPECT_NEAR(filterSymbol(right, 0.8, 0.3, &im), std::cos(0.8), 1e-12);
  EXPECT_NEAR(im, -std::sin(0.8), 1e-12);
}

TEST(FilterSymbol, GrowthIsTheLargestRootOfTheModeEquation) {
  // A centre-only filter C = s delta has S(k) = s for every k.
  struct Case { double s, dp; };
  for (Case c : {Case{2.5, 1.0}, Case{3.0, 0.8}, Case{-2.2, 0.9}, Case{1.9, 1.0}, Case{2.05, 0.95}}) {
    FilterWeights w{};
    w[4] = static_cast<float>(c.s);
    FilterReport r = analyzeFilter(w, c.dp);
    double s = static_cast<float>(c.s);
    EXPECT_NEAR(r.symbolMin, s, 1e-9);
    EXPECT_NEAR(r.symbolMax, s, 1e-9);
    EXPECT_NEAR(r.growth, closedGrowth(s, c.dp), 1e-9) << c.s << " " << c.dp;
    EXPECT_EQ(r.stable, c.dp * std::fabs(s) <= 1.0 + c.dp) << c.s << " " << c.dp;
  }
  // Closed forms at points: 2.5 at Dp 1 grows by 2 a step; 3 at Dp 0.8 by 2 too.
  FilterWeights w{};
  w[4] = 2.5f;
  EXPECT_NEAR(analyzeFilter(w, 1.0).growth, 2.0, 1e-9);
  // The stripe (pi, 0) of a filter with only the x neighbours: S = 2 a cos kx.
  FilterWeights x{};
  x[3] = x[5] = 1.25f;  // S in [-2.5, 2.5]
  FilterReport r = analyzeFilter(x, 1.0);
  EXPECT_FALSE(r.stable);
  EXPECT_NEAR(r.growth, 2.0, 1e-9);
  EXPECT_NE(r.problem.find("grows by a factor 2.0000"), std::string::npos) << r.problem;
}

// A filter mirror-symmetric in x and in z: centre, x neighbours, z neighbours, diagonals.
FilterWeights mirrorFilter(double c, double ax, double az, double d) {
  auto f = [](double v) { return static_cast<float>(v); };
  return {f(d), f(az), f(d), f(ax), f(c), f(ax), f(d), f(az), f(d)};
}

// Peak |h| of a run from rest with noise, on a reflecting grid (whose cosine modes are the
// filter's exact eigenmodes for a mirror-symmetric filter).
struct PeakRun {
  std::vector<double> peaks;
};
PeakRun runFilter(const FilterWeights& w, double dp, int n, int steps, double stopAt,
                  float amplitude = 1.0f) {
  HeightField f(n, 10.0f);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(-amplitude, amplitude);
  for (size_t i = 0; i < f.current().size(); ++i) f.current()[i] = f.previous()[i] = noise(rng);
  StepOptions o{Kernel::Custom, static_cast<float>(dp), Boundary::Reflect, 1, w};
  PeakRun run;
  run.peaks.push_back(maxAbs(f.current()));
  for (int s = 0; s < steps; ++s) {
    f.step(o);
    run.peaks.push_back(maxAbs(f.current()));
    if (run.peaks.back() > stopAt) break;
  }
  return run;
}

TEST(FilterStability, RandomFiltersGrowAsPredictedOnTheGrid) {
  // Random mirror-symmetric filters, weights multiples of 1/64 (so their sums are exact).
  std::mt19937 rng(20261214);
  std::uniform_int_distribution<int> pick(-64, 64);
  int stable = 0, unstable = 0, tries = 0;
  double worstRate = 0.0;
  while ((stable < 6 || unstable < 8) && tries < 400) {
    ++tries;
    double ax = pick(rng) / 64.0, az = pick(rng) / 64.0, d = pick(rng) / 64.0, c = pick(rng) / 64.0;
    // Every other one sums to 2 (a wave equation: its uniform mode is the marginal double
    // root, which from rest stays put).
    bool wave = tries % 2 == 0;
    if (wave) c = 2.0 - 2.0 * ax - 2.0 * az - 4.0 * d;
    if (std::fabs(c) > 4.0) continue;
    FilterWeights w = mirrorFilter(c, ax, az, d);
    FilterReport r = analyzeFilter(w, 1.0);
    bool onlyUniformMarginal = !r.marginal || (wave && std::fabs(r.symbolMin) < 2.0 - 1e-6);
    if (r.stable && onlyUniformMarginal && stable < 6) {
      // Predicted stable: bounded over 10,000 undamped steps.
      PeakRun run = runFilter(w, 1.0, 32, 10000, 1e3);
      double peak = *std::max_element(run.peaks.begin(), run.peaks.end());
      EXPECT_EQ(run.peaks.size(), 10001u) << "stopped early: peak " << peak;
      EXPECT_LT(peak, 10.0 * run.peaks[0]) << "weights c " << w[4] << " ax " << w[3] << " az " << w[1] << " d " << w[0];
      std::printf("[ measured ] stable   c %+.4f ax %+.4f az %+.4f d %+.4f (sum %.4f): S in [%.3f, %.3f], peak over 10000 steps %.3f x start\n",
                  w[4], w[3], w[1], w[0], r.sum, r.symbolMin, r.symbolMax, peak / run.peaks[0]);
      ++stable;
    } else if (!r.stable && r.growth > 1.02 && unstable < 8) {
      // Predicted unstable: the peak grows by the predicted factor per step (within 5%).
      // From noise of 1e-12 up to 1e20 (float's range), so the growing mode dominates.
      // NOTE: not from below 2^-64, which equation (2)'s flush stores as 0 (height_field.h).
      PeakRun run = runFilter(w, 1.0, 128, 3000, 1e20, 1e-12f);
      size_t m = run.peaks.size() - 1, window = std::min<size_t>(20, m / 2);
      double measured = std::pow(run.peaks[m] / run.peaks[m - window], 1.0 / static_cast<double>(window));
      double rateError = std::fabs(measured - r.growth) / r.growth;
      worstRate = std::max(worstRate, rateError);
      EXPECT_LE(rateError, 0.05) << r.problem;
      std::printf("[ measured ] unstable c %+.4f ax %+.4f az %+.4f d %+.4f: predicted %.4f, measured %.4f per step (%.2f%%) after %zu steps\n",
                  w[4], w[3], w[1], w[0], r.growth, measured, 100.0 * rateError, m);
      ++unstable;
    }
  }
  EXPECT_EQ(stable, 6);
  EXPECT_EQ(unstable, 8);
  std::printf("[ measured ] worst growth-rate error %.3f%%\n", 100.0 * worstRate);
}

TEST(FilterStability, UnstableFilterIsRefusedNamingTheModeUnlessAllowed) {
  Params p;
  ASSERT_EQ(p.set(ParamId::Damping, 1.0), "");
  ASSERT_EQ(p.setText(ParamId::Kernel, "iso"), "");
  ASSERT_EQ(p.set(ParamId::IsoSpeed, 1.0), "");
  std::string e = p.checkConsistency();
  // c = 1: S(pi, pi) = 2 - 16/3 = -10/3; lambda = (10/3 + sqrt(100/9 - 4)) / 2 = 3.
  EXPECT_EQ(e.rfind("kernel: ", 0), 0u) << e;
  EXPECT_NE(e.find("checkerboard"), std::string::npos) << e;
  EXPECT_NE(e.find("grows by a factor 3.0000"), std::string::npos) << e;
  EXPECT_NE(e.find("allowUnstable"), std::string::npos) << e;
  EXPECT_EQ(withFlagNames(e).rfind("--kernel: ", 0), 0u);
  ASSERT_EQ(p.setText(ParamId::AllowUnstable, "yes"), "");
  EXPECT_EQ(p.checkConsistency(), "");
  // A filter whose weights sum to more than 2 lifts the uniform mode.
  Params q;
  const double w[9] = {0.25, 0.25, 0.25, 0.25, 0.5, 0.25, 0.25, 0.25, 0.25};
  ASSERT_EQ(q.setWeights(w, 9), "");
  ASSERT_EQ(q.setText(ParamId::Kernel, "custom"), "");
  ASSERT_EQ(q.set(ParamId::Damping, 1.0), "");
  EXPECT_NE(q.checkConsistency().find("the uniform mode"), std::string::npos) << q.checkConsistency();
  // At Dp 0.5 the same filter is stable: 0.5 * 2.5 <= 1.5.
  ASSERT_EQ(q.set(ParamId::Damping, 0.5), "");
  EXPECT_EQ(q.checkConsistency(), "");
}

TEST(FilterStability, AllowedBlowUpIsStoppedBeforeAnyNaN) {
  Params p = ParamsBuilder().set(ParamId::Grid, 64).set(ParamId::Damping, 1.0)
                 .text(ParamId::Boundary, "reflect").text(ParamId::Kernel, "iso")
                 .set(ParamId::IsoSpeed, 1.0).text(ParamId::AllowUnstable, "yes").build();
  Scene scene(p);
  scene.addDent(0.0f, 0.0f, 1e-8f, 1.0f);  // tiny: the growing mode has time to dominate
  std::vector<float> h;
  int steps = 0;
  while (scene.stopped().empty() && steps < 1000) {
    scene.step();
    ++steps;
    scene.heights(h);
    for (float v : h) ASSERT_TRUE(std::isfinite(v)) << "step " << steps;
  }
  ASSERT_FALSE(scene.stopped().empty());
  std::printf("[ measured ] %s\n", scene.stopped().c_str());
  EXPECT_LT(steps, 100);
  EXPECT_GT(maxAbs(h), Scene::kBlowUpLimit);
  // The measured growth (3 a step, predicted) is in the report.
  double measured = 0.0;
  ASSERT_EQ(std::sscanf(scene.stopped().c_str() + scene.stopped().find("grew by ") + 8, "%lf", &measured), 1);
  EXPECT_NEAR(measured, 3.0, 0.05 * 3.0);
  int at = scene.steps();
  scene.step();  // stopped: nothing moves
  EXPECT_EQ(scene.steps(), at);
  scene.reset();
  EXPECT_TRUE(scene.stopped().empty());
}

// The ring's radius along a ray from the centre vertex: the leading crest, where |h| is
// largest over the front's annulus [R/2, R + 10] (R = the long-wave front c n after n steps;
// bilinear samples every 0.05 cell), averaged over the four rays of a direction.
double ringRadius(const HeightField& f, bool diagonal, double front) {
  int n = f.n(), c = n / 2;
  auto at = [&](double x, double y) {
    int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    double fx = x - x0, fy = y - y0;
    auto h = [&](int a, int b) { return static_cast<double>(f.at(a, b)); };
    return (1 - fy) * ((1 - fx) * h(x0, y0) + fx * h(x0 + 1, y0)) +
           fy * ((1 - fx) * h(x0, y0 + 1) + fx * h(x0 + 1, y0 + 1));
  };
  double total = 0.0;
  for (int ray = 0; ray < 4; ++ray) {
    double angle = (diagonal ? kPi / 4 : 0.0) + ray * kPi / 2;
    double dx = std::cos(angle), dy = std::sin(angle), best = 0.0, bestR = 0.0;
    for (double r = 0.5 * front; r < std::min(front + 10.0, c - 2.0); r += 0.05) {
      double v = std::fabs(at(c + r * dx, c + r * dy));
      if (v > best) { best = v; bestR = r; }
    }
    total += bestR;
  }
  return total / 4.0;
}

// A drop 1.5 cells wide (a cosine dent of radius 1.5 cells) at the centre of a 257 grid,
// from rest at Dp 1, after 100 steps: the ring's radius along the diagonal over the axis.
double ringAnisotropy(Kernel k, const FilterWeights& w, double* axisOut = nullptr,
                      double* diagOut = nullptr) {
  HeightField f(257, 256.0f);
  cosineDent(f, 128, 128, 1.0f, 1.5f);
  StepOptions o{k, 1.0f, Boundary::Reflect, 1, w};
  const int steps = 100;
  for (int s = 0; s < steps; ++s) f.step(o);
  double front = analyzeFilter(w, 1.0).speedAxis * steps;
  double axis = ringRadius(f, false, front), diag = ringRadius(f, true, front);
  if (axisOut) *axisOut = axis;
  if (diagOut) *diagOut = diag;
  return diag / axis;
}

TEST(FilterSpeed, IsoRingIsRoundForShortWavesToo) {
  struct Case { const char* name; Kernel k; FilterWeights w; };
  const Case cases[] = {{"4", Kernel::Four, presetWeights(Kernel::Four)},
                        {"8", Kernel::Eight, presetWeights(Kernel::Eight)},
                        {"iso 0.5", Kernel::Iso, isoWeights(0.5)},
                        {"iso 0.7", Kernel::Iso, isoWeights(0.7)},
                        {"iso 0.6", Kernel::Iso, isoWeights(0.6)},
                        {"iso 0.75", Kernel::Iso, isoWeights(0.75)},
                        {"iso 0.8", Kernel::Iso, isoWeights(0.8)},
                        {"iwave 1", Kernel::Iwave, iwaveWeights(1.0)}};
  for (const Case& c : cases) {
    double axis = 0.0, diag = 0.0, ratio = ringAnisotropy(c.k, c.w, &axis, &diag);
    std::printf("[ measured ] ring of a 1.5-cell drop after 100 steps, %-8s: axis %.2f cells, diagonal %.2f, diagonal / axis %.4f (%+.2f%%)\n",
                c.name, axis, diag, ratio, 100.0 * (ratio - 1.0));
  }
  // iso (the default speed 0.7): within 2%.
  EXPECT_NEAR(ringAnisotropy(Kernel::Iso, isoWeights(0.7)), 1.0, 0.02);
}

TEST(FilterCustom, GeneralSumIsEquationOneWithTheRowMajorWeights) {
  // One step from h[t-1] = 0 at Dp 1 is equation (1) itself: h[t+1](x, y) =
  // sum C(i,j) h[t](x+i, y+j), C(i,j) = weights[(j + 1) * 3 + (i + 1)], row = y = world z.
  const int n = 12;
  HeightField f(n, 10.0f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (float& v : f.current()) v = u(rng);
  std::vector<float> h = f.current();
  FilterWeights w{0.11f, -0.23f, 0.37f, 0.41f, -0.53f, 0.67f, -0.71f, 0.83f, 0.97f};  // all different
  f.step(StepOptions{Kernel::Custom, 1.0f, Boundary::Reflect, 1, w});
  double worst = 0.0;
  for (int y = 1; y < n - 1; ++y)
    for (int x = 1; x < n - 1; ++x) {
      double expect = 0.0;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
          expect += static_cast<double>(w[static_cast<size_t>((j + 1) * 3 + (i + 1))]) * h[static_cast<size_t>((y + j) * n + x + i)];
      worst = std::max(worst, std::fabs(expect - f.at(x, y)));
    }
  EXPECT_LT(worst, 1e-6);
  // And the imprint's rest state uses the same sum (convolveAt).
  EXPECT_FLOAT_EQ(convolveAt(h.data(), n, 5, 6, Kernel::Custom, w.data()), f.at(5, 6));
}

TEST(FilterCustom, PresetWeightsGiveThePresetsField) {
  for (const char* k : {"4", "8"}) {
    Params preset = ParamsBuilder().set(ParamId::Grid, 128).text(ParamId::Kernel, k).build();
    Params custom = preset;
    FilterWeights w = presetWeights(std::string(k) == "4" ? Kernel::Four : Kernel::Eight);
    double d[9];
    for (int i = 0; i < 9; ++i) d[i] = w[static_cast<size_t>(i)];
    ASSERT_EQ(custom.setWeights(d, 9), "");
    ASSERT_EQ(custom.setText(ParamId::Kernel, "custom"), "");
    Scene a(preset), b(custom);
    a.fire();
    b.fire();
    double worst = 0.0, peak = 0.0;
    std::vector<float> ha, hb;
    for (int s = 0; s < 300; ++s) {
      a.step();
      b.step();
      if (s % 10 != 9) continue;
      a.heights(ha);
      b.heights(hb);
      double p = maxAbs(ha), diff = 0.0;
      for (size_t i = 0; i < ha.size(); ++i) diff = std::max(diff, static_cast<double>(std::fabs(ha[i] - hb[i])));
      if (p > 0.0) worst = std::max(worst, diff / p);
      peak = std::max(peak, p);
    }
    std::printf("[ measured ] custom with the weights of %s: peak %.4g m, max |diff| / peak %.3g\n", k, peak, worst);
    EXPECT_GT(peak, 1e-2);
    // 8: the same sums to the bit; 4: the same terms grouped otherwise (float rounding).
    EXPECT_LE(worst, std::string(k) == "8" ? 1e-6 : 1e-4);
  }
}

TEST(FilterWeights, BadWeightsAreRefusedNamingTheWeight) {
  Params p;
  const double good[9] = {0, 0.5, 0, 0.5, 0, 0.5, 0, 0.5, 0};
  double nan9[9];
  std::copy(good, good + 9, nan9);
  nan9[4] = std::nan("");
  double big[9];
  std::copy(good, good + 9, big);
  big[5] = 7.0;
  EXPECT_EQ(p.setWeights(nan9, 9).rfind("weights: weight 4 (w11: 'nan' is out of range [-4, 4]", 0), 0u)
      << p.setWeights(nan9, 9);
  EXPECT_EQ(p.setWeights(big, 9).rfind("weights: weight 5 (w12: '7' is out of range [-4, 4]", 0), 0u);
  EXPECT_EQ(p.setWeights(good, 8).rfind("weights: expected 9 numbers", 0), 0u);
  // All or none: the custom weights are still the defaults (those of 8).
  EXPECT_EQ(p.customWeights(), presetWeights(Kernel::Eight));
  EXPECT_EQ(p.set(ParamId::W22, -4.5).rfind("w22: '-4.5' is out of range [-4, 4]", 0), 0u);
  // Through water-sim's parser.
  struct Case { std::vector<const char*> args; const char* expect; };
  const Case cases[] = {
      {{"--weights", "0,0.5,0,0.5,nan,0.5,0,0.5,0"}, "--weights: weight 4 (w11) 'nan' is not a number"},
      {{"--weights", "0,0.5,0,0.5,0,9,0,0.5,0"}, "--weights: weight 5 (w12: '9' is out of range [-4, 4])"},
      {{"--weights", "0,0.5,0,0.5,0,0.5,0,0.5"}, "--weights: expected 9 numbers"},
      {{"--weights", "0,0.5,0,0.5,0,0.5,0,0.5,0,1"}, "--weights: expected 9 numbers"},
      {{"--weights", "0,0.5,0,0.5,0,0.5,0,0.5,0", "--kernel", "8"}, "--weights: needs --kernel custom"},
      {{"--kernel", "iso", "--iso-speed", "0.95", "--dp", "1"}, "--kernel: the filter iso is unstable: the checkerboard mode"},
      {{"--iso-speed", "2"}, "--iso-speed: '2' is out of range [0.01, 1] cells/step"},
      {{"--kernel", "hex"}, "--kernel: 'hex' is not one of 4|8|iso|custom|iwave"},
  };
  for (const Case& c : cases) {
    std::vector<const char*> args = c.args;
    args.insert(args.begin(), "water-sim");
    SimOptions o;
    std::string e;
    bool ok = parseSimArgs(static_cast<int>(args.size()), args.data(), o, e);
    EXPECT_FALSE(ok);
    EXPECT_EQ(e.rfind(c.expect, 0), 0u) << "got: " << e << "\nwanted: " << c.expect;
  }
  std::vector<const char*> args = {"water-sim", "--weights", "0.25,0.25,0.25,0.25,0,0.25,0.25,0.25,0.25"};
  SimOptions o;
  std::string e;
  ASSERT_TRUE(parseSimArgs(3, args.data(), o, e)) << e;
  EXPECT_EQ(o.params.kernel(), Kernel::Custom);
  EXPECT_EQ(o.params.filterWeights(), presetWeights(Kernel::Eight));
}

TEST(FilterIwave, RadiusOneVerticalDerivativeFitsAbsK) {
  // G's symbol is zero at k = 0 (the rest level stays) and near |k| for mid wave numbers,
  // so at Dp 1 omega^2 ~ beta |k| there: the phase speed falls as 1 / sqrt(k) (deep water).
  FilterWeights w = iwaveWeights(1.0);
  FilterReport r = analyzeFilter(w, 1.0);
  EXPECT_DOUBLE_EQ(r.sum, 2.0);
  EXPECT_TRUE(r.stable);
  // Stable up to beta = 4 / max G = 4 / (g0 - 4 g1 + 4 g2).
  double gMax = kIwaveCentre - 4.0 * kIwaveAxis + 4.0 * kIwaveDiagonal;
  EXPECT_TRUE(analyzeFilter(iwaveWeights(0.99 * 4.0 / gMax), 1.0).stable);
  EXPECT_FALSE(analyzeFilter(iwaveWeights(1.01 * 4.0 / gMax), 1.0).stable);
  EXPECT_NEAR(4.0 / gMax, 1.244, 1e-3);
  // G = (2 - S) / beta is zero at k = 0 and within 8% of |k| for 2 <= |k| <= 3, along
  // the axis and the diagonal. (At radius 1 G's symbol is analytic: long waves see
  // 0.735 k^2, a plain wave equation; src/core/README.md, "iWave, radius 1".)
  for (double k : {2.0, 2.5, 3.0})
    for (double angle : {0.0, kPi / 4}) {
      double g = 2.0 - filterSymbol(w, k * std::cos(angle), k * std::sin(angle));
      EXPECT_NEAR(g / k, 1.0, 0.08) << "k " << k << " angle " << angle;
    }
  EXPECT_NEAR(2.0 - filterSymbol(w, 0.0, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(r.speedAxis, std::sqrt(-kIwaveAxis - 2.0 * kIwaveDiagonal), 1e-3);
  WaveSpeed shortW = waveSpeed(w, 1.0, 4.0, 0.0), longW = waveSpeed(w, 1.0, 32.0, 0.0);
  std::printf("[ measured ] iwave phase speed: wavelength 4 %.4f, 32 %.4f cells/step\n", shortW.phase, longW.phase);
  EXPECT_LT(shortW.phase, longW.phase);
}

}  // namespace
