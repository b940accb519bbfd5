// The wave lab's physics against closed forms (issue 22, item 6), on the CPU backend, several
// cases each. The grids have 1 m cells (size = grid - 1), so a length in metres is one in
// cells; the filter's dispersion relation is written here from its weights, not taken from
// the code under test:
//   kernel 8 at Dp 1, along the axis:  cos(omega) = 0.75 cos(k) + 0.25,
//   kernel iso (speed c):              cos(omega) = 1 + c^2 (cos(k) - 1),
// omega in radians a step, k in radians a cell; the medium of factor s scales the spread,
// cos(omega) = 1 + s^2 (S(k) / 2 - 1). Each test prints what it measured ("[lab] ...").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <regex>
#include <cstdio>
#include <string>
#include <vector>

#include "core/action_table.h"
#include "core/scene.h"
#include "core/scene_actions.h"
#include "core/setup.h"
#include "tools/sim_cli.h"
#include "core/wave_lab.h"
#include "core/filter.h"
#include "core/height_field.h"
#include "test_util.h"

using namespace sumyeon;

namespace {

constexpr double kPi = 3.14159265358979323846;
using Complex = std::complex<double>;

struct Filter {
  const char* kernel;
  double iso;  // the iso kernel's c; 0 for kernel 8
  // The closed-form frequency (radians a step) of wave number k along the axis, with a
  // medium factor s.
  double omega(double k, double s = 1.0) const {
    double half = iso > 0 ? 1.0 + iso * iso * (std::cos(k) - 1.0) : 0.75 * std::cos(k) + 0.25;  // S / 2
    return std::acos(1.0 + s * s * (half - 1.0));
  }
  // The wave number of frequency omega, by bisection on the closed form above.
  double waveNumber(double omega, double s = 1.0) const {
    double lo = 1e-6, hi = kPi;
    for (int i = 0; i < 100; ++i) {
      double mid = 0.5 * (lo + hi);
      (this->omega(mid, s) < omega ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};
const Filter kEight{"8", 0.0};
const Filter kIso{"iso", 0.7};

Params labParams(int grid, const Filter& filter, int sponge = 24) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Grid, grid), "");
  EXPECT_EQ(p.set(ParamId::Size, grid - 1.0), "");
  EXPECT_EQ(p.set(ParamId::Damping, 1.0), "");
  EXPECT_EQ(p.setText(ParamId::Kernel, filter.kernel), "");
  if (filter.iso > 0) { EXPECT_EQ(p.set(ParamId::IsoSpeed, filter.iso), ""); }
  EXPECT_EQ(p.setText(ParamId::Boundary, "absorb"), "");
  EXPECT_EQ(p.set(ParamId::Sponge, sponge), "");
  return p;
}

// Runs the action (the lab's rows of the table) on the scene; its item's id.
int act(Scene& scene, const char* name, ActionValues values, const char* text = "") {
  SceneActionHost host(scene);
  ActionInput in{std::move(values), text, ""};
  ActionResult r = runAction(name, host, scene.params(), in);
  EXPECT_EQ(r.error, "") << name;
  return r.id;
}

// The complex amplitude at frequency omega (radians a step) of every cell over the steps
// from `from` to `to`: sum h e^{-i omega t}.
struct LockIn {
  LockIn(int n, double omega) : n(n), omega(omega), a(static_cast<size_t>(n) * n) {}
  void add(const float* h, int step) {
    Complex e = std::exp(Complex(0.0, -omega * step));
    for (size_t i = 0; i < a.size(); ++i) a[i] += static_cast<double>(h[i]) * e;
  }
  Complex at(int col, int row) const { return a[static_cast<size_t>(row) * n + col]; }
  int n;
  double omega;
  std::vector<Complex> a;
};

// The wave number along a line of cells (col, row) + t (dc, dr), t = t0..t1: the mean of the
// amplitude's phase step from one cell to the next (no unwrapping needed), per cell length.
double phaseStep(const LockIn& li, int col, int row, int dc, int dr, int t0, int t1) {
  Complex sum = 0;
  for (int t = t0; t < t1; ++t)
    sum += li.at(col + (t + 1) * dc, row + (t + 1) * dr) * std::conj(li.at(col + t * dc, row + t * dr));
  return std::fabs(std::arg(sum)) / std::hypot(dc, dr);
}

// Cell (col, row) of world (x, z) on a grid of 1 m cells.
int cellOf(double w, int grid) { return static_cast<int>(std::lround(w + 0.5 * (grid - 1))); }

// Bilinear intensity at world (x, z).
double sampleAt(const std::vector<double>& f, int n, double x, double z) {
  double c = x + 0.5 * (n - 1), r = z + 0.5 * (n - 1);
  int c0 = static_cast<int>(std::floor(c)), r0 = static_cast<int>(std::floor(r));
  double u = c - c0, v = r - r0;
  auto at = [&](int cc, int rr) {
    cc = std::clamp(cc, 0, n - 1), rr = std::clamp(rr, 0, n - 1);
    return f[static_cast<size_t>(rr) * n + cc];
  };
  return (1 - v) * ((1 - u) * at(c0, r0) + u * at(c0 + 1, r0)) + v * ((1 - u) * at(c0, r0 + 1) + u * at(c0 + 1, r0 + 1));
}

// The mean of h^2 over steps (from, to].
std::vector<double> meanSquare(Scene& scene, int from, int to) {
  int n = scene.params().grid();
  std::vector<double> sum(static_cast<size_t>(n) * n, 0.0);
  while (scene.steps() < to) {
    scene.step();
    if (scene.steps() <= from) continue;
    const float* h = scene.water().currentData();
    for (size_t i = 0; i < sum.size(); ++i) sum[i] += static_cast<double>(h[i]) * h[i];
  }
  for (double& v : sum) v /= (to - from);
  return sum;
}

// The angles (degrees from +z, in (lo, hi)) of the local minima of the intensity on an arc of
// radius R about (cx, cz), refined by a parabola through the three samples.
std::vector<double> arcMinima(const std::vector<double>& f, int n, double cx, double cz, double R, double lo,
                              double hi) {
  const double stepDeg = 0.25;
  std::vector<double> theta, value;
  for (double t = lo; t <= hi; t += stepDeg) {
    double r = t * kPi / 180;
    theta.push_back(t);
    value.push_back(sampleAt(f, n, cx + R * std::sin(r), cz + R * std::cos(r)));
  }
  std::vector<double> out;
  for (size_t i = 2; i + 2 < value.size(); ++i)
    if (value[i] < value[i - 1] && value[i] <= value[i + 1] && value[i] < value[i - 2] && value[i] <= value[i + 2]) {
      double a = value[i - 1], b = value[i], c = value[i + 1], den = a - 2 * b + c;
      out.push_back(theta[i] + (den > 0 ? 0.5 * (a - c) / den : 0.0) * stepDeg);
    }
  return out;
}

double frequencyHz(double omega, const Params& p) { return omega / (2 * kPi * p.dt()); }

}  // namespace

