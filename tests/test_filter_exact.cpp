// The filter report against answers worked out here, not read from filter.cpp: the
// symbol summed in this file, the mode equation lambda^2 - Dp S lambda + Dp = 0 solved with
// std::complex, omega taken from the stable root's argument (lambda = |lambda| e^{i omega}),
// the group speed as a central difference of that omega, the symbol's extremes by a brute
// search over a fine k grid, and the growing mode's name checked against the grid's worst k.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "core/filter.h"
#include "core/params.h"

using namespace sumyeon;

namespace {

constexpr double kPi = 3.14159265358979323846;

// S(k) = sum C(i,j) e^{-i (i kx + j ky)}, C(i,j) = w[(j + 1) * 3 + (i + 1)] (src/core/README.md, "The
// symbol and the stability rule"), summed here.
std::complex<double> symbol(const FilterWeights& w, double kx, double ky) {
  std::complex<double> s = 0;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i)
      s += static_cast<double>(w[static_cast<size_t>((j + 1) * 3 + (i + 1))]) * std::polar(1.0, -(i * kx + j * ky));
  return s;
}

// The two roots of lambda^2 - Dp S lambda + Dp = 0 (quadratic formula).
void roots(std::complex<double> s, double dp, std::complex<double>& a, std::complex<double>& b) {
  std::complex<double> bb = dp * s, d = std::sqrt(bb * bb - 4.0 * dp);
  a = 0.5 * (bb + d);
  b = 0.5 * (bb - d);
}

double largestRoot(std::complex<double> s, double dp) {
  std::complex<double> a, b;
  roots(s, dp, a, b);
  return std::max(std::abs(a), std::abs(b));
}

// omega of a real symbol's travelling mode: the root with positive imaginary part,
// omega = arg(lambda) in (0, pi); -1 when the roots are real (no travelling mode).
double omegaOf(const FilterWeights& w, double dp, double k, double dir) {
  double s = symbol(w, k * std::cos(dir), k * std::sin(dir)).real();
  double disc = dp * dp * s * s - 4.0 * dp;
  if (disc >= 0.0) return -1.0;
  std::complex<double> a, b;
  roots({s, 0.0}, dp, a, b);
  std::complex<double> up = a.imag() > 0 ? a : b;
  // The roots' product is Dp: a complex pair has |lambda| = sqrt(Dp) (src/core/README.md).
  EXPECT_NEAR(std::abs(up), std::sqrt(dp), 1e-12);
  return std::arg(up);
}

FilterWeights mirror(double c, double ax, double az, double d) {
  auto f = [](double v) { return static_cast<float>(v); };
  return {f(d), f(az), f(d), f(ax), f(c), f(ax), f(d), f(az), f(d)};
}

struct Named {
  const char* name;
  FilterWeights w;
};

std::vector<Named> namedFilters() {
  // A half-turn symmetric filter that is not mirror symmetric (one diagonal heavier), so its
  // speed along the two diagonals differs; weights sum to 2.
  FilterWeights skew = mirror(0.5, 0.25, 0.25, 0.125);
  skew[0] = skew[8] = 0.1875f;  // C(-1,-1), C(1,1)
  skew[2] = skew[6] = 0.0625f;  // C(1,-1), C(-1,1)
  return {{"4", presetWeights(Kernel::Four)},
          {"8", presetWeights(Kernel::Eight)},
          {"iso 0.7", isoWeights(0.7)},
          {"iwave 1", iwaveWeights(1.0)},
          {"skew", skew}};
}

// Phase speed omega / |k| and group speed d omega / d|k| at every Dp (0.9 .. 1), several
// wavelengths and directions (the axes and both diagonals). waveSpeed's group speed is a
// magnitude (filter.h "the group speed d omega / d|k|"; web/dispersion.js takes the same
// Math.abs), so |d omega / d|k|| is compared; for the named filters omega rises with |k|
// and the signed derivative is checked positive here as well.
TEST(FilterExact, PhaseAndGroupSpeedAreTheExactRootsArgument) {
  const double dps[] = {0.9, 0.95, 0.99, 1.0};
  const double lengths[] = {2.5, 3.0, 4.0, 6.0, 8.0, 16.0, 32.0};
  const double dirs[] = {0.0, kPi / 4, kPi / 2, 3 * kPi / 4, 0.3};
  int checked = 0;
  double worstPhase = 0, worstGroup = 0;
  for (const Named& f : namedFilters())
    for (double dp : dps)
      for (double len : lengths)
        for (double dir : dirs) {
          double k = 2 * kPi / len;
          double o = omegaOf(f.w, dp, k, dir);
          WaveSpeed got = waveSpeed(f.w, dp, len, dir);
          std::string where = std::string(f.name) + " dp " + std::to_string(dp) + " wavelength " +
                              std::to_string(len) + " dir " + std::to_string(dir);
          if (o < 0) {
            EXPECT_EQ(got.phase, 0.0) << where;
            continue;
          }
          double h = 1e-5 * k;
          double om = omegaOf(f.w, dp, k - h, dir), op = omegaOf(f.w, dp, k + h, dir);
          ASSERT_GE(om, 0.0) << where;
          ASSERT_GE(op, 0.0) << where;
          double group = (op - om) / (2 * h);
          EXPECT_NEAR(got.phase, o / k, 1e-9) << where;
          EXPECT_NEAR(got.group, std::fabs(group), 1e-5 * std::max(1.0, std::fabs(group))) << where;
          EXPECT_GT(group, 0.0) << where << ": omega rises with |k| for " << f.name;
          worstPhase = std::max(worstPhase, std::fabs(got.phase - o / k));
          worstGroup = std::max(worstGroup, std::fabs(got.group - std::fabs(group)));
          ++checked;
        }
  EXPECT_GT(checked, 500);
  std::printf("[ measured ] %d cases: worst |phase - exact| %.2g, |group - exact| %.2g cells/step\n", checked,
              worstPhase, worstGroup);
}

