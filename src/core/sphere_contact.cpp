// Table 1 on the CPU height field (see sphere_contact.h for the formulas): the capture (step 1),
// the imprint's plan, and applyImprints in the phases of the GPU's passes, one function each
// (imprintWinners and imprintShape: imprint.glsl, steps 3 and 4; imprintPrevPass:
// imprint_prev.glsl, step 6, with imprint_rows.glsl's and imprint_total.glsl's sums;
// imprintRimPass: imprint_rim.glsl, the volume-keeping rim).
#include "core/sphere_contact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/grid_coords.h"
#include "core/height_field.h"

namespace sumyeon {

CellBox cellsNear(int n, float size, float x, float z, float radius) {
  float h = gridSpacing(size, n);
  auto lo = [&](float v) { return std::max(0, static_cast<int>(std::floor(gridCoord(v - radius, size, h)))); };
  auto hi = [&](float v) { return std::min(n - 1, static_cast<int>(std::ceil(gridCoord(v + radius, size, h)))); };
  CellBox b;
  b.c0 = lo(x); b.c1 = hi(x); b.r0 = lo(z); b.r1 = hi(z);
  return b;
}

void growBox(CellBox& into, const CellBox& b) {
  if (b.empty()) return;
  if (into.empty()) { into = b; return; }
  into.c0 = std::min(into.c0, b.c0); into.c1 = std::max(into.c1, b.c1);
  into.r0 = std::min(into.r0, b.r0); into.r1 = std::max(into.r1, b.r1);
}

namespace {

// Squared horizontal distance from vertex (col, row) to (x, z), computed the way the shaders
// compute it (world position = -L/2 + index * spacing).
inline float dist2(float wx, float wz, float x, float z) {
  float dx = wx - x, dz = wz - z;
  return dx * dx + dz * dz;
}

// The rim weight of a vertex (sphere_contact.h): the largest 16 (q (1 - q))^2 over the
// imprints whose band holds it, times, for every imprint, the smooth mask that is 0 inside
// its footprint and 1 from a quarter of its band outward (so a swept path's rims never cut
// sharply at a neighbour's footprint).
float rimWeightAt(float wx, float wz, const std::vector<Imprint>& imprints,
                  const std::vector<ImprintGeometry>& geometry) {
  float w = 0.0f, mask = 1.0f;
  for (size_t k = 0; k < imprints.size(); ++k) {
    const ImprintGeometry& g = geometry[k];
    float d2 = dist2(wx, wz, imprints[k].x, imprints[k].z);
    if (!(d2 < g.rOut2)) continue;
    float q = (d2 - g.rIn2) * g.invBand;
    if (!(q > 0.0f)) return 0.0f;
    float b = q * (1.0f - q);
    w = std::max(w, 16.0f * (b * b));
    mask = mask * smoothCoverage(4.0f * q);
  }
  return w * mask;
}


}  // namespace

void applyCaptures(const HeightField& field, std::vector<float>& fix,
                   const std::vector<CaptureDisk>& disks) {
  const int n = field.n();
  for (const CaptureDisk& d : disks) {
    CellBox cb = cellsNear(n, field.size(), d.x, d.z, d.radius);
    for (int row = cb.r0; row <= cb.r1; ++row)
      for (int col = cb.c0; col <= cb.c1; ++col)
        if (dist2(field.worldX(col), field.worldZ(row), d.x, d.z) <= d.radius * d.radius)
          fix[static_cast<size_t>(row) * n + col] = field.at(col, row);
  }
}

ImprintGeometry imprintGeometry(const Imprint& m, float spacing, float halfSoft) {
  ImprintGeometry g;
  g.rIn = footprintRadius(m.radius, halfSoft);
  float rOut = rimOuterRadius(m.radius, spacing, halfSoft);
  g.rIn2 = g.rIn * g.rIn;
  g.rOut2 = rOut * rOut;
  g.invBand = 1.0f / (g.rOut2 - g.rIn2);
  return g;
}

ImprintPlan planImprints(const std::vector<Imprint>& imprints, int n, float size,
                         const ImprintOptions& o) {
  ImprintPlan plan;
  plan.spacing = gridSpacing(size, n);
  plan.halfSoft = 0.5f * o.softness * plan.spacing;
  plan.invSoft = plan.halfSoft > 0.0f ? 1.0f / (2.0f * plan.halfSoft) : 0.0f;
  for (const Imprint& m : imprints) {
    ImprintGeometry g = imprintGeometry(m, plan.spacing, plan.halfSoft);
    plan.geometry.push_back(g);
    growBox(plan.footprints, cellsNear(n, size, m.x, m.z, g.rIn));
    if (o.keepVolume) growBox(plan.rims, cellsNear(n, size, m.x, m.z, std::sqrt(g.rOut2)));
  }
  if (!o.keepVolume) return plan;
  // W in double: the rim pass scales by dC / W, so the rim's total is -dC to float rounding.
  double sum = 0.0;
  const CellBox& b = plan.rims;
  for (int row = b.r0; row <= b.r1; ++row)
    for (int col = b.c0; col <= b.c1; ++col)
      sum += rimWeightAt(vertexAt(col, size, plan.spacing), vertexAt(row, size, plan.spacing), imprints,
                         plan.geometry);
  plan.rimWeight = sum;
  return plan;
}

namespace {

// The imprint's working values, the CPU's copy of the GPU's working texels (imprint.glsl's
// target): per vertex of the footprint box a dent winner then a bulge winner, 4 floats each
// (height, AF, push; then after step 4 the height it replaced and a changed-vertex mark).
struct ImprintWork {
  HeightField& field;
  const std::vector<float>& fix;
  const std::vector<Imprint>& imprints;
  const ImprintPlan& plan;
  std::vector<float>& scratch;
  int bw;  // the footprint box's width

