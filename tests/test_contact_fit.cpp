// The imprint's soft edge and its rim, and the sphere fitters' choices, against answers from
// outside the code under test.
//  - Imprint: a separate implementation of one contact (src/core/README.md, "Table 1", "Equation (3)",
//    "Volume and a smooth rim"; sphere_contact.h), in double, sharing no code with
//    src/core/sphere_contact.cpp: the footprint rho < rIn = r + hw, its coverage
//    a = smoothstep((rIn - rho) / (2 hw)), h <- h + a (y - h), and form `body`'s push
//    a * v_y dt clamped to the dent's depth. Compared per cell.
//  - Rim: the weights w = 16 (q (1 - q))^2 on a small case worked by hand (the numbers in the
//    comments), which cells get rim weight (none inside any footprint; elsewhere the largest,
//    masked by smoothstep(4 q) of each imprint whose band holds the cell: sphere_contact.cpp,
//    src/core/README.md, "masked smoothly to 0 inside any footprint"), for two overlapping imprints.
//  - Fitters: bisect's split and its choice of cell, the inscribed set's centres and radii, on
//    shapes whose best answer is worked out by hand: two joined spheres, two separate boxes,
//    an L-shaped prism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/height_field.h"
#include "core/sphere_contact.h"
#include "core/sphere_fit.h"
#include "mesh_fixtures.h"

using namespace sumyeon;
using sumyeon::test::kPi;

namespace {

// ---- The reference contact --------------------------------------------------------------

double smooth(double u) {
  if (!(u > 0)) return 0;
  if (u >= 1) return 1;
  return u * u * (3 - 2 * u);
}

struct Ref {
  std::vector<double> cur, prev;
  std::vector<double> coverage;  // a per vertex, 0 outside the footprint
};

// One dent imprint (mode -1), form `body`, kernel 8 (S: the mean of the 8 neighbours, clamped
// border), no rim. x of vertex i: -L/2 + i L/(n-1).
Ref refContact(int n, double size, const std::vector<float>& cur, const std::vector<float>& prev,
               const std::vector<float>& fix, double cx, double cy, double cz, double r, double softness,
               double af, double travel) {
  double spacing = size / (n - 1), hw = 0.5 * softness * spacing, rIn = r + hw;
  Ref out;
  out.cur.assign(cur.begin(), cur.end());
  out.prev.assign(prev.begin(), prev.end());
  out.coverage.assign(cur.size(), 0.0);
  std::vector<bool> changed(cur.size(), false);
  std::vector<double> pushOf(cur.size(), 0.0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double dx = -0.5 * size + col * spacing - cx, dz = -0.5 * size + row * spacing - cz;
      double rho = std::sqrt(dx * dx + dz * dz);
      if (!(rho < rIn)) continue;
      size_t i = static_cast<size_t>(row) * n + col;
      double s = std::sqrt(std::max(r * r - rho * rho, 0.0));
      double a = hw > 0 ? smooth((rIn - rho) / (2 * hw)) : 1.0;
      double y = cy - s;
      if (!(y < fix[i])) continue;  // the dent acts only below fixHeight
      out.coverage[i] = a;
      out.cur[i] = cur[i] + a * (y - cur[i]);
      pushOf[i] = a * travel;
      changed[i] = true;
    }
  auto at = [&](int c, int rr) {
    c = std::clamp(c, 0, n - 1);
    rr = std::clamp(rr, 0, n - 1);
    return out.cur[static_cast<size_t>(rr) * n + c];
  };
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      size_t i = static_cast<size_t>(row) * n + col;
      if (!changed[i]) continue;
      double S = 0.25 * (at(col - 1, row) + at(col + 1, row) + at(col, row - 1) + at(col, row + 1) +
                         at(col - 1, row - 1) + at(col + 1, row - 1) + at(col - 1, row + 1) + at(col + 1, row + 1));
      double depth = std::fabs(out.cur[i] - fix[i]);
      out.prev[i] = 0.5 * S - (1 + af) * std::clamp(pushOf[i], -depth, depth);
    }
  return out;
}