// Closed forms at points, worked by hand from cos omega = sqrt(Dp) S / 2:
//  kernel 4 along the axis at wavelength 2 (k = pi): S = cos pi + cos 0 = 0, omega = pi / 2,
//  phase = (pi / 2) / pi = 0.5 at any Dp (src/core/README.md's table: 0.500); along the diagonal at
//  wavelength 4 / sqrt(2)... kernel 4 at the diagonal, wavelength 2 sqrt(2) (kx = ky = pi/2):
//  S = 0 as well, phase (pi / 2) / (pi / sqrt(2)) = 1 / sqrt(2).
//  Dp 0.95, the uniform limit: cos omega(0) = sqrt(0.95), so a long wave's phase speed grows
//  as 1 / k (src/core/README.md: the frequency floor); at wavelength 1000 omega = acos(sqrt(0.95)) to
//  1e-5.
TEST(FilterExact, SpeedsAtHandWorkedPoints) {
  FilterWeights four = presetWeights(Kernel::Four);
  for (double dp : {0.9, 1.0}) {
    EXPECT_NEAR(waveSpeed(four, dp, 2.0, 0.0).phase, 0.5, 1e-12) << dp;
    EXPECT_NEAR(waveSpeed(four, dp, 2.0 * std::sqrt(2.0), kPi / 4).phase, 1.0 / std::sqrt(2.0), 1e-9) << dp;
  }
  // The group speed at k = pi along the axis for kernel 4, Dp 1: cos omega = (1 + cos k) / 2,
  // so -sin omega omega' = -sin k / 2 = 0 at k = pi: the group speed vanishes there.
  EXPECT_NEAR(waveSpeed(four, 1.0, 2.0, 0.0).group, 0.0, 1e-3);
  // Kernel 4, Dp 1, the axis at wavelength 4 (k = pi/2): cos omega = 1/2, omega = pi/3;
  // omega' = (sin k / 2) / sin omega = (1/2) / (sqrt(3)/2) = 1/sqrt(3).
  EXPECT_NEAR(waveSpeed(four, 1.0, 4.0, 0.0).phase, (kPi / 3) / (kPi / 2), 1e-12);
  EXPECT_NEAR(waveSpeed(four, 1.0, 4.0, 0.0).group, 1.0 / std::sqrt(3.0), 1e-6);
  // Dp 0.95, kernel 8 along the axis: S = (3 cos k + 1) / 2 (src/core/README.md's symbol at ky = 0), so
  // omega = acos(sqrt(0.95) (3 cos k + 1) / 4); as k -> 0 it tends to acos(sqrt(0.95)).
  for (double len : {1000.0, 32.0, 5.0}) {
    double k = 2 * kPi / len;
    EXPECT_NEAR(waveSpeed(presetWeights(Kernel::Eight), 0.95, len, 0.0).phase * k,
                std::acos(std::sqrt(0.95) * (3 * std::cos(k) + 1) / 4), 1e-12) << len;
  }
  EXPECT_NEAR(waveSpeed(presetWeights(Kernel::Eight), 0.95, 1e6, 0.0).phase * (2 * kPi / 1e6), std::acos(std::sqrt(0.95)), 1e-9);
  // The same wavelength at Dp 0.9 and 0.95 differ: sqrt(Dp) is in cos omega, not Dp.
  WaveSpeed a = waveSpeed(four, 0.9, 8.0, 0.0), b = waveSpeed(four, 0.95, 8.0, 0.0);
  double s8 = std::cos(2 * kPi / 8) + 1.0;
  EXPECT_NEAR(a.phase, std::acos(std::sqrt(0.9) * s8 / 2) / (2 * kPi / 8), 1e-12);
  EXPECT_NEAR(b.phase, std::acos(std::sqrt(0.95) * s8 / 2) / (2 * kPi / 8), 1e-12);
}

