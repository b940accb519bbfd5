// Table 1 of the paper, the part that touches the height field: saving fixHeight (step 1)
// and reshaping h[t] and h[t-1] under a bounding sphere (steps 4 and 6). The body logic
// (bodies.h) decides *which* spheres act; the functions here say *how*, per vertex. The
// GPU imprint shader computes exactly these formulas.
#pragma once

#include <vector>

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
};

// At most this many imprints act in one step (the GPU passes them as a uniform array).
constexpr int kMaxImprints = 64;

// Step 1 on the CPU: copy h[t] into fixHeight inside each disc.
void applyCaptures(const HeightField& field, std::vector<float>& fixHeight,
                   const std::vector<CaptureDisk>& disks);

// Steps 4 and 6 on the CPU. For every vertex (x, z) under a sphere of centre c, radius r:
//   s = sqrt(r^2 - |(x, z) - (cx, cz)|^2)
//   dent  (mode -1): y = cy - s, applied where y < fixHeight   (the lower part)
//   bulge (mode +1): y = cy + s, applied where y > fixHeight   (the upper part)
// Among several spheres the deepest dent wins, else the highest bulge (a swept sphere is a
// union). Then h[t] = y and, equation (3) as PAPER.md reconstructs it,
//   h[t-1] = h[t] - AF * (h[t] - fixHeight).
// `scratch` keeps per-vertex winners between calls (any vector; resized here).
void applyImprints(HeightField& field, const std::vector<float>& fixHeight,
                   const std::vector<Imprint>& imprints, std::vector<float>& scratch);

}  // namespace sumyeon