std::vector<float> wavy(int n, double size, double amp, double phase) {
  std::vector<float> v(static_cast<size_t>(n) * n);
  double spacing = size / (n - 1);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double x = -0.5 * size + col * spacing, z = -0.5 * size + row * spacing;
      v[static_cast<size_t>(row) * n + col] = static_cast<float>(amp * std::sin(3.1 * x + phase) * std::cos(2.3 * z - phase));
    }
  return v;
}

// ---- Rim weights by the documented formulas ------------------------------------------------

struct RimCircle { double x, z, rIn, rOut; };

// 0 inside any footprint (rho <= rIn); else the largest 16 (q (1 - q))^2 over the imprints
// whose band holds the vertex, times smoothstep(4 q) of each of them.
double refRimWeight(double x, double z, const std::vector<RimCircle>& cs) {
  double w = 0, mask = 1;
  for (const RimCircle& c : cs) {
    double d2 = (x - c.x) * (x - c.x) + (z - c.z) * (z - c.z);
    if (!(d2 < c.rOut * c.rOut)) continue;
    double q = (d2 - c.rIn * c.rIn) / (c.rOut * c.rOut - c.rIn * c.rIn);
    if (!(q > 0)) return 0;
    w = std::max(w, 16 * (q * (1 - q)) * (q * (1 - q)));
    mask *= smooth(4 * q);
  }
  return w * mask;
}

// ---- Meshes --------------------------------------------------------------------------------

TriMesh join(const TriMesh& a, const TriMesh& b) {
  TriMesh m = a;
  uint32_t base = static_cast<uint32_t>(m.positions.size());
  m.positions.insert(m.positions.end(), b.positions.begin(), b.positions.end());
  for (uint32_t i : b.indices) m.indices.push_back(base + i);
  return m;
}

TriMesh moved(TriMesh m, glm::vec3 by) {
  for (glm::vec3& p : m.positions) p += by;
  return m;
}

// The union of two balls of radius R centred at x = -c and x = +c (c < R), as one surface of
// revolution about x: each ball's visible part, meeting at the neck circle x = 0, radius
// sqrt(R^2 - c^2). `rings` latitude steps per ball.
TriMesh twoBalls(double R, double c, int rings, int segments) {
  test::Profile p;
  double t0 = std::acos(c / R);  // the neck's angle from +x, seen from the right ball's centre
  for (int k = 0; k <= rings; ++k) {  // left ball: angle from pi (its tip) down to t0
    double t = kPi - (kPi - t0) * k / rings;
    p.x.push_back(-c + R * std::cos(t));
    p.r.push_back(k == 0 ? 0.0 : R * std::sin(t));
  }
  for (int k = rings - 1; k >= 0; --k) {  // right ball: from the neck out to its tip
    double t = kPi - (kPi - t0) * k / rings;
    p.x.push_back(c - R * std::cos(t));
    p.r.push_back(k == 0 ? 0.0 : R * std::sin(t));
  }
  return test::revolve(p, segments);
}

