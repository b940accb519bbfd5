// The filter lab (see filter.h).
#include "core/filter.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "core/params.h"

namespace sumyeon {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A mode counts as growing when Dp |S| exceeds 1 + Dp by more than this (float weights:
// a sum of 2 is 2 to a few 1e-8 only, and a double root at |S| = 2 grows linearly, not
// geometrically).
constexpr double kStabilityTolerance = 1e-6;

FilterWeights fromStencil(double centre, double axis, double diagonal) {
  float c = static_cast<float>(centre), a = static_cast<float>(axis), d = static_cast<float>(diagonal);
  return {d, a, d, a, c, a, d, a, d};
}

// A symmetric stencil whose weights sum to `sum` exactly in float: the neighbours are
// rounded to multiples of 2^-20 (a millionth), so the centre sum - 4 axis - 4 diagonal is
// a float. (A sum of 2 + 1e-8 would make the uniform mode grow by 1 + 1e-4 a step at Dp 1.)
FilterWeights exactStencil(double sum, double axis, double diagonal) {
  auto q = [](double v) { return std::round(v * 1048576.0) / 1048576.0; };
  double a = q(axis), d = q(diagonal);
  return fromStencil(sum - 4.0 * a - 4.0 * d, a, d);
}

std::string number(double v, const char* format = "%.4g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// The name of a mode for the messages: the checkerboard, a stripe, or its wave numbers.
std::string modeName(double kx, double ky) {
  auto near = [](double a, double b) { return std::fabs(a - b) < 1e-3; };
  double ax = std::fabs(kx), ay = std::fabs(ky);
  std::string k = "(kx, ky) = (" + number(kx, "%.3f") + ", " + number(ky, "%.3f") + ") rad/cell";
  if (near(ax, kPi) && near(ay, kPi)) return "the checkerboard mode " + k;
  if (ax < 1e-3 && ay < 1e-3) return "the uniform mode " + k;
  if ((near(ax, kPi) && ay < 1e-3) || (near(ay, kPi) && ax < 1e-3)) return "the stripe mode " + k;
  double wavelength = 2.0 * kPi / std::hypot(kx, ky);
  return "the mode " + k + " (wavelength " + number(wavelength, "%.3g") + " cells)";
}

struct Extreme {
  double value, kx, ky;
};

// The largest value of f over [-pi, pi]^2: a 97 x 97 grid (0 and +-pi on it), then a local
// search that halves its step around the best point.
template <class F>
Extreme maximise(F f) {
  const int m = 96;
  Extreme best{-1e300, 0.0, 0.0};
  for (int a = 0; a <= m; ++a)
    for (int b = 0; b <= m; ++b) {
      double kx = -kPi + 2.0 * kPi * a / m, ky = -kPi + 2.0 * kPi * b / m;
      double v = f(kx, ky);
      if (v > best.value) best = {v, kx, ky};
    }
  for (double h = 2.0 * kPi / m; h > 1e-7; h *= 0.5) {
    bool moved = true;
    while (moved) {
      moved = false;
      for (int da = -1; da <= 1; ++da)
        for (int db = -1; db <= 1; ++db) {
          double kx = std::clamp(best.kx + da * h, -kPi, kPi), ky = std::clamp(best.ky + db * h, -kPi, kPi);
          double v = f(kx, ky);
          if (v > best.value + 1e-15) { best = {v, kx, ky}; moved = true; }
        }
    }
  }
  return best;
}

}  // namespace

FilterWeights presetWeights(Kernel kernel) {
  if (kernel == Kernel::Four) return fromStencil(0.0, 0.5, 0.0);
  return fromStencil(0.0, 0.25, 0.25);
}

FilterWeights isoWeights(double c) {
  double c2 = c * c;
  return exactStencil(2.0, c2 * 4.0 / 6.0, c2 / 6.0);
}

FilterWeights iwaveWeights(double beta) {
  return exactStencil(2.0, -beta * kIwaveAxis, -beta * kIwaveDiagonal);
}

double filterSymbol(const FilterWeights& w, double kx, double ky, double* imag) {
  double re = 0.0, im = 0.0;
  for (int j = -1; j <= 1; ++j)
    for (int i = -1; i <= 1; ++i) {
      double c = w[static_cast<size_t>((j + 1) * 3 + (i + 1))];
      double phase = i * kx + j * ky;
      re += c * std::cos(phase);
      im -= c * std::sin(phase);
    }
  if (imag) *imag = im;
  return re;
}

double growthPerStep(double re, double im, double dp) {
  std::complex<double> s(re, im);
  std::complex<double> b = dp * s;
  std::complex<double> root = std::sqrt(b * b - 4.0 * dp);
  return std::max(std::abs(0.5 * (b + root)), std::abs(0.5 * (b - root)));
}

FilterReport analyzeFilter(const FilterWeights& w, double dp) {
  FilterReport r;
  r.weights = w;
  r.damping = dp;
  for (float v : w) r.sum += v;
  Extreme hi = maximise([&](double kx, double ky) { return filterSymbol(w, kx, ky); });
  Extreme lo = maximise([&](double kx, double ky) { return -filterSymbol(w, kx, ky); });
  Extreme im = maximise([&](double kx, double ky) {
    double i;
    filterSymbol(w, kx, ky, &i);
    return std::fabs(i);
  });
  r.symbolMax = hi.value;
  r.symbolMin = -lo.value;
  r.symbolMinKx = lo.kx;
  r.symbolMinKy = lo.ky;
  r.imagMax = im.value;
  // How far a mode is past the bound Dp |S| <= 1 + Dp (for a complex S: |lambda| > 1).
  Extreme g = maximise([&](double kx, double ky) {
    double i, s = filterSymbol(w, kx, ky, &i);
    return growthPerStep(s, i, dp);
  });
  r.growth = g.value;
  r.growthKx = g.kx;
  r.growthKy = g.ky;
  double worst;
  if (r.imagMax < 1e-9) {
    // A real symbol: the growth rises with |S|, so the mode is the symbol's largest |S|.
    const Extreme& e = std::fabs(r.symbolMin) > std::fabs(r.symbolMax) ? lo : hi;
    double s = filterSymbol(w, e.kx, e.ky);
    worst = dp * std::fabs(s) - (1.0 + dp);
    r.growth = std::max(r.growth, growthPerStep(s, 0.0, dp));
    r.growthKx = e.kx;
    r.growthKy = e.ky;
  } else {
    worst = r.growth - 1.0;
  }
  r.stable = worst <= kStabilityTolerance;
  r.marginal = r.stable && worst > -kStabilityTolerance;
  if (!r.stable) {
    double i, s = filterSymbol(w, r.growthKx, r.growthKy, &i);
    r.problem = modeName(r.growthKx, r.growthKy) + " has symbol S = " + number(s, "%.4f") +
                (r.imagMax >= 1e-9 ? (i < 0 ? " - " : " + ") + number(std::fabs(i), "%.4f") + "i" : "") +
                " and grows by a factor " + number(r.growth, "%.4f") + " per step at Dp " +
                number(dp) + " (stable needs Dp |S| <= 1 + Dp for every mode; the symbol spans [" +
                number(r.symbolMin, "%.4f") + ", " + number(r.symbolMax, "%.4f") + "], weights sum to " +
                number(r.sum, "%.6g") + ")";
  }
  // Long-wave speed: S ~ sum - a k^2 along a direction gives c = sqrt(a) (Dp = 1).
  auto longWave = [&](double dx, double dy) {
    const double k = 1e-3;
    double a = (r.sum - filterSymbol(w, k * dx, k * dy)) / (k * k);
    return a > 0.0 ? std::sqrt(a) : 0.0;
  };
  r.speedAxis = longWave(1.0, 0.0);
  r.speedDiagonal = longWave(std::sqrt(0.5), std::sqrt(0.5));
  return r;
}

WaveSpeed waveSpeed(const FilterWeights& w, double dp, double wavelength, double direction) {
  double k = 2.0 * kPi / wavelength;
  double dx = std::cos(direction), dy = std::sin(direction);
  auto omega = [&](double kk) {
    double c = std::sqrt(dp) * filterSymbol(w, kk * dx, kk * dy) / 2.0;
    if (!(c > -1.0 && c < 1.0)) return -1.0;
    return std::acos(c);
  };
  WaveSpeed out;
  double o = omega(k);
  if (o < 0.0) return out;
  out.phase = o / k;
  double h = 1e-4 * k;
  double a = omega(k - h), b = omega(k + h);
  if (a >= 0.0 && b >= 0.0) out.group = std::fabs(b - a) / (2.0 * h);
  return out;
}

}  // namespace sumyeon
