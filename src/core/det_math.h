// Deterministic sin, cos, atan2 and log built from + - * / only, so that native and WebAssembly
// builds (glibc vs musl libm) compute bit-identical body paths.
#pragma once

namespace sumyeon::det {

constexpr double kPi = 3.14159265358979323846;

// sin(x) for any finite x: reduce to [-pi/2, pi/2] then an odd Taylor series to x^21.
inline double sin(double x) {
  const double twoPi = 2.0 * kPi;
  double k = static_cast<double>(static_cast<long long>(x / twoPi));
  x -= k * twoPi;
  if (x > kPi) x -= twoPi;
  if (x < -kPi) x += twoPi;
  if (x > kPi / 2) x = kPi - x;
  if (x < -kPi / 2) x = -kPi - x;
  double x2 = x * x, term = x, sum = x;
  for (int n = 1; n <= 10; ++n) {
    term *= -x2 / ((2.0 * n) * (2.0 * n + 1.0));
    sum += term;
  }
  return sum;
}

inline double cos(double x) { return sin(x + kPi / 2); }

// atan for |x| <= 1 by argument halving and a series; then atan2 by quadrant.
inline double atanUnit(double x) {
  // atan(x) = 2 atan(x / (1 + sqrt(1 + x^2))): two halvings bring |x| under 0.2.
  double scale = 1.0;
  for (int i = 0; i < 2; ++i) {
    double s = 1.0 + x * x;
    // Newton square root keeps this header free of libm.
    double r = s > 1.0 ? s : 1.0;
    for (int k = 0; k < 30; ++k) r = 0.5 * (r + s / r);
    x = x / (1.0 + r);
    scale *= 2.0;
  }
  double x2 = x * x, term = x, sum = x;
  for (int n = 1; n <= 12; ++n) {
    term *= -x2;
    sum += term / (2.0 * n + 1.0);
  }
  return scale * sum;
}

inline double atan2(double y, double x) {
  if (x == 0.0 && y == 0.0) return 0.0;
  double ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  double a = ay <= ax ? atanUnit(ay / ax) : kPi / 2 - atanUnit(ax / ay);
  if (x < 0) a = kPi - a;
  return y < 0 ? -a : a;
}

// ln(x) for x > 0: x = m 2^e with m in [0.75, 1.5), then ln m = 2 atanh((m-1)/(m+1)) by
// its series (|t| < 0.2, so 14 terms reach double precision).
inline double log(double x) {
  if (!(x > 0.0)) return -1e308;
  const double ln2 = 0.69314718055994530942;
  int e = 0;
  while (x >= 1.5) { x *= 0.5; ++e; }
  while (x < 0.75) { x *= 2.0; --e; }
  double t = (x - 1.0) / (x + 1.0), t2 = t * t, term = t, sum = t;
  for (int n = 1; n <= 14; ++n) {
    term *= t2;
    sum += term / (2.0 * n + 1.0);
  }
  return 2.0 * sum + e * ln2;
}

inline double radians(double degrees) { return degrees * (kPi / 180.0); }

}  // namespace sumyeon::det