// The L polygon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2), counter-clockwise, extruded z in [0, 1]:
// one closed surface (no inner faces), caps fanned from (0,0).
TriMesh lPrism() {
  const double P[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  TriMesh m;
  for (int z = 0; z < 2; ++z)
    for (const auto& q : P) m.positions.push_back({static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(z)});
  for (uint32_t i = 1; i + 1 < 6; ++i) {
    test::tri(m, 6, 6 + i, 6 + i + 1);  // top, +z
    test::tri(m, 0, i + 1, i);          // bottom, -z
  }
  for (uint32_t i = 0; i < 6; ++i) {
    uint32_t j = (i + 1) % 6;
    test::tri(m, i, j, 6 + j);
    test::tri(m, i, 6 + j, 6 + i);
  }
  return m;
}

double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
  double dx = bx - ax, dy = by - ay;
  double t = std::clamp(((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(px - ax - t * dx, py - ay - t * dy);
}

// Distance from a point inside the L prism to its surface: the nearer of the caps and the six
// side walls.
double lDistance(const glm::vec3& p) {
  const double P[6][2] = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  double d = std::min<double>(p.z, 1.0 - p.z);
  for (int i = 0; i < 6; ++i) {
    int j = (i + 1) % 6;
    d = std::min(d, segmentDistance(p.x, p.y, P[i][0], P[i][1], P[j][0], P[j][1]));
  }
  return d;
}

bool insideL(const glm::vec3& p) {
  bool inPlan = (p.x > 0 && p.x < 2 && p.y > 0 && p.y < 1) || (p.x > 0 && p.x < 1 && p.y > 0 && p.y < 2);
  return inPlan && p.z > 0 && p.z < 1;
}

SphereFit fit(const TriMesh& m, const char* method, int count, int resolution) {
  return test::fitWith(m, count, method, resolution);
}

}  // namespace

// Per cell against the reference: softness 0 (hard edge) and 3 cells, two sizes, a sphere
// centred on a vertex and one between vertices, over a wavy surface with fixHeight = h[t]
// (the capture of the same step). h[t] and h[t-1] both, to float rounding.
TEST(ImprintReference, SoftEdgeFadesExactlyAsTheSmoothstep) {
  const int n = 49;
  const double size = 6.0;  // spacing 0.125 m; vertex 24 is at 0
  struct Case { double x, z, r, softness; };
  int fadedCells = 0;
  for (Case c : {Case{0.0, 0.0, 0.3, 0.0}, Case{0.0, 0.0, 0.3, 3.0}, Case{0.07, -0.04, 0.3, 3.0},
                 Case{0.07, -0.04, 0.3, 0.0}, Case{0.0, 0.0, 0.55, 3.0}, Case{-0.41, 0.23, 0.55, 3.0}}) {
    HeightField f(n, static_cast<float>(size));
    f.current() = wavy(n, size, 0.03, 0.4);
    f.previous() = wavy(n, size, 0.03, 0.45);
    std::vector<float> fix = f.current();
    const double cy = 0.5 * c.r, af = -0.2, travel = -0.04;
    Ref want = refContact(n, size, f.current(), f.previous(), fix, c.x, cy, c.z, c.r, c.softness, af, travel);
    ImprintOptions o;  // form body, kernel 8
    o.softness = static_cast<float>(c.softness);
    o.keepVolume = false;
    std::vector<float> scratch;
    applyImprints(f, fix,
                  {Imprint{static_cast<float>(c.x), static_cast<float>(cy), static_cast<float>(c.z),
                           static_cast<float>(c.r), -1.0f, static_cast<float>(af), static_cast<float>(travel)}},
                  scratch, o);
    int changed = 0;
    for (size_t i = 0; i < want.cur.size(); ++i) {
      ASSERT_NEAR(f.current()[i], want.cur[i], 2e-6) << "h[t] cell " << i % n << "," << i / n << " r " << c.r << " soft " << c.softness;
      ASSERT_NEAR(f.previous()[i], want.prev[i], 2e-6) << "h[t-1] cell " << i % n << "," << i / n << " r " << c.r << " soft " << c.softness;
      if (want.coverage[i] > 0) ++changed;
      if (want.coverage[i] > 0.01 && want.coverage[i] < 0.99) ++fadedCells;
    }
    EXPECT_GT(changed, 10) << "the case presses some cells";
  }
  EXPECT_GT(fadedCells, 40) << "the soft cases have cells on the fade";
}

// One imprint, hard edge, r 0.5 on a 0.1 m grid: rIn = 0.5, rOut = rIn + max(2 r, 8 spacing)
// = 1.5, so q = (rho^2 - 0.25) / 2. The sphere dents water at rest (h = fix = 0) by
// y = -sqrt(0.25 - rho^2) with its centre at 0; the rim takes back dC = sum (y - 0) in
// proportion to w: h = -(dC / W) w, W = sum w. Hand values at vertices off the centre
// (rho^2 exact in tenths): rho = 1 (q 3/8): w = 16 (3/8 * 5/8)^2 = 0.87890625, mask 1;
// rho = 1.2 (q 0.595): w = 16 (0.595 * 0.405)^2 = 0.92918...; at (0.2, 0.5), rho^2 = 0.29:
// q = 0.02, w = 16 (0.0196)^2 = 0.00614656, times the mask smoothstep(0.08) = 0.018176.
// The ratios between cells do not depend on W; the values themselves are checked against W
// summed here (vertices on the edge rho = 0.5 are dented by at most float rounding).
TEST(ImprintReference, RimWeightsOfOneImprintByHand) {
  const int n = 41;
  const float size = 4.0f;  // spacing 0.1, vertex 20 at 0
  HeightField f(n, size);
  std::vector<float> fix(static_cast<size_t>(n) * n, 0.0f), scratch;
  ImprintOptions o;
  o.softness = 0.0f;
  o.keepVolume = true;
  applyImprints(f, fix, {Imprint{0.0f, 0.0f, 0.0f, 0.5f, -1.0f, 0.0f, 0.0f}}, scratch, o);
  auto h = [&](int dc, int dr) { return static_cast<double>(f.current()[static_cast<size_t>(20 + dr) * n + 20 + dc]); };
  // dC and W from the formulas, in double.
  double dC = 0, W = 0;
  std::vector<RimCircle> cs = {{0, 0, 0.5, 1.5}};
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double x = -2.0 + 0.1 * col, z = -2.0 + 0.1 * row, rho2 = x * x + z * z;
      if (rho2 < 0.25 - 1e-9) dC += -std::sqrt(0.25 - rho2);
      W += refRimWeight(x, z, cs);
    }
  double k = -dC / W;
  EXPECT_NEAR(h(12, 0) / h(10, 0), 16 * std::pow(0.595 * 0.405, 2) / 0.87890625, 1e-5);
  EXPECT_NEAR(h(0, -12) / h(10, 0), 16 * std::pow(0.595 * 0.405, 2) / 0.87890625, 1e-5);
  EXPECT_NEAR(h(2, 5) / h(10, 0), 0.00614656 * 0.018176 / 0.87890625, 1e-6);
  EXPECT_NEAR(smooth(0.08), 0.018176, 1e-9);
  EXPECT_NEAR(h(10, 0) / k, 0.87890625, 1e-4);
  EXPECT_NEAR(h(0, -10) / k, 0.87890625, 1e-4);
  // Inside the footprint: the dent alone, no rim.
  EXPECT_NEAR(h(0, 0), -0.5, 1e-6);
  EXPECT_NEAR(h(3, 0), -0.4, 1e-6);
  EXPECT_NEAR(h(3, 3), -std::sqrt(0.25 - 0.18), 1e-6);
  // On the edge rho = 0.5 (q = 0): nothing; beyond rOut = 1.5: nothing.
  EXPECT_NEAR(h(5, 0), 0.0, 1e-3);
  EXPECT_EQ(h(15, 0), 0.0);
  EXPECT_EQ(h(11, 11), 0.0);  // rho 1.556
  // The volume comes back: the grid's sum is 0 to float rounding.
  double sum = 0;
  for (float v : f.current()) sum += v;
  EXPECT_NEAR(sum, 0.0, 1e-5 * std::fabs(dC));
}

// Two overlapping imprints, A at (0.05, 0.05) and B at (0.65, 0.05), r 0.5, hard edge (no
// vertex lies on either edge: the offsets are half a cell). Each vertex's rim weight, by hand
// at a few vertices (q = (rho^2 - 0.25) / 2 for each):
//   (0.3, 0.1): rho_A^2 = 0.065, inside A: 0 (and the dent there).
//   (-0.9, 0.0): rho_A^2 = 0.905 (q 0.3275), B at 1.5508 beyond its band: w_A = 0.776117, mask 1.
//   (0.3, 0.8): rho_A^2 = 0.625 (q 0.1875, w 0.371338, mask smoothstep(0.75) = 0.84375),
//        rho_B^2 = 0.685 (q 0.2175, w 0.463455, mask smoothstep(0.87) = 0.953694): both bands
//        hold it: the larger w (B's) times both masks, 0.372932.
//   (0.0, 0.7): rho_A^2 = 0.425 (q 0.0875, w 0.10200, mask smoothstep(0.35) = 0.28175),
//        rho_B^2 = 0.845 (q 0.2975, w 0.698854, mask 1): the larger w (B's) times A's mask, 0.196902.
TEST(ImprintReference, RimOfTwoOverlappingImprintsTakesTheLargestOutsideBoth) {
  const int n = 41;
  const float size = 4.0f;
  HeightField f(n, size);
  std::vector<float> fix(static_cast<size_t>(n) * n, 0.0f), scratch;
  ImprintOptions o;
  o.softness = 0.0f;
  o.keepVolume = true;
  applyImprints(f, fix,
                {Imprint{0.05f, 0.0f, 0.05f, 0.5f, -1.0f, 0.0f, 0.0f}, Imprint{0.65f, 0.0f, 0.05f, 0.5f, -1.0f, 0.0f, 0.0f}},
                scratch, o);
  std::vector<RimCircle> cs = {{0.05, 0.05, 0.5, 1.5}, {0.65, 0.05, 0.5, 1.5}};
  // The union's dent (the deeper of the two) and W, from the formulas.
  double dC = 0, W = 0;
  std::vector<double> dent(f.current().size(), 0.0);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double x = -2.0 + 0.1 * col, z = -2.0 + 0.1 * row, y = 0;
      for (const RimCircle& c : cs) {
        double rho2 = (x - c.x) * (x - c.x) + (z - c.z) * (z - c.z);
        if (rho2 < 0.25) y = std::min(y, -std::sqrt(0.25 - rho2));
      }
      dent[static_cast<size_t>(row) * n + col] = y;
      dC += y;
      W += refRimWeight(x, z, cs);
    }
  double k = -dC / W;
  auto cell = [&](double x, double z) {
    return static_cast<size_t>(std::lround((z + 2.0) / 0.1)) * n + static_cast<size_t>(std::lround((x + 2.0) / 0.1));
  };
  auto w = [](double q) { return 16 * (q * (1 - q)) * (q * (1 - q)); };
  EXPECT_NEAR(f.current()[cell(0.3, 0.1)], -std::sqrt(0.25 - 0.065), 1e-6);
  EXPECT_NEAR(f.current()[cell(-0.9, 0.0)] / k, w(0.3275), 2e-5);
  EXPECT_NEAR(f.current()[cell(0.3, 0.8)] / k, 0.372932, 2e-5);
  EXPECT_NEAR(f.current()[cell(0.4, 0.8)] / k, 0.372932, 2e-5);  // its mirror about x = 0.35
  EXPECT_NEAR(f.current()[cell(0.0, 0.7)] / k, 0.196902, 2e-5);
  EXPECT_NEAR(f.current()[cell(0.7, 0.7)] / k, 0.196902, 2e-5);  // mirror
  EXPECT_NEAR(w(0.3275), 0.776117, 1e-6);  // the hand numbers above, from the formula
  EXPECT_NEAR(w(0.2175) * smooth(0.75) * smooth(0.87), 0.372932, 1e-6);
  EXPECT_NEAR(w(0.2975) * smooth(0.35), 0.196902, 1e-6);
  // Every cell: the dent inside either footprint (no rim there), k w elsewhere.
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      size_t i = static_cast<size_t>(row) * n + col;
      double x = -2.0 + 0.1 * col, z = -2.0 + 0.1 * row;
      double want = dent[i] < 0 ? dent[i] : k * refRimWeight(x, z, cs);
      ASSERT_NEAR(f.current()[i], want, 2e-6) << "vertex " << x << ", " << z;
    }
}