// A point source's wavelength is c / f: the phase step along the axis, 1.5 to 3.5
// wavelengths out, against the closed form's wave number of the source's frequency.
TEST(WaveLab, PointSourceWavelengthIsCOverF) {
  for (const Filter& filter : {kEight, kIso})
    for (double lambda : {16.0, 24.0, 40.0}) {
      // A band of two wavelengths absorbs what reaches it (a thinner one sends long waves back).
      int sponge = static_cast<int>(2 * lambda), grid = static_cast<int>(2 * (3.5 * lambda + 10 + sponge)) | 1;
      Params p = labParams(grid, filter, sponge);
      Scene scene(p);
      double omega = filter.omega(2 * kPi / lambda), f = frequencyHz(omega, p);
      act(scene, "source", {{"x", 0}, {"z", 0}, {"f", f}, {"a", 0.01}});
      EXPECT_NEAR(sourceWavelength(f, p), lambda, 0.005 * lambda) << filter.kernel;
      int period = static_cast<int>(std::ceil(2 * kPi / omega)), warm = static_cast<int>(4.0 * lambda / 0.5);
      LockIn li(grid, omega);
      for (int s = 0; s < warm + 8 * period; ++s) {
        scene.step();
        if (s >= warm) li.add(scene.water().currentData(), scene.steps());
      }
      int c = cellOf(0, grid);
      double k = phaseStep(li, c, c, 1, 0, static_cast<int>(1.5 * lambda), static_cast<int>(3.5 * lambda));
      double measured = 2 * kPi / k;
      std::printf("[lab] point source, kernel %s: f %.4f Hz, wavelength %.3f cells (c/f %.3f)\n", filter.kernel, f,
                  measured, lambda);
      EXPECT_NEAR(measured, lambda, 0.02 * lambda) << filter.kernel << " lambda " << lambda;
    }
}

// Two sources d apart, in phase: the intensity's minima at d sin(theta) = (m + 1/2) lambda;
// in antiphase at d sin(theta) = m lambda. Far field: the arc is 5 d or more out.
TEST(WaveLab, TwoSourcesInterfereWhereThePathsDiffer) {
  struct Case { double lambda, d; bool antiphase; };
  for (Case c : {Case{16, 32, false}, Case{16, 48, false}, Case{20, 40, true}}) {
    const Filter& filter = kEight;
    double R = 5 * c.d;
    int grid = static_cast<int>(2 * (R + 30)) | 1;
    Params p = labParams(grid, filter);
    Scene scene(p);
    double omega = filter.omega(2 * kPi / c.lambda), f = frequencyHz(omega, p);
    act(scene, "source", {{"x", -c.d / 2}, {"z", 0}, {"f", f}});
    act(scene, "source", {{"x", c.d / 2}, {"z", 0}, {"f", f}, {"phase", c.antiphase ? 180.0 : 0.0}});
    int warm = static_cast<int>((R + 40) / 0.6), to = warm + 10 * static_cast<int>(std::round(2 * kPi / omega));
    // Through the scene's accumulator (core/intensity.h), started as water-sim starts it.
    act(scene, "startIntensity", {{"from", warm}});
    while (scene.steps() < to) scene.step();
    std::vector<float> mean;
    ASSERT_EQ(scene.intensity(mean), to - warm);
    std::vector<double> I(mean.begin(), mean.end());
    std::vector<double> minima = arcMinima(I, grid, 0, 0, R, 1, 70);
    std::vector<double> expected;
    for (int m = 0; m < 8; ++m) {
      double s = (m + (c.antiphase ? 0.0 : 0.5)) * c.lambda / c.d;
      if (s > 0 && s < std::sin(70 * kPi / 180)) expected.push_back(s);
    }
    ASSERT_EQ(minima.size(), expected.size()) << "lambda " << c.lambda << " d " << c.d;
    for (size_t m = 0; m < minima.size(); ++m) {
      double s = std::sin(minima[m] * kPi / 180);
      std::printf("[lab] two sources (%s), d %.0f, lambda %.0f: minimum %zu at sin %.4f (closed form %.4f)\n",
                  c.antiphase ? "antiphase" : "in phase", c.d, c.lambda, m, s, expected[m]);
      EXPECT_NEAR(s, expected[m], 0.05 * expected[m]);
    }
  }
}

