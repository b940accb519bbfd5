// The water a floating body feels and the water it presses: its ring of samples (bodies.h)
// and, with floatCoupling pressure, D and its passes (float_pressure.h). The GPU's
// displace.glsl computes displacementAt() with the same floats in the same order.
#include "core/float_pressure.h"

#include <algorithm>
#include <cmath>

#include "core/bodies.h"
#include "core/det_math.h"
#include "core/grid_coords.h"
#include "core/height_field.h"

namespace sumyeon {

float ringRadius(const Body& b, const Params& p) {
  float spacing = gridSpacing(p.size(), p.grid());
  if (p.floatCoupling() == FloatCoupling::Imprint) {
    // NOTE: inside the imprint's rim (rimOuterRadius reaches 2 r or 8 cells past the
    // footprint): the floater reads part of the mound its own dent keeps up (src/core/README.md,
    // "Floating bodies"). A ring past the rim was tried: it lets the boat's own rings pump it.
    float r = 0.0f;
    for (const BoundingSphere& s : b.spheres) r = std::max(r, s.radius);
    return horizontalExtent(b) + std::max(r, 2.0f * spacing) + 4.0f * spacing;
  }
  // Two cells past the farthest footprint edge: D is 0 there (float_pressure.h).
  float halfSoft = 0.5f * p.softness() * spacing;
  glm::mat3 turn = b.orientation();
  float reach = 0.0f;
  for (const BoundingSphere& s : b.spheres) {
    glm::vec3 a = turn * s.offset;
    reach = std::max(reach, std::sqrt(a.x * a.x + a.z * a.z) + footprintRadius(s.radius, halfSoft));
  }
  return reach + 2.0f * spacing;
}

void ringPoints(const Body& b, const Params& p, std::vector<glm::vec2>& out) {
  float r = ringRadius(b, p);
  for (int k = 0; k < kRingSamples; ++k) {
    double a = 2.0 * det::kPi * k / kRingSamples;
    out.push_back({b.position.x + r * static_cast<float>(det::cos(a)),
                   b.position.z + r * static_cast<float>(det::sin(a))});
  }
}

void setWaterSamples(Body& b, const float* h, const Params& p, int age) {
  const double dt = p.dt();
  // A least-squares plane through the ring: its mean is the level at the centre, and for
  // points evenly spaced on a circle of radius R the slope is (2 / (N R)) sum h_k (cos, sin).
  float r = ringRadius(b, p);
  double mean = 0.0, gx = 0.0, gz = 0.0;
  for (int k = 0; k < kRingSamples; ++k) {
    double a = 2.0 * det::kPi * k / kRingSamples;
    mean += h[k];
    gx += h[k] * det::cos(a);
    gz += h[k] * det::sin(a);
  }
  float level = static_cast<float>(mean / kRingSamples);
  int since = b.sampleAge - age;  // steps between the last samples and these
  b.waterRate = b.sampled && since > 0 ? static_cast<float>((level - b.waterLevel) / (dt * since)) : 0.0f;
  b.waterLevel = level;
  b.waterSlope = {static_cast<float>(2.0 * gx / (kRingSamples * r)), static_cast<float>(2.0 * gz / (kRingSamples * r))};
  b.sampled = true;
  b.sampleAge = age;
}

void appendDisplacements(const Body& b, std::vector<Displacement>& out) {
  for (size_t i = 0; i < b.spheres.size(); ++i) {
    glm::vec3 c = b.sphereCentre(i);
    float r = b.spheres[i].radius;
    float level = b.waterLevel + b.waterSlope.x * (c.x - b.position.x) + b.waterSlope.y * (c.z - b.position.z);
    // Table 1, step 2's test against the floater's plane: a sphere wholly below it or above
    // it does not press on the surface.
    if (!(c.y - r < level && c.y + r > level)) continue;
    out.push_back({c.x, c.z, r, c.y - level, b.waterSlope.x, b.waterSlope.y, b.id});
  }
}

std::vector<Batch> displacementBatches(const std::vector<Displacement>& list) {
  std::vector<Batch> batches;
  size_t begin = 0;
  while (begin < list.size()) {
    size_t end = begin, cut = begin;  // cut: the end of the last whole body that fits
    while (end < list.size() && end - begin < static_cast<size_t>(kDisplaceBatch)) {
      ++end;
      if (end == list.size() || list[end].body != list[end - 1].body) cut = end;
    }
    if (cut == begin) cut = end;  // one body with more spheres than a batch: split it
    batches.push_back({begin, cut});
    begin = cut;
  }
  return batches;
}

float displacementAt(const Displacement* list, size_t count, float wx, float wz, float halfSoft,
                     float invSoft) {
  float sum = 0.0f, least = 0.0f;
  for (size_t k = 0; k < count; ++k) {
    const Displacement& m = list[k];
    if (k > 0 && m.body != list[k - 1].body) {
      sum += least;
      least = 0.0f;
    }
    float dx = wx - m.x, dz = wz - m.z;
    float d2 = dx * dx + dz * dz;
    float rIn = footprintRadius(m.radius, halfSoft);
    if (!(d2 < rIn * rIn)) continue;
    float s = std::sqrt(std::max(m.radius * m.radius - d2, 0.0f));
    float y = (m.depth - s) - (m.gx * dx + m.gz * dz);
    if (!(y < 0.0f)) continue;
    float a = invSoft > 0.0f ? smoothCoverage((rIn - std::sqrt(d2)) * invSoft) : 1.0f;
    least = std::min(least, a >= 1.0f ? y : a * y);
  }
  return sum + least;
}

CellBox displacementBox(const Displacement* list, size_t count, int n, float size, float halfSoft) {
  CellBox box;
  for (size_t k = 0; k < count; ++k)
    growBox(box, cellsNear(n, size, list[k].x, list[k].z, footprintRadius(list[k].radius, halfSoft)));
  return box;
}

void applyDisplacements(HeightField& field, const std::vector<Displacement>& list, float sign,
                        float softness) {
  const int n = field.n();
  const float halfSoft = 0.5f * softness * field.spacing();
  const float invSoft = halfSoft > 0.0f ? 1.0f / (2.0f * halfSoft) : 0.0f;
  std::vector<float>& cur = field.current();
  std::vector<float>& prev = field.previous();
  for (Batch batch : displacementBatches(list)) {
    const Displacement* at = list.data() + batch.begin;
    const size_t count = batch.end - batch.begin;
    CellBox box = displacementBox(at, count, n, field.size(), halfSoft);
    for (int row = box.r0; row <= box.r1; ++row)
      for (int col = box.c0; col <= box.c1; ++col) {
        float d = sign * displacementAt(at, count, field.worldX(col), field.worldZ(row), halfSoft, invSoft);
        if (d == 0.0f) continue;
        size_t i = static_cast<size_t>(row) * n + col;
        cur[i] += d;
        prev[i] += d;
      }
  }
}

}  // namespace sumyeon