// Bisect on two joined balls (R 0.5 at x = -+0.3; neck radius 0.4 at x = 0), two spheres: the
// split is across x at the middle, x = 0 (by hand: the halves' spheres, centred at x = -+0.4
// in the middle of each half's box, reach the neck circle at sqrt(0.4^2 + 0.4^2) = 0.5657;
// total volume 2 * 4/3 pi 0.5657^3 = 1.52 m^3; the next candidate, a cut at x = -0.2, leaves
// 0.7 and 0.574: 2.23 m^3). The right half holds the neck's vertices (x = 0 is not < 0), so
// its sphere is exactly (0.4, 0, 0), 0.5657; the left's box ends at its last sample, within
// a sample of x = 0.
TEST(SphereFitReference, BisectSplitsTwoJoinedBallsAtTheNeck) {
  TriMesh m = twoBalls(0.5, 0.3, 16, 32);
  SphereFit f = fit(m, "bisect", 2, 64);
  ASSERT_EQ(f.spheres.size(), 2u);
  double h = 1.6 / 64;
  const FitSphere* left = &f.spheres[0];
  const FitSphere* right = &f.spheres[1];
  if (left->centre.x > right->centre.x) std::swap(left, right);
  EXPECT_NEAR(right->centre.x, 0.4, 1e-5);
  EXPECT_NEAR(right->centre.y, 0.0, 1e-5);
  EXPECT_NEAR(right->centre.z, 0.0, 1e-5);
  EXPECT_NEAR(right->radius, std::sqrt(0.32), 1e-5);
  EXPECT_NEAR(left->centre.x, -0.4, h);
  EXPECT_NEAR(left->centre.y, 0.0, 1e-5);
  EXPECT_NEAR(left->radius, std::sqrt(0.32), h);
}