// A plane wave through one slit of width a: the first minimum at a sin(theta) = lambda.
TEST(WaveLab, SingleSlitFirstMinimum) {
  struct Case { double lambda, a; };
  for (Case c : {Case{12, 36}, Case{12, 48}, Case{16, 48}}) {
    const Filter& filter = kEight;
    double R = 2.0 * c.a * c.a / c.lambda;
    int grid = static_cast<int>(R + 120) | 1;
    double half = 0.5 * (grid - 1), barrier = -half + 60;
    Params p = labParams(grid, filter);
    Scene scene(p);
    double omega = filter.omega(2 * kPi / c.lambda), f = frequencyHz(omega, p);
    // The source in the absorbing band: what the barrier sends back dies there, so no cavity
    // forms between the source (a hard source reflects) and the barrier.
    act(scene, "lineSource", {{"x0", -half}, {"z0", -half + 2}, {"x1", half}, {"z1", -half + 2}, {"f", f}});
    act(scene, "slits", {{"x0", -half}, {"z0", barrier}, {"x1", half}, {"z1", barrier}, {"n", 1}, {"w", c.a}, {"d", c.a}});
    int warm = static_cast<int>((R + 60) / 0.6);
    std::vector<double> I = meanSquare(scene, warm, warm + 10 * static_cast<int>(std::round(2 * kPi / omega)));
    std::vector<double> minima = arcMinima(I, grid, 0, barrier, R, 1, 40);
    ASSERT_FALSE(minima.empty());
    double s = std::sin(minima[0] * kPi / 180), expected = c.lambda / c.a;
    std::printf("[lab] single slit a %.0f, lambda %.0f: first minimum at sin %.4f (closed form %.4f)\n", c.a,
                c.lambda, s, expected);
    EXPECT_NEAR(s, expected, 0.10 * expected);
  }
}

// A closed wall, straight or slanted, thin (t = 0: 1.5 cells) or thick, across the whole
// square: of the energy a pulse sends at it, less than 1e-3 gets through. The energy beyond
// is measured against the same run without the wall.
TEST(WaveLab, ClosedWallStopsTheWave) {
  struct Case { double angleDeg, t; };
  for (Case c : {Case{0, 0}, Case{30, 0}, Case{45, 0}, Case{60, 3}}) {
    const int grid = 129;
    const double half = 64, a = c.angleDeg * kPi / 180, ux = std::cos(a), uz = std::sin(a);
    double beyond[2];
    for (int wall = 0; wall < 2; ++wall) {
      Params p = labParams(grid, kEight, 16);
      Scene scene(p);
      // The source below the line through the centre; "beyond" is the far side, past 3 cells.
      act(scene, "source", {{"x", 20 * uz}, {"z", -20 * ux}, {"f", 3}, {"a", 0.05}}, "pulse");
      if (wall) {
        double L = half / std::max(std::fabs(ux), std::fabs(uz));  // to the square's edge
        act(scene, "wall", {{"x0", -L * ux}, {"z0", -L * uz}, {"x1", L * ux}, {"z1", L * uz}, {"t", c.t}});
      }
      for (int s = 0; s < 160; ++s) scene.step();
      const float* h = scene.water().currentData();
      double e = 0;
      for (int row = 0; row < grid; ++row)
        for (int col = 0; col < grid; ++col) {
          double x = col - half, z = row - half;
          if (-x * uz + z * ux > 3 + c.t / 2) e += static_cast<double>(h[row * grid + col]) * h[row * grid + col];
        }
      beyond[wall] = e;
    }
    std::printf("[lab] closed wall at %.0f deg, t %.0f: energy beyond %.3g of the open run's %.3g (%.2g)\n", c.angleDeg,
                c.t, beyond[1], beyond[0], beyond[1] / beyond[0]);
    EXPECT_GT(beyond[0], 0.0);
    EXPECT_LT(beyond[1], 1e-3 * beyond[0]) << "angle " << c.angleDeg;
    // The filter reaches one cell: a wall that closes every 8-connected path (1.5 cells thin
    // at least) lets nothing at all through, however slanted.
    EXPECT_EQ(beyond[1], 0.0) << "angle " << c.angleDeg;
  }
}

// In a region of factor s a plane wave's wavelength is s lambda; the region reaches the
// absorbing band, so nothing comes back into it.
TEST(WaveLab, MediumShortensTheWavelength) {
  for (double s : {0.5, 0.7})
    for (double lambda : {32.0, 48.0}) {
      const int sponge = static_cast<int>(2 * lambda), grid = (2 * (sponge + 100)) | 1;
      const double half = 0.5 * (grid - 1);
      Params p = labParams(grid, kEight, sponge);
      Scene scene(p);
      double omega = kEight.omega(2 * kPi / lambda), f = frequencyHz(omega, p);
      act(scene, "lineSource", {{"x0", -half}, {"z0", -half + 2}, {"x1", half}, {"z1", -half + 2}, {"f", f}});
      act(scene, "medium", {{"x0", -half}, {"z0", 0}, {"x1", half}, {"z1", half}, {"s", s}}, "box");
      LockIn li(grid, omega);
      int warm = static_cast<int>((half + 100) / (0.5 * s)), period = static_cast<int>(std::ceil(2 * kPi / omega));
      for (int k = 0; k < warm + 6 * period; ++k) {
        scene.step();
        if (k >= warm) li.add(scene.water().currentData(), scene.steps());
      }
      int c = cellOf(0, grid);
      double measured = 2 * kPi / phaseStep(li, c, c, 0, 1, 10, 10 + static_cast<int>(2 * s * lambda));
      std::printf("[lab] medium s %.1f, lambda %.0f: wavelength %.3f (s lambda %.3f)\n", s, lambda, measured, s * lambda);
      EXPECT_NEAR(measured, s * lambda, 0.02 * s * lambda);
    }
}