  float* at(int col, int row) const {
    const CellBox& box = plan.footprints;
    return &scratch[(static_cast<size_t>(row - box.r0) * bw + (col - box.c0)) * 8];
  }
  float worldX(int col) const { return vertexAt(col, field.size(), plan.spacing); }
  float worldZ(int row) const { return vertexAt(row, field.size(), plan.spacing); }
};

// What the imprint changed in the footprint box, summed row by row (imprint_rows.glsl, then
// the rows by imprint_total.glsl): dC in h[t], dP in h[t-1].
struct ImprintSums {
  float dC = 0.0f, dP = 0.0f;
};

// imprint.glsl, first half: Table 1, step 3. Each vertex under a sphere keeps its deepest dent
// and its highest bulge, with their AF and push.
void imprintWinners(const ImprintWork& work) {
  const int n = work.field.n();
  const float inf = std::numeric_limits<float>::infinity();
  const size_t boxCells = static_cast<size_t>(work.plan.footprints.cells());
  work.scratch.resize(boxCells * 8);
  for (size_t i = 0; i < boxCells; ++i) {
    float* w = &work.scratch[i * 8];
    w[0] = inf; w[1] = w[2] = w[3] = 0.0f;
    w[4] = -inf; w[5] = w[6] = w[7] = 0.0f;
  }
  const std::vector<float>& cur = work.field.current();
  const std::vector<float>& fix = work.fix;
  const bool soft = work.plan.halfSoft > 0.0f;
  for (size_t k = 0; k < work.imprints.size(); ++k) {
    const Imprint& im = work.imprints[k];
    const ImprintGeometry& g = work.plan.geometry[k];
    CellBox cb = cellsNear(n, work.field.size(), im.x, im.z, g.rIn);
    float r2 = im.radius * im.radius;
    for (int row = cb.r0; row <= cb.r1; ++row)
      for (int col = cb.c0; col <= cb.c1; ++col) {
        float d2 = dist2(work.worldX(col), work.worldZ(row), im.x, im.z);
        if (!(d2 < g.rIn2)) continue;
        size_t i = static_cast<size_t>(row) * n + col;
        float s = std::sqrt(std::max(r2 - d2, 0.0f));
        float a = soft ? smoothCoverage((g.rIn - std::sqrt(d2)) * work.plan.invSoft) : 1.0f;
        float* w = work.at(col, row);
        // Table 1, step 3: the sphere's surface meets fixHeight at this vertex.
        if (im.mode < 0.0f) {
          float y = im.y - s;
          float v = a >= 1.0f ? y : cur[i] + a * (y - cur[i]);
          if (y < fix[i] && v < w[0]) { w[0] = v; w[1] = im.accelFactor; w[2] = a * im.travel; }
        } else {
          float y = im.y + s;
          float v = a >= 1.0f ? y : cur[i] + a * (y - cur[i]);
          if (y > fix[i] && v > w[4]) { w[4] = v; w[5] = im.accelFactor; w[6] = a * im.travel; }
        }
      }
  }
}

// imprint.glsl, second half: Table 1, step 4. h[t] takes the sphere's shape; the winner's
// slot keeps the height it replaced. NOTE: with a bulge and a dent at one vertex the dent
// wins, as in the paper's union.
void imprintShape(const ImprintWork& work) {
  const int n = work.field.n();
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float>& cur = work.field.current();
  const CellBox& box = work.plan.footprints;
  for (int row = box.r0; row <= box.r1; ++row)
    for (int col = box.c0; col <= box.c1; ++col) {
      float* w = work.at(col, row);
      bool dent = w[0] != inf;
      if (!dent && w[4] == -inf) continue;
      if (!dent) std::copy(w + 4, w + 8, w);  // the bulge wins: its slot moves to the front
      size_t i = static_cast<size_t>(row) * n + col;
      w[4] = cur[i];
      w[5] = 1.0f;  // marks a changed vertex
      cur[i] = w[0];
    }
}

// Equation (3)'s h[t-1] at a changed vertex (imprint_prev.glsl), from its slot `w`: the new
// h[t], its AF and push, and the h[t] it replaced.
float imprintPrevAt(const ImprintWork& work, const ImprintOptions& o, int col, int row, size_t i,
                    const float* w) {
  const int n = work.field.n();
  const std::vector<float>& cur = work.field.current();
  const std::vector<float>& fix = work.fix;
  float y = w[0], af = w[1], before = w[4];
  float push = 0.0f;
  switch (o.form) {
    case AfForm::Offset: return y - af * (y - fix[i]);
    case AfForm::Push: push = y - before; break;
    case AfForm::Body: {
      // Never more than the dent's own depth a step (a 60 m/s shell moves 1 m a step).
      float depth = std::fabs(y - fix[i]);
      push = std::clamp(w[2], -depth, depth);
      break;
    }
    case AfForm::Share: push = 0.5f * (y - fix[i]); break;
  }
  // h[t-1] = (S h[t]) / 2 is the water at rest at time t (h[t+1] = h[t-1]): the wave
  // energy is least there for this h[t]. The form's push is added, scaled by (1 + AF).
  return 0.5f * convolveAt(cur.data(), n, col, row, o.kernel, o.weights.data()) - (1.0f + af) * push;
}

// imprint_prev.glsl: Table 1, step 6, equation (3) at every changed vertex; in the same walk
// the sums of the changes for the rim, in the order imprint_rows.glsl and imprint_total.glsl
// add them: every box vertex, each row left to right, then the rows bottom to top.
ImprintSums imprintPrevPass(const ImprintWork& work, const ImprintOptions& o) {
  const int n = work.field.n();
  const std::vector<float>& cur = work.field.current();
  std::vector<float>& prev = work.field.previous();
  const CellBox& box = work.plan.footprints;
  ImprintSums sums;
  for (int row = box.r0; row <= box.r1; ++row) {
    float rowC = 0.0f, rowP = 0.0f;
    for (int col = box.c0; col <= box.c1; ++col) {
      const float* w = work.at(col, row);
      size_t i = static_cast<size_t>(row) * n + col;
      if (w[5] != 1.0f) {
        rowC += cur[i] - cur[i];  // +0, as the shader adds for an unchanged vertex
        rowP += prev[i] - prev[i];
        continue;
      }
      float p = imprintPrevAt(work, o, col, row, i, w);
      rowC += w[0] - w[4];
      rowP += p - prev[i];
      prev[i] = p;
    }
    sums.dC += rowC;
    sums.dP += rowP;
  }
  return sums;
}

// imprint_rim.glsl: what the spheres pushed aside (and the vertical momentum they gave) goes
// to the rim, in h[t] and h[t-1], by each vertex's rim weight over the plan's total.
void imprintRimPass(const ImprintWork& work, const ImprintSums& sums) {
  const int n = work.field.n();
  std::vector<float>& cur = work.field.current();
  std::vector<float>& prev = work.field.previous();
  const float dC = sums.dC, dP = sums.dP;
  float invWeight = static_cast<float>(1.0 / work.plan.rimWeight);
  float kC = -(dC * invWeight), kP = -(dP * invWeight);
  const CellBox& rb = work.plan.rims;
  for (int row = rb.r0; row <= rb.r1; ++row)
    for (int col = rb.c0; col <= rb.c1; ++col) {
      float w = rimWeightAt(work.worldX(col), work.worldZ(row), work.imprints, work.plan.geometry);
      if (!(w > 0.0f)) continue;
      size_t i = static_cast<size_t>(row) * n + col;
      cur[i] += kC * w;
      prev[i] += kP * w;
    }
}

}  // namespace

// The GPU's passes in the same order (GpuWater::imprint): imprint (steps 3, 4), imprint_prev
// (step 6), then for the rim imprint_rows and imprint_total (the sums) and imprint_rim.
void applyImprints(HeightField& field, const std::vector<float>& fix,
                   const std::vector<Imprint>& imprints, std::vector<float>& scratch,
                   const ImprintOptions& o) {
  if (imprints.empty()) return;
  ImprintPlan plan = planImprints(imprints, field.n(), field.size(), o);
  const CellBox& box = plan.footprints;
  if (box.empty()) return;
  ImprintWork work{field, fix, imprints, plan, scratch, box.c1 - box.c0 + 1};
  imprintWinners(work);
  imprintShape(work);
  ImprintSums sums = imprintPrevPass(work, o);
  if (!o.keepVolume || !(plan.rimWeight > 0.0)) return;
  imprintRimPass(work, sums);
}

}  // namespace sumyeon
