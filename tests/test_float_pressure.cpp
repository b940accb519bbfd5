// floatCoupling pressure (core/float_pressure.h, issue 21 item 4): a floater's hull as the
// water's rest shape under it. Expected values come from closed forms computed here: a
// sphere's immersed depth below a plane, Archimedes' draft by bisection on spherical caps,
// and the water a floater at rest should leave: flat, at the far water's level.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/float_pressure.h"
#include "core/scene.h"
#include "test_util.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

Params pressureParams(int grid, double size) {
  return ParamsBuilder().set(ParamId::Grid, grid).set(ParamId::Size, size).text(ParamId::FloatCoupling, "pressure").build();
}

}  // namespace

// Under one sphere the rest shape is the sphere's lower surface below the floater's plane,
// by hand: depth = (L + g.(x - c)) - (cy - sqrt(r^2 - rho^2)); 0 where that is not positive or
// outside the footprint; with a hard edge (halfSoft 0) exactly that, at points in and out.
TEST(FloatPressure, TheRestShapeIsTheHullBelowTheFloatersPlane) {
  struct Case { float cx, cz, r, cy, level, gx, gz; };
  for (Case c : {Case{0.0f, 0.0f, 0.3f, 0.0f, 0.0f, 0.0f, 0.0f}, Case{0.4f, -0.2f, 0.25f, 0.1f, 0.02f, 0.05f, -0.03f},
                 Case{-1.0f, 2.0f, 0.5f, -0.2f, 0.1f, 0.0f, 0.1f}}) {
    std::vector<Displacement> list = {{c.cx, c.cz, c.r, c.cy - c.level, c.gx, c.gz, 1}};
    for (float fx : {-1.2f, -0.7f, -0.3f, 0.0f, 0.2f, 0.55f, 0.9f, 1.1f})
      for (float fz : {-0.8f, 0.0f, 0.35f, 0.95f}) {
        float x = c.cx + fx * c.r, z = c.cz + fz * c.r;
        double rho2 = double(x - c.cx) * (x - c.cx) + double(z - c.cz) * (z - c.cz);
        double plane = c.level + c.gx * double(x - c.cx) + c.gz * double(z - c.cz);
        double depth = rho2 < double(c.r) * c.r ? plane - (c.cy - std::sqrt(double(c.r) * c.r - rho2)) : 0.0;
        double expected = depth > 0.0 ? -depth : 0.0;
        EXPECT_NEAR(displacementAt(list.data(), 1, x, z, 0.0f, 0.0f), expected, 2e-6) << x << "," << z;
      }
  }
}

// Two bodies add; a body's spheres take the deepest; a batch never splits a body that fits.
TEST(FloatPressure, BodiesAddAndABodysSpheresTakeTheDeepest) {
  std::vector<Displacement> one = {{0.0f, 0.0f, 0.3f, 0.0f, 0.0f, 0.0f, 1}};
  std::vector<Displacement> two = {{0.1f, 0.0f, 0.3f, -0.05f, 0.0f, 0.0f, 1}};
  float a = displacementAt(one.data(), 1, 0.05f, 0.0f, 0.0f, 0.0f);
  float b = displacementAt(two.data(), 1, 0.05f, 0.0f, 0.0f, 0.0f);
  std::vector<Displacement> same = {one[0], two[0]};
  EXPECT_FLOAT_EQ(displacementAt(same.data(), 2, 0.05f, 0.0f, 0.0f, 0.0f), std::min(a, b));
  two[0].body = 2;
  std::vector<Displacement> both = {one[0], two[0]};
  EXPECT_FLOAT_EQ(displacementAt(both.data(), 2, 0.05f, 0.0f, 0.0f, 0.0f), a + b);
  std::vector<Displacement> many;
  for (int body = 0; body < 30; ++body)
    for (int k = 0; k < 6; ++k) many.push_back({0.0f, 0.0f, 0.1f, 0.0f, 0.0f, 0.0f, body});
  std::vector<Batch> batches = displacementBatches(many);
  size_t covered = 0;
  for (Batch batch : batches) {
    EXPECT_LE(batch.end - batch.begin, static_cast<size_t>(kDisplaceBatch));
    EXPECT_EQ(batch.begin, covered);
    EXPECT_EQ((batch.end - batch.begin) % 6, 0u) << "a batch holds whole boats";
    covered = batch.end;
  }
  EXPECT_EQ(covered, many.size());
}