// A plane wave at incidence theta1 onto a region of factor s bends to theta2 with
// sin(theta2) / sin(theta1) = s: the transmitted wave's direction from its phase steps.
TEST(WaveLab, RefractionFollowsSnell) {
  struct Case { double theta1, s; };
  for (Case c : {Case{20, 0.6}, Case{35, 0.6}, Case{30, 0.8}}) {
    const double lambda = 24;
    const int sponge = 48, grid = (2 * (sponge + 110)) | 1;
    const double half = 0.5 * (grid - 1), t1 = c.theta1 * kPi / 180;
    Params p = labParams(grid, kEight, sponge);
    Scene scene(p);
    double omega = kEight.omega(2 * kPi / lambda), f = frequencyHz(omega, p);
    // The source line, normal (sin t1, cos t1), 100 cells from the centre, clipped to the square.
    // A hard source reflects: what the interface sends back returns from it about 2 x 100
    // cells (230 steps) later, so the phase is read before that (from 2 periods after the
    // wave reaches the patch, for 5 periods).
    double nx = std::sin(t1), nz = std::cos(t1), cx = -100 * nx, cz = -100 * nz;
    // Along the line (cx, cz) + u (nz, -nx), the part inside the square.
    double lo = -1e9, hi = 1e9;
    for (auto [p0, d] : {std::pair{cx, nz}, std::pair{cz, -nx}}) {
      double a = (-half - p0) / d, b = (half - p0) / d;
      lo = std::max(lo, std::min(a, b)), hi = std::min(hi, std::max(a, b));
    }
    act(scene, "lineSource", {{"x0", cx + lo * nz}, {"z0", cz - lo * nx}, {"x1", cx + hi * nz}, {"z1", cz - hi * nx},
                              {"f", f}});
    act(scene, "medium", {{"x0", -half}, {"z0", 0}, {"x1", half}, {"z1", half}, {"s", c.s}}, "box");
    LockIn li(grid, omega);
    int period = static_cast<int>(std::ceil(2 * kPi / omega));
    int warm = static_cast<int>(100 / 0.8 + 45 / (0.8 * c.s)) + 2 * period;
    for (int k = 0; k < warm + 5 * period; ++k) {
      scene.step();
      if (k >= warm) li.add(scene.water().currentData(), scene.steps());
    }
    // The wave vector in the medium: phase steps along x and z, over a patch past the interface.
    Complex sx = 0, sz = 0;
    int c0 = cellOf(0, grid);
    for (int row = c0 + 15; row < c0 + 45; ++row)
      for (int col = c0 - 20; col < c0 + 20; ++col) {
        sx += li.at(col + 1, row) * std::conj(li.at(col, row));
        sz += li.at(col, row + 1) * std::conj(li.at(col, row));
      }
    double theta2 = std::atan2(std::fabs(std::arg(sx)), std::fabs(std::arg(sz)));
    double ratio = std::sin(theta2) / std::sin(t1);
    std::printf("[lab] refraction at %.0f deg into s %.1f: theta2 %.2f deg, sin ratio %.4f (s %.4f)\n", c.theta1, c.s,
                theta2 * 180 / kPi, ratio, c.s);
    EXPECT_NEAR(ratio, c.s, 0.05 * c.s);
  }
}

// A source moving at v: ahead the water bobs at f / (1 - v/c), behind at f / (1 + v/c), c the
// phase speed of its waves; the frequency from the probe's upward zero crossings.
TEST(WaveLab, MovingSourceShiftsTheFrequency) {
  for (double ratio : {0.2, 0.35}) {
    const double lambda = 32;
    const int sponge = 64, grid = (2 * (sponge + 130)) | 1;
    Params p = labParams(grid, kEight, sponge);
    Scene scene(p);
    double omega = kEight.omega(2 * kPi / lambda), f = frequencyHz(omega, p);
    double c = omega / (2 * kPi / lambda) / p.dt();  // m/s: cells a step / dt, cells of 1 m
    double v = ratio * c;
    act(scene, "source", {{"x", -80}, {"z", 0}, {"f", f}, {"a", 0.01}, {"vx", v}});
    int ahead = cellOf(100, grid), behind = cellOf(-120, grid), row = cellOf(0, grid);
    std::vector<double> upAhead, upBehind;
    float lastA = 0, lastB = 0;
    // Until the source is 40 cells from the probe ahead.
    int steps = static_cast<int>(140.0 / (v * p.dt()));
    for (int k = 0; k < steps; ++k) {
      scene.step();
      const float* h = scene.water().currentData();
      float a = h[row * grid + ahead], b = h[row * grid + behind];
      double t = scene.steps();
      if (lastA < 0 && a >= 0) upAhead.push_back(t - a / (a - lastA));
      if (lastB < 0 && b >= 0) upBehind.push_back(t - b / (b - lastB));
      lastA = a, lastB = b;
    }
    auto frequency = [&](const std::vector<double>& up) {  // Hz, over the later half of the crossings
      size_t first = up.size() / 2;
      return (up.size() - 1 - first) / ((up.back() - up[first]) * p.dt());
    };
    ASSERT_GE(upAhead.size(), 8u);
    ASSERT_GE(upBehind.size(), 8u);
    double fa = frequency(upAhead), fb = frequency(upBehind), ea = f / (1 - ratio), eb = f / (1 + ratio);
    std::printf("[lab] moving source v/c %.2f: ahead %.4f Hz (f/(1-v/c) %.4f), behind %.4f Hz (f/(1+v/c) %.4f)\n", ratio,
                fa, ea, fb, eb);
    EXPECT_NEAR(fa, ea, 0.05 * ea);
    EXPECT_NEAR(fb, eb, 0.05 * eb);
  }
}

