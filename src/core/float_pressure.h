// A floating body's pressure on the water (floatCoupling pressure; src/core/README.md,
// "Floating bodies"). The paper's imprint digs a body's dent into h and heaps what it pushes
// aside into a rim; for a body that stays in the water that dent is refilled by equation (2)
// every step and dug out again, and the circulation keeps a mound around the hull. A floating
// hull is instead a pressure on the surface: in the linear theory of a pressure patch the
// water's rest shape under it is the hull's immersed shape D (<= 0), and only the departure
// h - D travels as waves:
//   h[t+1] = D + Dp (S (h[t] - D) - (h[t-1] - D))        (S: equation (1)'s filter)
// run as three passes around the unchanged step: both fields minus D, equation (2), both plus D
// (the same D twice, so h[t] comes back). A floater at rest then leaves the water outside its
// hull flat; one that moves radiates waves from the change of D (the -D_tt of the forced wave
// equation), and the water's volume is kept without a rim (S's weights sum to 2).
//
// D under a sphere of centre c and radius r, at a vertex (x, z) at horizontal distance rho,
// with the floater's water plane level(x, z) = L + g . ((x, z) - (cx, cz)):
//   y = (cy - L) - s - (gx dx + gz dz),  s = sqrt(max(r^2 - rho^2, 0)),  dx = x - cx, dz = z - cz
//   D = a y where y < 0 and rho < rIn (the imprint's footprint, sphere_contact.h), else 0,
// a the imprint's soft-edge coverage; under several spheres of one body the deepest, and the
// bodies' D added (floaters do not overlap; a sum keeps the GPU's batches exact).
#pragma once

#include <vector>

#include "core/sphere_contact.h"

namespace sumyeon {

class HeightField;
struct Body;

struct Displacement {
  float x, z, radius;
  float depth;   // cy - L: the sphere's centre above the floater's water plane
  float gx, gz;  // the plane's slope
  int body;      // the body's id: a body's spheres are consecutive in a list
};

// With the pressure the ring lies two cells from the hull (bodies.h), where the floater's own
// rings reach it within a step: at the imprint's 10 % of critical heave damping they pump a
// light wide hull (the boat oscillates for good from grid 160, the buoy at 256; twice that
// still fails at 192 and 256). Three times holds the buoy, boat and duck at rest within
// 0.5 mm on grids 128 to 256 (tests/test_float_pressure.cpp).
constexpr float kPressureDamping = 3.0f;

// A pass takes at most this many spheres (the GPU's uniform array), whole bodies each; a
// longer list runs as several batches, each added to the fields in turn, on every backend.
constexpr int kDisplaceBatch = kMaxImprints;
struct Batch {
  size_t begin, end;
};
std::vector<Batch> displacementBatches(const std::vector<Displacement>& list);

// The spheres of a floater that cross its water plane, as Displacements (appended).
void appendDisplacements(const Body& body, std::vector<Displacement>& out);

// D at world (wx, wz) of the batch's spheres, for an edge of halfSoft metres (invSoft =
// 1 / (2 halfSoft), 0 for a hard edge), in the order displace.glsl computes it.
float displacementAt(const Displacement* list, size_t count, float wx, float wz, float halfSoft,
                     float invSoft);

// The vertices a batch's D can be non-zero at: its footprints' bounding box.
CellBox displacementBox(const Displacement* list, size_t count, int n, float size, float halfSoft);

// h[t] += sign D and h[t-1] += sign D, batch after batch over each batch's box (sign -1
// before equation (2), +1 after). `softness` in cells, as ImprintOptions::softness.
void applyDisplacements(HeightField& field, const std::vector<Displacement>& list, float sign,
                        float softness);

}  // namespace sumyeon
