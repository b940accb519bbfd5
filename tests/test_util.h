// Helpers shared by the core tests: field measures and quick scene set-up.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/height_field.h"
#include "core/params.h"
#include "core/scene.h"

namespace sumyeon::test {

// Closed forms for the floaters' tests, in double and independent of bodies.cpp: a sphere's
// cap under depth d, and the height y of the upright body's centre of mass at which its
// spheres' caps below the plane `level` displace its mass (bisection on the caps).
inline double closedCap(double r, double d) {
  d = std::clamp(d, 0.0, 2.0 * r);
  return 3.14159265358979323846 * d * d * (3.0 * r - d) / 3.0;
}
inline double archimedesY(const std::vector<BoundingSphere>& spheres, double mass, double level = 0.0) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 200; ++i) {
    double y = 0.5 * (lo + hi), v = 0.0;
    for (const BoundingSphere& s : spheres) v += closedCap(s.radius, level - (y + s.offset.y - s.radius));
    (1000.0 * v > mass ? lo : hi) = y;
  }
  return 0.5 * (lo + hi);
}

inline float maxAbs(const std::vector<float>& v) {
  float m = 0.0f;
  for (float x : v) m = std::max(m, std::fabs(x));
  return m;
}

inline float minOf(const std::vector<float>& v) { return *std::min_element(v.begin(), v.end()); }
inline float maxOf(const std::vector<float>& v) { return *std::max_element(v.begin(), v.end()); }

// Params with the given values; fails the calling test on a bad value.
struct ParamsBuilder {
  Params p;
  ParamsBuilder& set(ParamId id, double v) {
    std::string e = p.set(id, v);
    if (!e.empty()) std::fprintf(stderr, "bad test parameter: %s\n", e.c_str());
    return *this;
  }
  ParamsBuilder& text(ParamId id, const char* v) {
    std::string e = p.setText(id, v);
    if (!e.empty()) std::fprintf(stderr, "bad test parameter: %s\n", e.c_str());
    return *this;
  }
  Params build() const { return p; }
};

// A smooth cosine dent of `depth` and radius `radiusCells` at vertex (col, row), both levels.
inline void cosineDent(HeightField& f, int col, int row, float depth, float radiusCells) {
  for (int y = 0; y < f.n(); ++y)
    for (int x = 0; x < f.n(); ++x) {
      float d = std::sqrt(static_cast<float>((x - col) * (x - col) + (y - row) * (y - row)));
      if (d >= radiusCells) continue;
      float h = -depth * 0.5f * (1.0f + std::cos(3.14159265f * d / radiusCells));
      f.current()[static_cast<size_t>(y) * f.n() + x] += h;
      f.previous()[static_cast<size_t>(y) * f.n() + x] += h;
    }
}

// Height at the vertex nearest a world point.
inline float heightAt(const std::vector<float>& h, const Params& p, float x, float z) {
  int n = p.grid();
  float spacing = p.size() / static_cast<float>(n - 1);
  int col = std::clamp(static_cast<int>(std::lround((x + 0.5f * p.size()) / spacing)), 0, n - 1);
  int row = std::clamp(static_cast<int>(std::lround((z + 0.5f * p.size()) / spacing)), 0, n - 1);
  return h[static_cast<size_t>(row) * n + col];
}

// A floater of `kind` placed at (x, z) and left 3 s, then a 0.4 m sphere dropped at (0, 0.5):
// how far the floater moved in the next 6 s, away from the drop and across that line (m).
struct DropPush { float away, across; };
inline DropPush pushByADrop(Scene& s, BodyKind kind, float x, float z) {
  FloatSpec f;
  f.kind = kind;
  f.x = x;
  f.z = z;
  int id = s.addFloater(f);
  for (int k = 0; k < 180; ++k) s.step();
  glm::vec3 before = s.body(id)->position;
  s.dropSphere({0.0f, 0.5f, 0.4f, 2.0f, 1500.0f});
  for (int k = 0; k < 360; ++k) s.step();
  glm::vec3 after = s.body(id)->position;
  glm::vec2 out = glm::normalize(glm::vec2(x, z - 0.5f)), moved(after.x - before.x, after.z - before.z);
  return {glm::dot(moved, out), std::fabs(moved.x * out.y - moved.y * out.x)};
}

}  // namespace sumyeon::test