// The refusals: a source whose waves would be under 4 cells, one as fast as its waves, a
// medium factor out of (0, 1], keys the kind does not read, a missing point.
TEST(WaveLab, RefusesWhatTheWaterCannotCarry) {
  Params p = labParams(129, kEight, 16);
  Scene scene(p);
  SceneActionHost host(scene);
  auto error = [&](const char* name, ActionValues v, const char* text = "") {
    return runAction(name, host, scene.params(), ActionInput{std::move(v), text, ""}).error;
  };
  // Kernel 8 at Dp 1: the 4-cell wave has cos(omega) = 0.75 cos(pi/2) + 0.25, omega = acos(0.25).
  double f4 = std::acos(0.25) / (2 * kPi * p.dt());
  EXPECT_EQ(error("source", {{"x", 0}, {"z", 0}, {"f", 0.99 * f4}}), "");
  std::string e = error("source", {{"x", 0}, {"z", 0}, {"f", 1.01 * f4}});
  EXPECT_NE(e.find("shorter than 4 cells"), std::string::npos) << e;
  EXPECT_NE(e.find(formatNumber(f4).substr(0, 6)), std::string::npos) << e << " (the limit " << f4 << ")";
  double c16 = kEight.omega(2 * kPi / 16) / (2 * kPi / 16) / p.dt(), f16 = kEight.omega(2 * kPi / 16) / (2 * kPi * p.dt());
  EXPECT_EQ(error("source", {{"x", 0}, {"z", 0}, {"f", f16}, {"vx", 0.98 * c16}}), "");
  e = error("source", {{"x", 0}, {"z", 0}, {"f", f16}, {"vx", 1.02 * c16}});
  EXPECT_NE(e.find("not slower than its waves"), std::string::npos) << e;
  EXPECT_NE(error("medium", {{"x0", -5}, {"z0", -5}, {"x1", 5}, {"z1", 5}, {"s", 1.5}}).find("s:"), std::string::npos);
  EXPECT_NE(error("medium", {{"x", 0}, {"z", 0}, {"r", 5}, {"s", 0.5}}, "box").find("'x' is not a key of a medium box"),
            std::string::npos);
  EXPECT_NE(error("wall", {{"x0", -5}, {"z0", 0}, {"x1", 5}}).find("z1: missing"), std::string::npos);
  EXPECT_NE(error("medium", {{"x", 0}, {"z", 0}, {"r", 5}}, "cone").find("shapes: box, disc, lens, prism, ramp"),
            std::string::npos);
  EXPECT_NE(error("wall", {{"x0", -500}, {"z0", 0}, {"x1", 5}, {"z1", 0}}).find("x0"), std::string::npos);
  EXPECT_TRUE(scene.lab().size() == 2u);  // the two good sources only
  EXPECT_NE(error("removeLab", {{"id", 99}}).find("not an item"), std::string::npos);
  EXPECT_EQ(error("removeLab", {{"id", scene.lab()[0].id}}), "");
  EXPECT_EQ(scene.lab().size(), 1u);
}

// The gallery: at least 20 setups, each one reads, runs on the scene and makes waves; its
// text written back reads as the same setup.
TEST(Setups, EveryGallerySetupReadsRunsAndRoundTrips) {
  EXPECT_GE(setupGallery().size(), 20u);
  for (const GallerySetup& g : setupGallery()) {
    sumyeon::Setup s;
    ASSERT_EQ(parseSetup(g.text, s), "") << g.name;
    EXPECT_EQ(s.name, g.name);
    EXPECT_FALSE(s.title.empty() || s.titleKo.empty() || s.about.empty() || s.aboutKo.empty()) << g.name;
    Params p;
    ASSERT_EQ(setupParams(s, p), "") << g.name;
    ASSERT_EQ(p.set(ParamId::Grid, 96), "");  // small, for the test: the setup's metres still fit
    Scene scene(p);
    SceneActionHost host(scene);
    ASSERT_EQ(runSetupActions(s, host, p), "") << g.name;
    float peak = 0;  // over 150 steps: the shell and the fish reach the water by then
    std::vector<float> h;
    for (int k = 0; k < 150; ++k) {
      scene.step();
      scene.heights(h);
      for (float v : h) peak = std::max(peak, std::fabs(v));
    }
    EXPECT_GT(peak, 1e-4f) << g.name << " makes no wave";
    sumyeon::Setup again;
    ASSERT_EQ(parseSetup(setupText(s), again), "") << setupText(s);
    EXPECT_EQ(setupText(again), setupText(s)) << g.name;
    EXPECT_EQ(again.actions.size(), s.actions.size());
  }
}