// symbolMin / symbolMax against a brute search: a 361 x 361 grid of [-pi, pi]^2, then a
// local grid search around the best point down to 1e-9 rad/cell (done here). Random filters
// with all nine weights free have their extremes of Re S off the coarse grid.
TEST(FilterExact, SymbolExtremesMatchABruteSearch) {
  std::mt19937 rng(2312);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<FilterWeights> filters = {presetWeights(Kernel::Four), presetWeights(Kernel::Eight),
                                        isoWeights(0.7), iwaveWeights(1.3)};
  for (int t = 0; t < 6; ++t) {
    FilterWeights w;
    for (float& v : w) v = static_cast<float>(u(rng));
    filters.push_back(w);
  }
  for (const FilterWeights& w : filters) {
    auto re = [&](double kx, double ky) { return symbol(w, kx, ky).real(); };
    for (int sign : {1, -1}) {
      const int m = 360;
      double best = -1e300, bx = 0, by = 0;
      for (int a = 0; a <= m; ++a)
        for (int b = 0; b <= m; ++b) {
          double kx = -kPi + 2 * kPi * a / m, ky = -kPi + 2 * kPi * b / m;
          double v = sign * re(kx, ky);
          if (v > best) { best = v; bx = kx; by = ky; }
        }
      for (double h = 2 * kPi / m; h > 1e-9; h *= 0.5)
        for (bool moved = true; moved;) {
          moved = false;
          for (int da = -2; da <= 2; ++da)
            for (int db = -2; db <= 2; ++db) {
              double kx = std::clamp(bx + da * h, -kPi, kPi), ky = std::clamp(by + db * h, -kPi, kPi);
              double v = sign * re(kx, ky);
              if (v > best + 1e-15) { best = v; bx = kx; by = ky; moved = true; }
            }
        }
      FilterReport r = analyzeFilter(w, 1.0);
      double got = sign > 0 ? r.symbolMax : r.symbolMin;
      EXPECT_NEAR(got, sign * best, 1e-9) << (sign > 0 ? "max" : "min") << " of weights " << w[0] << "," << w[1]
                                          << "," << w[2] << "," << w[3] << "," << w[4] << "," << w[5] << ","
                                          << w[6] << "," << w[7] << "," << w[8];
      if (sign < 0) { EXPECT_NEAR(re(r.symbolMinKx, r.symbolMinKy), r.symbolMin, 1e-9); }
    }
    // The weights' sum is S(0).
    double sum = 0;
    for (float v : w) sum += v;
    EXPECT_NEAR(analyzeFilter(w, 1.0).sum, sum, 1e-12);
  }
}

// The number after `key` in `text` (the first one).
double numberAfter(const std::string& text, const std::string& key) {
  size_t at = text.find(key);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size(), nullptr);
}

// Filters built to grow in a named mode (src/core/README.md, "An unstable filter is refused": the
// checkerboard, the uniform mode, a stripe, or a mode by its wave numbers and wavelength).
// Each expected mode and growth is worked out here: for a mirror filter S = c + 2 ax cos kx
// + 2 az cos ky + 4 d cos kx cos ky, so S at the four corners (0|pi, 0|pi) is c +- 2 ax +-
// 2 az +- 4 d, and the growth there is the largest root of the mode equation.
TEST(FilterExact, GrowingModeIsNamedAndItsGrowthIsTheLargestRoot) {
  struct Case {
    const char* what;
    FilterWeights w;
    double dp;
    const char* name;   // the name the message must give
    double kx, ky;      // that mode (up to the sign of each component)
  };
  const Case cases[] = {
      // iso c = 1: S(pi, pi) = 2 - 16/3 = -10/3 is the largest |S|.
      {"iso 1 at Dp 1", isoWeights(1.0), 1.0, "the checkerboard mode", kPi, kPi},
      // Every weight 0.3125 but the centre: S(0) = 2.5 (|S| elsewhere at most 2.5 * ...).
      {"sum 2.5 at Dp 0.95", mirror(0.0, 0.3125, 0.3125, 0.3125), 0.95, "the uniform mode", 0, 0},
      // c 0.3, ax -0.75, az 0.5: S(pi, 0) = 0.3 + 1.5 + 1 = 2.8; S(0, pi) = -2.2; S(0, 0) =
      // -0.2; S(pi, pi) = 0.8: a stripe of x-period 2.
      {"x stripe at Dp 0.99", mirror(0.3, -0.75, 0.5, 0.0), 0.99, "the stripe mode", kPi, 0},
      // The same turned a quarter: S(0, pi) = 2.8.
      {"z stripe at Dp 0.9", mirror(0.3, 0.5, -0.75, 0.0), 0.9, "the stripe mode", 0, kPi},
  };
  for (const Case& c : cases) {
    FilterReport r = analyzeFilter(c.w, c.dp);
    ASSERT_FALSE(r.stable) << c.what;
    EXPECT_EQ(r.problem.rfind(c.name, 0), 0u) << c.what << ": " << r.problem;
    EXPECT_NEAR(std::fabs(r.growthKx), c.kx, 1e-6) << c.what;
    EXPECT_NEAR(std::fabs(r.growthKy), c.ky, 1e-6) << c.what;
    double want = largestRoot(symbol(c.w, c.kx, c.ky), c.dp);
    EXPECT_NEAR(r.growth, want, 1e-9) << c.what;
    EXPECT_NEAR(numberAfter(r.problem, "grows by a factor "), want, 6e-5) << r.problem;
    EXPECT_NEAR(numberAfter(r.problem, "per step at Dp "), c.dp, 1e-9) << r.problem;
    EXPECT_NEAR(numberAfter(r.problem, "has symbol S = "), symbol(c.w, c.kx, c.ky).real(), 6e-5) << r.problem;
  }
}

