// Table 1, steps 1, 4 and 6 on the CPU height field (see sphere_contact.h for the formulas).
#include "core/sphere_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/height_field.h"

namespace sumyeon {
namespace {

struct CellRange {
  int c0, c1, r0, r1;
};

// Vertices whose world position may lie within `radius` of (x, z).
CellRange cellsNear(const HeightField& f, float x, float z, float radius) {
  float h = f.spacing(), half = 0.5f * f.size();
  auto lo = [&](float v) { return std::max(0, static_cast<int>(std::floor((v - radius + half) / h))); };
  auto hi = [&](float v) { return std::min(f.n() - 1, static_cast<int>(std::ceil((v + radius + half) / h))); };
  return {lo(x), hi(x), lo(z), hi(z)};
}

// Squared horizontal distance from vertex (col, row) to (x, z), computed the way the shader
// computes it (world position = -L/2 + index * spacing).
inline float dist2(const HeightField& f, int col, int row, float x, float z) {
  float dx = f.worldX(col) - x, dz = f.worldZ(row) - z;
  return dx * dx + dz * dz;
}

}  // namespace

void applyCaptures(const HeightField& field, std::vector<float>& fix,
                   const std::vector<CaptureDisk>& disks) {
  const int n = field.n();
  for (const CaptureDisk& d : disks) {
    CellRange cr = cellsNear(field, d.x, d.z, d.radius);
    for (int row = cr.r0; row <= cr.r1; ++row)
      for (int col = cr.c0; col <= cr.c1; ++col)
        if (dist2(field, col, row, d.x, d.z) <= d.radius * d.radius)
          fix[static_cast<size_t>(row) * n + col] = field.at(col, row);
  }
}

void applyImprints(HeightField& field, const std::vector<float>& fix,
                   const std::vector<Imprint>& imprints, std::vector<float>& scratch) {
  if (imprints.empty()) return;
  const int n = field.n();
  const size_t cells = static_cast<size_t>(n) * n;
  // scratch holds, per vertex: dent y, dent AF, bulge y, bulge AF.
  const float inf = std::numeric_limits<float>::infinity();
  if (scratch.size() != cells * 4) {
    scratch.assign(cells * 4, 0.0f);
    for (size_t i = 0; i < cells; ++i) { scratch[i * 4] = inf; scratch[i * 4 + 2] = -inf; }
  }
  std::vector<size_t> touched;
  for (const Imprint& im : imprints) {
    CellRange cr = cellsNear(field, im.x, im.z, im.radius);
    for (int row = cr.r0; row <= cr.r1; ++row)
      for (int col = cr.c0; col <= cr.c1; ++col) {
        float d2 = dist2(field, col, row, im.x, im.z);
        if (!(d2 < im.radius * im.radius)) continue;
        size_t i = static_cast<size_t>(row) * n + col;
        float s = std::sqrt(im.radius * im.radius - d2);
        float* w = &scratch[i * 4];
        bool fresh = w[0] == inf && w[2] == -inf;
        // Table 1, step 3: the sphere's surface meets fixHeight at this vertex.
        if (im.mode < 0.0f) {
          float y = im.y - s;
          if (y < fix[i] && y < w[0]) { w[0] = y; w[1] = im.accelFactor; }
        } else {
          float y = im.y + s;
          if (y > fix[i] && y > w[2]) { w[2] = y; w[3] = im.accelFactor; }
        }
        if (fresh && (w[0] != inf || w[2] != -inf)) touched.push_back(i);
      }
  }
  std::vector<float>& cur = field.current();
  std::vector<float>& prev = field.previous();
  for (size_t i : touched) {
    float* w = &scratch[i * 4];
    bool dent = w[0] != inf;
    float y = dent ? w[0] : w[2];
    float af = dent ? w[1] : w[3];
    cur[i] = y;                          // Table 1, step 4: h[t] takes the sphere's shape
    prev[i] = y - af * (y - fix[i]);     // step 6, equation (3)
    w[0] = inf; w[1] = 0.0f; w[2] = -inf; w[3] = 0.0f;
  }
}

}  // namespace sumyeon