// A bad setup is refused, the message naming the field and why.
TEST(Setups, BadSetupsNameTheField) {
  struct Case { const char* text; const char* wanted; };
  const Case cases[] = {
      {"[1, 2]", "setup: expected an object, got a list"},
      {"{\"params\": {\"dp\": 1}", "setup: not JSON: expected ',' or '}' at character 21"},
      {"{\"colour\": 1}", "'colour' is not a key of a setup"},
      {"{\"params\": {\"dp\": 2}}", "params.dp: "},
      {"{\"params\": {\"depth\": 2}}", "params.depth: not a parameter"},
      {"{\"params\": {\"dp\": true}}", "params.dp: expected a number or a choice's label, got a boolean"},
      {"{\"do\": [{\"x\": 1}]}", "do[0]: no \"action\""},
      {"{\"do\": [{\"action\": \"teleport\"}]}", "do[0].action: 'teleport' is not an action of the table"},
      {"{\"do\": [{\"action\": \"wall\", \"x0\": 0}]}", "do[0] (wall): z0: missing"},
      {"{\"do\": [{\"action\": \"wall\", \"x0\": -1, \"z0\": 0, \"x1\": 1, \"z1\": 0, \"colour\": 3}]}",
       "do[0] (wall): 'colour' is not a known key"},
      {"{\"do\": [{\"action\": \"source\", \"x\": 0, \"z\": 0, \"f\": \"3\"}]}", "do[0] (source).f: expected a number, got a string"},
      {"{\"params\": {\"size\": 10}, \"do\": [{\"action\": \"disc\", \"x\": 7, \"z\": 0, \"r\": 1}]}",
       "do[0] (disc): x: '7' is out of range [-5, 5] m"},
      {"{\"params\": {\"dp\": 1}, \"do\": [{\"action\": \"source\", \"x\": 0, \"z\": 0, \"f\": 25}]}",
       "do[0] (source): f: 25 Hz makes waves shorter than 4 cells"},
      {"{\"probes\": [[0, 99]]}", "probes[0]: 99 is off the water"},
      {"{\"probes\": [[0]]}", "probes[0]: expected [x, z]"},
      {"{\"camera\": {\"zoom\": 2}}", "camera: 'zoom' is not yaw, pitch or distance"},
      {"{\"a\": [[[[[[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]]]]}", "nested deeper than 16"},
  };
  for (const Case& c : cases) {
    sumyeon::Setup s;
    std::string e = parseSetup(c.text, s);
    EXPECT_NE(e.find(c.wanted), std::string::npos) << c.text << "\n  said: " << e;
    EXPECT_TRUE(s.actions.empty() && s.params.empty()) << "a refused setup leaves nothing";
  }
}

// water-sim --setup runs a gallery setup or a file the same way: the same field, bit for bit.
TEST(Setups, WaterSimOpensAGallerySetupAndItsFile) {
  std::string path = ::testing::TempDir() + "/two-sources.json";
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_TRUE(f);
    std::fputs(findGallerySetup("two-sources"), f);
    std::fclose(f);
  }
  auto run = [](const std::string& setup) {
    const char* argv[] = {"water-sim", "--setup", setup.c_str(), "--grid", "112"};
    SimOptions o;
    std::string e;
    EXPECT_TRUE(parseSimArgs(5, argv, o, e)) << e;
    EXPECT_EQ(o.params.grid(), 112);  // the flag given wins
    EXPECT_EQ(o.params.damping(), 1.0f);  // the setup's
    Scene scene(o.params);
    SceneActionHost host(scene);
    EXPECT_EQ(runSetupActions(*o.setup, host, scene.params()), "");
    for (int k = 0; k < 40; ++k) scene.step();
    std::vector<float> h;
    scene.heights(h);
    return h;
  };
  std::vector<float> a = run("two-sources"), b = run(path);
  EXPECT_EQ(a, b);
  EXPECT_GT(*std::max_element(a.begin(), a.end()), 1e-4f);
}

