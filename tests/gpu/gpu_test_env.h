// What every GPU test shares: one hidden ES 3.0 context per test binary (a test without one
// FAILS, it never skips), and the field comparisons with their tolerance.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/water_backend.h"
#include "gpu/headless_gl.h"

namespace sumyeon::test {

inline HeadlessGl& testGl() {
  static HeadlessGl gl;
  return gl;
}

// NOTE: this never skips: CI must provide a context (xvfb-run + Mesa), else the test fails.
#define SUMYEON_REQUIRE_GL()                                                              \
  ASSERT_TRUE(::sumyeon::test::testGl().ok())                                             \
      << "no GL ES 3.0 context for the GPU tests: " << ::sumyeon::test::testGl().error()

// The equivalence bound: float32 rounding, relative to the field's peak magnitude.
constexpr double kRelativeTolerance = 1e-5;

inline double maxAbs(const std::vector<float>& a) {
  double m = 0.0;
  for (float v : a) m = std::max(m, static_cast<double>(std::fabs(v)));
  return m;
}

inline double maxAbsDiff(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
    m = std::max(m, std::fabs(static_cast<double>(a[i]) - b[i]));
  return m;
}

// A smooth, non-trivial start: a few bumps and a ripple, distinct in h[t] and h[t-1].
inline FieldState bumpyState(int n, float size) {
  FieldState s = FieldState::atRest(n);
  float spacing = size / static_cast<float>(n - 1);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      float x = -0.5f * size + col * spacing, z = -0.5f * size + row * spacing;
      size_t i = static_cast<size_t>(row) * n + col;
      float bump = 0.2f * std::exp(-((x - 1.0f) * (x - 1.0f) + (z + 2.0f) * (z + 2.0f)));
      float ripple = 0.05f * std::sin(1.7f * x) * std::cos(1.3f * z);
      s.current[i] = bump + ripple;
      s.previous[i] = 0.9f * bump + ripple;
      s.fixHeight[i] = 0.5f * ripple;
    }
  return s;
}

}  // namespace sumyeon::test