// A filter that is not half-turn symmetric (src/core/README.md's example, sum 2) grows at Dp 0.9 in a
// general mode: the message names its wave numbers and its wavelength 2 pi / |k|, and the
// growth there is the worst over a brute k grid done here (within the grid's resolution).
TEST(FilterExact, GeneralGrowingModeIsNamedByItsWaveNumbers) {
  FilterWeights w = {0.1f, 0.3f, 0.2f, 0.35f, 0.05f, 0.25f, 0.15f, 0.4f, 0.2f};
  const double dp = 0.9;
  FilterReport r = analyzeFilter(w, dp);
  ASSERT_FALSE(r.stable);
  double worst = 0;
  const int m = 360;
  for (int a = 0; a <= m; ++a)
    for (int b = 0; b <= m; ++b) {
      double kx = -kPi + 2 * kPi * a / m, ky = -kPi + 2 * kPi * b / m;
      worst = std::max(worst, largestRoot(symbol(w, kx, ky), dp));
    }
  EXPECT_GE(r.growth, worst - 1e-12);
  EXPECT_LE(r.growth, worst + 1e-3);
  EXPECT_NEAR(r.growth, 1.089, 5e-4);  // src/core/README.md: "grows by 1.089 a step even at Dp 0.9"
  const std::string& p = r.problem;
  ASSERT_EQ(p.rfind("the mode (kx, ky) = (", 0), 0u) << p;
  double kx = 99, ky = 99;
  ASSERT_EQ(std::sscanf(p.c_str(), "the mode (kx, ky) = (%lf, %lf)", &kx, &ky), 2) << p;
  EXPECT_NEAR(kx, r.growthKx, 6e-4) << p;
  EXPECT_NEAR(ky, r.growthKy, 6e-4) << p;
  EXPECT_NEAR(largestRoot(symbol(w, r.growthKx, r.growthKy), dp), r.growth, 1e-9);
  double wavelength = numberAfter(p, "(wavelength ");
  EXPECT_NEAR(wavelength, 2 * kPi / std::hypot(r.growthKx, r.growthKy), 0.006 * wavelength) << p;
  // A complex symbol prints its imaginary part with its sign.
  std::complex<double> s = symbol(w, r.growthKx, r.growthKy);
  EXPECT_NE(p.find(std::string(s.imag() < 0 ? " - " : " + ")), std::string::npos) << p;
  EXPECT_NEAR(numberAfter(p, s.imag() < 0 ? " - " : " + "), std::fabs(s.imag()), 6e-5) << p;
}

// Stability at Dp below 1 follows Dp |S| <= 1 + Dp (src/core/README.md): iso c = 0.9 has S_min = 2 -
// 16 * 0.81 / 3 = -2.32, so it is unstable at Dp 1 (2.32 > 2) and stable at Dp 0.75
// (0.75 * 2.32 = 1.74 <= 1.75) but not at Dp 0.8 (1.856 > 1.8).
TEST(FilterExact, StabilityBoundAtDpBelowOne) {
  FilterWeights w = isoWeights(0.9);
  EXPECT_FALSE(analyzeFilter(w, 1.0).stable);
  EXPECT_FALSE(analyzeFilter(w, 0.8).stable);
  EXPECT_TRUE(analyzeFilter(w, 0.75).stable);
  FilterReport r = analyzeFilter(w, 0.8);
  EXPECT_NEAR(r.growth, largestRoot({2.0 - 16.0 * 0.81 / 3.0, 0.0}, 0.8), 1e-5);
}

}  // namespace