// Bodies meet the lab's stone (Scene::meetWalls): a boat thrown at a wall at 1.5 m/s never
// has a sphere reach it and ends on its own side; a sphere dropped on a block rests on its top
// (kWallTop) and leaves the water untouched, while the same drop beside the block makes waves.
TEST(WaveLab, BodiesMeetTheStone) {
  for (int grid : {96, 128}) {
    Params p;
    ASSERT_EQ(p.set(ParamId::Grid, grid), "");
    ASSERT_EQ(p.set(ParamId::Size, 12.0), "");
    Scene s(p);
    LabItem wall;
    wall.kind = LabKind::Wall;
    wall.x0 = 1.0; wall.z0 = -5.0; wall.x1 = 1.0; wall.z1 = 5.0; wall.t = 0.2;
    ASSERT_GE(s.addLabItem(wall), 0);
    FloatSpec f;
    f.kind = BodyKind::Boat;
    f.x = -1.5f;
    f.headingDeg = 90.0f;  // its 2 m length along x, toward the wall
    f.velocity = glm::vec3(1.5f, 0.0f, 0.0f);
    int id = s.addFloater(f);
    float deepest = -1e9f;  // the farthest a sphere's surface got toward the wall
    for (int k = 0; k < 600; ++k) {
      s.step();
      const Body* b = s.body(id);
      ASSERT_NE(b, nullptr);
      for (size_t i = 0; i < b->spheres.size(); ++i) deepest = std::max(deepest, b->sphereCentre(i).x + b->spheres[i].radius);
    }
    EXPECT_LT(deepest, 0.9f + 12.0f / (grid - 1)) << "grid " << grid << ": no sphere enters the wall (its face at x = 0.9)";
    EXPECT_GT(deepest, 0.5f) << "grid " << grid << ": the boat did reach the wall";
    EXPECT_LT(s.body(id)->position.x, 0.0f) << "grid " << grid;

    for (bool onStone : {true, false}) {
      Scene d(p);
      LabItem block;
      block.kind = LabKind::Block;
      block.x0 = -1.0; block.z0 = -1.0; block.x1 = 1.0; block.z1 = 1.0;
      ASSERT_GE(d.addLabItem(block), 0);
      float x = onStone ? 0.0f : 3.0f;
      d.dropSphere({x, 0.0f, 0.3f, 2.0f, 1500.0f});
      for (int k = 0; k < 120; ++k) d.step();
      std::vector<float> h;
      d.heights(h);
      double e = 0.0;
      for (float v : h) e += double(v) * v;
      if (onStone) {
        ASSERT_EQ(d.bodies().size(), 1u);
        EXPECT_NEAR(d.bodies()[0].position.y - 0.3f, kWallTop, 1e-4) << "it rests on the block's top";
        EXPECT_EQ(e, 0.0) << "grid " << grid << ": the water is untouched";
      } else {
        EXPECT_GT(e, 1e-3) << "grid " << grid << ": beside the block the drop makes waves";
      }
    }
  }
}

// A gallery setup's words say the angle its geometry makes: the plane wave of the refraction
// and total-internal-reflection setups meets the medium's straight edge (a line z = const) at
// the angle "about" names (the refraction setup's text said 35 while its line met at 42.9).
TEST(Setups, TheStatedAngleOfIncidenceIsTheGeometrys) {
  for (const char* name : {"refraction", "total-internal-reflection"}) {
    sumyeon::Setup s;
    ASSERT_EQ(parseSetup(findGallerySetup(name), s), "") << name;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(s.about, m, std::regex(R"((\d+) degrees)"))) << s.about;
    double stated = std::stod(m[1]);
    const SetupAction* line = nullptr;
    for (const SetupAction& a : s.actions) if (a.action == "lineSource") line = &a;
    ASSERT_NE(line, nullptr) << name;
    auto value = [&](const char* key) {
      for (const auto& [k, v] : line->input.values) if (k == key) return v;
      ADD_FAILURE() << name << ": no " << key;
      return 0.0;
    };
    // The wave runs across its source line, so it meets the edge's normal (z) at the angle the
    // line makes with the edge (x).
    double angle = std::atan2(std::fabs(value("z1") - value("z0")), std::fabs(value("x1") - value("x0"))) * 180.0 / M_PI;
    EXPECT_NEAR(angle, stated, 1.0) << name << ": \"" << s.about << "\"";
    std::smatch k;
    ASSERT_TRUE(std::regex_search(s.aboutKo, k, std::regex(R"((\d+)도)"))) << s.aboutKo;
    EXPECT_EQ(k[1].str(), m[1].str()) << name << ": the Korean text says another angle";
  }
}

// A row whose slowed cells all share one s^2 (a box, disc or lens row) is stepped with that
// s^2 as a constant (LabField::rowSpeed2), not read per cell: the same bits as the per-cell
// path, and both equal equation (2) with the spread 2h + s^2 (temp - 2h) written out here
// (kernel 8, reflecting edges, Dp 1), at grids 33 and 64, with rows of two speeds (a box and
// a disc side by side) and rows of one (a lens, a prism) in one lab.
TEST(WaveLab, ARowOfOneSpeedStepsAsItsCellsDo) {
  for (int n : {33, 64}) {
    const float size = 0.5f * static_cast<float>(n - 1);
    const double H = 0.5 * size;  // the water spans [-H, H]
    std::vector<LabItem> items(4);
    for (LabItem& it : items) it.kind = LabKind::Medium;
    // A box and a disc of other speeds in the same rows (rows of two s^2), a lens and a
    // prism alone in theirs (rows of one).
    items[0].shape = MediumShape::Box, items[0].x0 = -H, items[0].z0 = 0.1 * H, items[0].x1 = -0.1 * H, items[0].z1 = 0.5 * H, items[0].s = 0.5;
    items[1].shape = MediumShape::Disc, items[1].x0 = 0.4 * H, items[1].z0 = 0.3 * H, items[1].r = 0.2 * H, items[1].s = 0.7;
    items[2].shape = MediumShape::Lens, items[2].x0 = 0.2 * H, items[2].z0 = -0.25 * H, items[2].r = 0.25 * H, items[2].w = 0.15 * H, items[2].s = 0.6;
    items[3].shape = MediumShape::Prism, items[3].x0 = -0.6 * H, items[3].z0 = -0.95 * H, items[3].x1 = 0.6 * H,
    items[3].z1 = -0.95 * H, items[3].x2 = 0.0, items[3].z2 = -0.6 * H, items[3].s = 0.4;
    LabField lab = rasterizeLab(items, n, size);
    LabField perCell = lab;
    perCell.rowSpeed2.assign(perCell.rowSpeed2.size(), 0.0f);
    int constant = 0, varying = 0;
    for (int y = 0; y < n; ++y)
      if (lab.slowFrom[y] < lab.slowTo[y]) (lab.rowSpeed2[y] > 0.0f ? constant : varying)++;
    ASSERT_GT(constant, 3) << "grid " << n;
    ASSERT_GT(varying, 1) << "grid " << n;
    StepOptions o;
    o.damping = 1.0f;
    o.boundary = Boundary::Reflect;
    HeightField a(n, size), b(n, size);
    for (HeightField* f : {&a, &b})
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          float v = 0.01f * std::sin(0.7f * x + 1.3f * y) * std::cos(0.4f * x - 0.9f * y);
          f->current()[static_cast<size_t>(y) * n + x] = v;
          f->previous()[static_cast<size_t>(y) * n + x] = 0.9f * v;
        }
    for (int k = 0; k < 40; ++k) {
      std::vector<float> cur = a.current(), prev = a.previous(), want(cur.size());
      auto h = [&](int x, int y) { return cur[static_cast<size_t>(std::clamp(y, 0, n - 1)) * n + std::clamp(x, 0, n - 1)]; };
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          double t = 0.0;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              if (dx || dy) t += 0.25 * h(x + dx, y + dy);
          double s2 = lab.speed2[static_cast<size_t>(y) * n + x], two = 2.0 * h(x, y);
          want[static_cast<size_t>(y) * n + x] = static_cast<float>(two + s2 * (t - two) - prev[static_cast<size_t>(y) * n + x]);
        }
      o.lab = &lab;
      a.step(o);
      o.lab = &perCell;
      b.step(o);
      ASSERT_EQ(a.current(), b.current()) << "grid " << n << ", step " << k;
      for (size_t i = 0; i < want.size(); ++i)
        ASSERT_NEAR(a.current()[i], want[i], 1e-6f) << "grid " << n << ", step " << k << ", cell " << i;
    }
  }
}

