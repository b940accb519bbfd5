// Table 1 of the paper, the part that touches the height field: saving fixHeight (step 1)
// and reshaping h[t] and h[t-1] under a bounding sphere (steps 4 and 6). The body logic
// (bodies.h) decides *which* spheres act; the functions here say *how*, per vertex. The
// GPU imprint and rim shaders compute exactly these formulas, in the same order.
#pragma once

#include <vector>

#include "core/params.h"

namespace sumyeon {

class HeightField;

// Step 1: where a body first touches the water, fixHeight <- h[t] inside this disc.
struct CaptureDisk {
  float x, z, radius;
};

// Steps 3-6 for one sphere position. mode -1: the body moves down, the lower part of the
// sphere is applied (a dent); +1: it moves up, the upper part (a bulge).
struct Imprint {
  float x, y, z, radius;
  float mode;
  float accelFactor;  // paper: AF for this body
  float travel = 0.0f;  // the body's vertical displacement this step, v_y * dt (form `body`)
};

// At most this many imprints act in one step (the GPU passes them as a uniform array).
constexpr int kMaxImprints = 64;

// Equation (3): how h[t-1] is changed under a sphere (Table 1, step 6). The paper's formula
// was lost in extraction; src/core/README.md, "Equation (3)", measures each form against the paper's claims.
// With y the new h[t] and v = h[t] - h[t-1] the velocity the step gives the water:
//   offset: h[t-1] = y - AF (y - fixHeight)     the first reconstruction (rejected:
//                                               AF = 0 is the energy minimum, so AF < 0 adds)
// The other three start from the water at rest at time t, h[t-1] = (S y) / 2 (then
// h[t+1] = h[t-1]: the discrete wave energy is least there for this h[t]), and add a push p
// scaled by (1 + AF):  h[t-1] = (S y) / 2 - (1 + AF) p,  so the energy grows as (1 + AF)^2:
//   body:   p = coverage * v_y dt, clamped to |y - fixHeight|: the water under the sphere
//           moves with the body (the default)
//   push:   p = y - h_before: the displacement the imprint itself gives the water this step
//   share:  p = 0.5 (y - fixHeight): a fixed share of the dent's depth
enum class AfForm { Offset, Push, Body, Share };

struct ImprintOptions {
  AfForm form = AfForm::Body;
  Kernel kernel = Kernel::Eight;  // the filter S, for the rest state (S h[t]) / 2
  FilterWeights weights = presetWeights(Kernel::Eight);  // S's weights for a general kernel
  // Width, in cells, of the smooth edge of a sphere's footprint (0: the hard edge of the
  // paper's per-vertex test). A footprint narrower than the grid can hold is spread over it.
  float softness = 0.0f;
  // What the imprint pushes aside goes into a rim around it, in h[t] and in h[t-1] alike,
  // so the water's volume and its mean vertical velocity are unchanged by any contact.
  bool keepVolume = false;
};

// Step 1 on the CPU: copy h[t] into fixHeight inside each disc.
void applyCaptures(const HeightField& field, std::vector<float>& fixHeight,
                   const std::vector<CaptureDisk>& disks);

// The grid geometry every imprint pass shares (CPU and GPU compute from these same floats).
// For an imprint of radius r, with hw = softness * spacing / 2:
//   footprint: vertices with rho < rIn = r + hw (rho: horizontal distance to the centre)
//   coverage:  a = smoothstep(u), u = (rIn - rho) * invSoft, invSoft = 1 / (2 hw)
//              (a = 1 for a hard edge, hw = 0)
//   rim:       rIn <= rho < rOut = rIn + max(2 r, 8 spacing), weight
//              w = 16 (q (1 - q))^2, q = (rho^2 - rIn^2) * invBand, invBand = 1 / (rOut^2 - rIn^2)
// A vertex inside any footprint has no rim weight; elsewhere it takes the largest, times
// smoothstep(4 q) of each imprint whose band holds it (src/core/README.md, Volume and a smooth rim).
struct ImprintGeometry {
  float rIn, rIn2, rOut2, invBand;
};
// The two radii of that rule, the one statement of each (the floaters' water ring and their
// pressure, bodies.cpp and float_pressure.h, use them too): rIn and rOut.
inline float footprintRadius(float r, float halfSoft) { return r + halfSoft; }
inline float rimOuterRadius(float r, float spacing, float halfSoft) {
  float a = 2.0f * r, b = 8.0f * spacing;
  return footprintRadius(r, halfSoft) + (a > b ? a : b);
}
ImprintGeometry imprintGeometry(const Imprint& imprint, float spacing, float halfSoft);

// The cells a step's imprints can change: the bounding box of their footprints (rows r0..r1,
// cols c0..c1, inclusive; empty when r0 > r1) and of their rims.
struct CellBox {
  int c0 = 0, c1 = -1, r0 = 0, r1 = -1;
  bool empty() const { return c0 > c1 || r0 > r1; }
  long long cells() const { return empty() ? 0 : static_cast<long long>(c1 - c0 + 1) * (r1 - r0 + 1); }
};
// The vertices whose world position may lie within `radius` of (x, z); a box grown by another.
CellBox cellsNear(int n, float size, float x, float z, float radius);
void growBox(CellBox& into, const CellBox& b);
struct ImprintPlan {
  float spacing = 0.0f, halfSoft = 0.0f, invSoft = 0.0f;
  std::vector<ImprintGeometry> geometry;  // one per imprint
  CellBox footprints, rims;
  double rimWeight = 0.0;  // W: the sum of the rim weights over the grid (0: no rim)
};
ImprintPlan planImprints(const std::vector<Imprint>& imprints, int n, float size,
                         const ImprintOptions& options);

// Smooth coverage of the footprint's edge: 3u^2 - 2u^3 clamped to [0, 1].
inline float smoothCoverage(float u) {
  if (!(u > 0.0f)) return 0.0f;
  if (u >= 1.0f) return 1.0f;
  return u * u * (3.0f - 2.0f * u);
}

// Steps 4 and 6 on the CPU. For every vertex under a sphere of centre c, radius r, with
// s = sqrt(max(r^2 - rho^2, 0)) and coverage a (above):
//   dent  (mode -1): y = cy - s, applied where y < fixHeight   (the lower part)
//   bulge (mode +1): y = cy + s, applied where y > fixHeight   (the upper part)
//   h[t] = h + a (y - h)                                        (step 4)
// Among several spheres the deepest dent wins, else the highest bulge (a swept sphere is a
// union). Then h[t-1] by equation (3) in options.form (above). With keepVolume the changes'
// sums dC (h[t]) and dP (h[t-1]) over the footprint box (each row summed left to right in
// float, then the rows bottom to top) go to the rim: h += -(dC / W) w, h[t-1] += -(dP / W) w.
// `scratch` is working memory proportional to the footprint box, kept between calls.
void applyImprints(HeightField& field, const std::vector<float>& fixHeight,
                   const std::vector<Imprint>& imprints, std::vector<float>& scratch,
                   const ImprintOptions& options = {});

}  // namespace sumyeon