// Bisect's choice of which cell to split: a unit cube centred at (-2.5, 0, 0) and a 2 x 0.5 x
// 0.5 bar centred at (2, 0, 0). Two spheres: the first cut (any of x = 0, -0.75, 0.75, -1.5)
// separates them: the cube's circumsphere (-2.5, 0, 0), sqrt(3)/2, and the bar's (2, 0, 0),
// sqrt(1 + 0.125) = 1.0607. Three: the cell with the most sphere volume beyond its mesh
// volume is split: the bar's (4/3 pi 1.0607^3 - 0.5 = 4.50 m^3) not the cube's (3.63 - 1 =
// 2.63): the cube's sphere stays, the bar's halves (1 x 0.5 x 0.5, circumradius 0.6124) sit at
// x = 1.5 and 2.5, each within half a sample (the halves' boxes end at their last samples).
TEST(SphereFitReference, BisectSplitsTheCellWithTheMostExcess) {
  TriMesh m = join(moved(test::box(1, 1, 1), {-2.5f, 0, 0}), moved(test::box(2, 0.5f, 0.5f), {2.0f, 0, 0}));
  const double h = 6.0 / 96;
  {
    SphereFit f = fit(m, "bisect", 2, 96);
    ASSERT_EQ(f.spheres.size(), 2u);
    std::vector<FitSphere> s = f.spheres;
    std::sort(s.begin(), s.end(), [](const FitSphere& a, const FitSphere& b) { return a.centre.x < b.centre.x; });
    EXPECT_NEAR(s[0].centre.x, -2.5, 1e-5);
    EXPECT_NEAR(s[0].radius, std::sqrt(3.0) / 2, 1e-5);
    EXPECT_NEAR(s[1].centre.x, 2.0, 1e-5);
    EXPECT_NEAR(s[1].radius, std::sqrt(1.125), 1e-5);
  }
  SphereFit f = fit(m, "bisect", 3, 96);
  ASSERT_EQ(f.spheres.size(), 3u);
  std::vector<FitSphere> s = f.spheres;
  std::sort(s.begin(), s.end(), [](const FitSphere& a, const FitSphere& b) { return a.centre.x < b.centre.x; });
  EXPECT_NEAR(s[0].centre.x, -2.5, 1e-5) << "the cube is not split";
  EXPECT_NEAR(s[0].radius, std::sqrt(3.0) / 2, 1e-5);
  EXPECT_NEAR(s[1].centre.x, 1.5, 0.5 * h);
  EXPECT_NEAR(s[2].centre.x, 2.5, 0.5 * h);
  for (int i : {1, 2}) {
    EXPECT_NEAR(s[i].centre.y, 0.0, 1e-5);
    EXPECT_NEAR(s[i].centre.z, 0.0, 1e-5);
    EXPECT_NEAR(s[i].radius, std::sqrt(0.375), 0.5 * h);
  }
}