// The headline of issue 21 item 4: on calm water a buoy, a boat and a duck rest at their
// flat-water draft measured against the far water (within 2 mm), and the water next to the
// hull is the far water's level (within 2 mm), on grids 128 to 256.
TEST(FloatPressure, AFloaterAtRestLeavesTheWaterFlatAndSitsAtItsDraft) {
  for (BodyKind kind : {BodyKind::Buoy, BodyKind::Boat, BodyKind::Duck})
    for (int grid : {128, 160, 192, 256}) {
      const BodyKindDef& d = kindDef(kind);
      Scene s(pressureParams(grid, 12.0));
      FloatSpec f;
      f.kind = kind;
      f.x = 0.7f;
      f.z = -0.4f;
      f.headingDeg = 30.0f;
      int id = s.addFloater(f);
      for (int k = 0; k < 1200; ++k) s.step();  // 20 s
      const Body* b = s.body(id);
      ASSERT_NE(b, nullptr);
      std::vector<float> h;
      s.heights(h);
      double far = sampleHeight(h.data(), grid, 12.0f, -5.0f, 5.0f);
      double low = 1e9;
      for (const BoundingSphere& sp : d.spheres) low = std::min(low, double(sp.offset.y - sp.radius));
      double draft = -(archimedesY(d.spheres, d.mass) + low);
      double below = far - (b->position.y + low);
      // Beside the hull: 0.3 m past its reach, four ways.
      float reach = 0.0f;
      for (const BoundingSphere& sp : d.spheres) reach = std::max(reach, glm::length(sp.offset) + sp.radius);
      double beside = 0.0;
      for (int k = 0; k < 4; ++k) {
        double a = 1.5707963 * k;
        beside = std::max(beside, std::fabs(sampleHeight(h.data(), grid, 12.0f, 0.7f + (reach + 0.3f) * float(std::cos(a)),
                                                          -0.4f + (reach + 0.3f) * float(std::sin(a))) - far));
      }
      EXPECT_NEAR(below, draft, 0.002) << d.name << " grid " << grid;
      EXPECT_LT(beside, 0.002) << d.name << " grid " << grid;
      EXPECT_LT(std::fabs(far), 0.002) << d.name << " grid " << grid;
      std::printf("pressure: %s grid %d: draft %.4f m below the far water (Archimedes %.4f), beside the hull %+.5f m, far %+.5f m\n",
                  d.name, grid, below, draft, beside, far);
    }
}

// A 0.4 m sphere dropped 2 m away pushes the buoy and the duck away with the pressure too, and
// pulls no floater toward it (the boat, 2 m long, hardly moves: 0.02 m). A ring 1.5 m past the
// hull, tried to keep the floater from reading its own rings (src/core/README.md), gives a
// drop's short waves a slope of the wrong sign: the buoy and the boat were pulled 0.12 to 0.20 m
// toward the impact.
TEST(FloatPressure, ADropPushesFloatersAwayNotIn) {
  struct Case { BodyKind kind; float x, z; double least; };  // the drop is at (0, 0.5)
  for (Case c : {Case{BodyKind::Buoy, 2.0f, 0.5f, 0.1}, Case{BodyKind::Duck, 0.0f, 2.0f, 0.1},
                 Case{BodyKind::Buoy, 0.0f, -1.5f, 0.1}, Case{BodyKind::Boat, -2.5f, 0.5f, 0.0}}) {
    Scene s(pressureParams(160, 12.0));
    double away = pushByADrop(s, c.kind, c.x, c.z).away;
    EXPECT_GT(away, c.least) << kindDef(c.kind).name << " at " << c.x << "," << c.z;
    std::printf("pressure: %s at (%.1f, %.1f), grid 160: pushed %.3f m away in 6 s\n", kindDef(c.kind).name, c.x, c.z, away);
  }
}