// A medium keeps a stable filter stable, so the filter lab's check of the uniform filter
// covers the lab (issue 22 item 2): at a cell of factor s the step's filter is s^2 C plus
// 2 (1 - s^2) at the centre, and the lab's check judges it stable for every s in (0, 1]
// wherever it judges C stable (8, 4, iso at its limit sqrt(3)/2, iWave). And run so, at Dp 1
// with iso near its limit (0.85), a random field under three media stays bounded for 3000
// steps (media of s 1.3, which the table refuses, blow the same run up).
TEST(WaveLab, AMediumKeepsAStableFilterStable) {
  const std::vector<FilterWeights> bases = {presetWeights(Kernel::Eight), presetWeights(Kernel::Four),
                                            isoWeights(std::sqrt(3.0) / 2.0), iwaveWeights(1.0)};
  for (const FilterWeights& c : bases) {
    ASSERT_TRUE(analyzeFilter(c, 1.0).stable);
    for (double s : {0.05, 0.3, 0.6, 0.95, 1.0}) {
      FilterWeights slowed;
      for (int i = 0; i < 9; ++i) slowed[i] = static_cast<float>(s * s * c[i]);
      slowed[4] += static_cast<float>(2.0 * (1.0 - s * s));
      EXPECT_TRUE(analyzeFilter(slowed, 1.0).stable) << "s " << s << ", C(0,0) " << c[4];
    }
  }
  auto peakAfter = [](double s) {
    const int n = 65;
    const float size = 16.0f;
    std::vector<LabItem> items(3);
    for (LabItem& it : items) it.kind = LabKind::Medium, it.s = s;
    items[0].shape = MediumShape::Box, items[0].x0 = -8, items[0].z0 = -8, items[0].x1 = 0, items[0].z1 = 8;
    items[1].shape = MediumShape::Disc, items[1].x0 = 3, items[1].z0 = 3, items[1].r = 3;
    items[2].shape = MediumShape::Ramp, items[2].x0 = 2, items[2].z0 = -6, items[2].x1 = 6, items[2].z1 = -2;
    LabField lab = rasterizeLab(items, n, size);
    if (s > 1.0) {  // the table refuses it and rasterizeLab keeps the slowest: set by hand
      for (LabItem& it : items) it.s = 0.5;
      lab = rasterizeLab(items, n, size);
      for (float& v : lab.speed2) if (v != 1.0f) v = static_cast<float>(s * s);
      for (float& v : lab.rowSpeed2) if (v > 0.0f) v = static_cast<float>(s * s);
      lab.version = 0;
    }
    StepOptions o;
    o.kernel = Kernel::Iso;
    o.weights = isoWeights(0.85);
    o.damping = 1.0f;
    o.boundary = Boundary::Reflect;
    o.lab = &lab;
    HeightField f(n, size);
    uint32_t x = 12345u;
    for (size_t i = 0; i < f.current().size(); ++i) {
      x = x * 1664525u + 1013904223u;
      f.current()[i] = f.previous()[i] = 0.01f * (static_cast<float>(x >> 8) / 16777216.0f - 0.5f);
    }
    float peak = 0.0f;
    for (int k = 0; k < 3000; ++k) {
      f.step(o);
      if (k < 2500) continue;
      for (float v : f.current()) peak = std::isfinite(v) ? std::max(peak, std::fabs(v)) : INFINITY;
    }
    return peak;
  };
  float inside = peakAfter(0.5), faster = peakAfter(1.3);
  std::printf("[lab] iso at 0.85, Dp 1, 3000 steps: peak %.3g m with s 0.5 media, %.3g with s 1.3 (from 0.005)\n",
              static_cast<double>(inside), static_cast<double>(faster));
  EXPECT_LT(inside, 0.05f);
  EXPECT_GT(faster, 1.0f) << "the run can see a blow-up";
}