// Inscribed on the L prism (arms 1 m thick, z in [0, 1]): the deepest inside points are half a
// metre from the walls; the samples sit at half-cell offsets (h = 2/64 from the box's corner),
// so the best a sample can be is 0.5 - h/2 = 0.484375 from every wall. One sphere: a deepest
// candidate, its radius its exact distance to the surface (computed here from the L's six side
// segments and its caps), and that is 0.484375. Two: both inside, radii their distances.
TEST(SphereFitReference, InscribedOnAnLPrismTakesADeepestPointAndItsDistance) {
  TriMesh m = lPrism();
  ASSERT_TRUE(isClosed(m));
  for (int count : {1, 2, 3}) {
    SphereFit f = fit(m, "inscribed", count, 64);
    ASSERT_EQ(f.spheres.size(), static_cast<size_t>(count));
    for (const FitSphere& s : f.spheres) {
      ASSERT_TRUE(insideL(s.centre)) << s.centre.x << "," << s.centre.y << "," << s.centre.z;
      EXPECT_NEAR(s.radius, lDistance(s.centre), 1e-6) << "count " << count;
      EXPECT_LE(s.radius, lDistance(s.centre)) << "inside the mesh";
    }
    EXPECT_NEAR(f.spheres[0].radius, 0.484375, 1e-6) << "count " << count;
    for (const FitSphere& s : f.spheres)
      std::printf("L, %d inscribed: (%.4f, %.4f, %.4f) r %.6f\n", count, s.centre.x, s.centre.y, s.centre.z, s.radius);
  }
  // The three-sphere set has one sphere in each arm's end and the corner, or at least one on
  // each side of the notch: a sphere with x > 1 (the lower arm's end) and one with y > 1.
  SphereFit f = fit(m, "inscribed", 3, 64);
  bool lowerArm = false, upperArm = false;
  for (const FitSphere& s : f.spheres) {
    lowerArm = lowerArm || s.centre.x > 1.2f;
    upperArm = upperArm || s.centre.y > 1.2f;
  }
  EXPECT_TRUE(lowerArm && upperArm);
}

// Inscribed on the two joined balls: two spheres, one at each ball's centre (within a sample
// and a half), each radius its ball's less the faceting's sag
// and its centre's offset (the facets' planes come nearer than the vertices: R cos of half a
// facet's diagonal angle); the deepest points of the union are the balls' centres, 0.5 from
// the surface; the neck's middle is only 0.4 deep.
TEST(SphereFitReference, InscribedOnTwoJoinedBallsFindsBothCentres) {
  TriMesh m = twoBalls(0.5, 0.3, 16, 32);
  SphereFit f = fit(m, "inscribed", 2, 64);
  ASSERT_EQ(f.spheres.size(), 2u);
  double h = 1.6 / 64;
  std::vector<FitSphere> s = f.spheres;
  std::sort(s.begin(), s.end(), [](const FitSphere& a, const FitSphere& b) { return a.centre.x < b.centre.x; });
  // A facet spans pi/16 of longitude and (pi - acos(0.6)) / 16 of latitude: its plane is no
  // nearer the ball's centre than R cos(half its diagonal's angle).
  double sag = std::hypot(kPi / 32, 0.5 * (kPi - std::acos(0.6)) / 16);
  for (int i = 0; i < 2; ++i) {
    glm::dvec3 c(i == 0 ? -0.3 : 0.3, 0, 0);
    double off = glm::length(glm::dvec3(s[i].centre) - c);
    EXPECT_LT(off, 1.5 * h) << i;
    EXPECT_LE(s[i].radius, 0.5 + off) << i;
    EXPECT_GE(s[i].radius, 0.5 * std::cos(sag) - off - 1e-5) << i;
    std::printf("two balls, inscribed %d: (%.4f, %.4f, %.4f) r %.5f\n", i, s[i].centre.x, s[i].centre.y, s[i].centre.z,
                s[i].radius);
  }
}
