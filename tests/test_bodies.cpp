// Table 1 of the paper: bounding spheres reshape the field, AF, the cannon shot and the fish
// (the paper's sections IV.1 and IV.2). Each test measures what the paper claims.
#include <gtest/gtest.h>

#include "core/fnv_hash.h"
#include "core/scene.h"
#include "test_util.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

Params cannonPreset() {
  Params p;
  applyScenarioPreset(p, Scenario::Cannon);
  return p;
}

std::string fieldHash(Scene& s) {
  std::vector<float> h;
  s.heights(h);
  return hex16(fnv1a64(h.data(), h.size() * 4));
}

// Runs until body `id` first touches the water; returns its impact.
Impact runToImpact(Scene& s, int id) {
  for (int k = 0; k < 2000 && !s.history()[static_cast<size_t>(id)].firstImpact; ++k) s.step();
  EXPECT_TRUE(s.history()[static_cast<size_t>(id)].firstImpact.has_value());
  return s.history()[static_cast<size_t>(id)].firstImpact.value_or(Impact{0, 0, 0});
}

TEST(Cannon, DefaultShotLandsWellInsideTheSquare) {
  Params p = cannonPreset();
  Trajectory t = predictShot(shotFrom(p), p.size(), p.dt());
  ASSERT_TRUE(t.landing.has_value());
  EXPECT_LT(std::fabs(t.landing->x), 0.25f * p.size());
  EXPECT_LT(std::fabs(t.landing->z), 0.25f * p.size());
  Scene s(p);
  int id = s.fire();
  Impact i = runToImpact(s, id);
  // The prediction uses the body's own integrator: the same point.
  EXPECT_NEAR(i.x, t.landing->x, 1e-4f);
  EXPECT_NEAR(i.z, t.landing->z, 1e-4f);
}

// Where the shell lands, against the parabola in closed form: from the barrel's mouth (the
// pivot (0, 1.5, -L/2) plus 1 m along the barrel) at v0 = J / m, the sphere's lowest point
// reaches the rest level when y0 + v0y t - g t^2 / 2 = r. The recorded impact is a sub-step's
// end (each at most r / 4 of travel) on the semi-implicit Euler path (height low by up to
// g t dt / 2, so the contact comes earlier by that over |v_y|): within those two of the curve.
TEST(Cannon, ShotsLandWhereTheParabolaMeetsTheWater) {
  struct Case { double elevation, azimuth, force, radius; };
  for (Case c : {Case{45, 0, 850, 0.25}, Case{30, 15, 600, 0.2}, Case{60, -20, 1500, 0.3}}) {
    Params p = ParamsBuilder().set(ParamId::Elevation, c.elevation).set(ParamId::Azimuth, c.azimuth)
                   .set(ParamId::Force, c.force).set(ParamId::Radius, c.radius).build();
    const double pi = 3.14159265358979323846, g = 9.81, dt = 1.0 / 60.0, r = c.radius;
    double mass = p.value(ParamId::Density) * 4.0 / 3.0 * pi * r * r * r;
    double v0 = std::min(c.force / mass, 60.0);
    double el = c.elevation * pi / 180.0, az = c.azimuth * pi / 180.0;
    double dx = std::cos(el) * std::sin(az), dy = std::sin(el), dz = std::cos(el) * std::cos(az);
    double x0 = dx, y0 = 1.5 + dy, z0 = -0.5 * p.size() + dz;
    double vy = v0 * dy, t = (vy + std::sqrt(vy * vy + 2.0 * g * (y0 - r))) / g;
    double lx = x0 + v0 * dx * t, lz = z0 + v0 * dz * t;
    double vh = v0 * std::hypot(dx, dz), vyLand = std::fabs(vy - g * t);
    double tolerance = 0.25 * r + vh * (g * t * dt / 2.0) / vyLand + 1e-3;
    Scene s(p);
    Impact i = runToImpact(s, s.fire());
    EXPECT_LT(std::hypot(i.x - lx, i.z - lz), tolerance)
        << "elevation " << c.elevation << " azimuth " << c.azimuth << ": landed (" << i.x << ", " << i.z
        << "), the parabola (" << lx << ", " << lz << ")";
    // and not trivially: the landing is metres out, on the side the azimuth turns to
    EXPECT_GT(std::hypot(lx, lz + 0.5 * p.size()), 3.0);
    if (c.azimuth != 0) { EXPECT_GT(i.x * c.azimuth, 0.0); }
  }
}

TEST(Cannon, ShellDigsACraterThatRisesIntoAColumn) {
  Params p = cannonPreset();
  float r = static_cast<float>(p.value(ParamId::Radius));
  Scene s(p);
  int id = s.fire();
  Impact impact = runToImpact(s, id);
  // The crater and the column are measured where the shell went under: its position when
  // wholly submerged (Table 1, step 2), a little past the first contact along its path.
  float lowest = 0.0f, highest = 0.0f;
  int lowestStep = 0, highestStep = 0;
  glm::vec3 under{impact.x, 0.0f, impact.z};
  std::vector<float> h;
  for (int k = 0; k < 150; ++k) {
    s.step();
    if (const Body* b = s.body(id); b && b->position.y + r > 0.0f) under = b->position;
    s.heights(h);
    float v = heightAt(h, p, under.x, under.z);
    if (v < lowest) { lowest = v; lowestStep = s.steps(); }
    if (lowestStep > 0 && v > highest) { highest = v; highestStep = s.steps(); }
  }
  std::printf("cannon preset: crater depth %.3f m = %.2f r at step %d; column %.3f m = %.2f r "
              "at step %d\n", -lowest, -lowest / r, lowestStep, highest, highest / r, highestStep);
  // The lower hemisphere carved while the shell goes under, then the water moving on with
  // the shell (equation (3), form body): 2.10 r measured for the default shot; the paper's
  // magnitudes (src/core/README.md, equation (3)'s condition 4): a few radii at most.
  EXPECT_GT(-lowest, 1.3f * r);
  EXPECT_LT(-lowest, 3.0f * r);
  EXPECT_GT(highestStep, lowestStep);
  EXPECT_GT(highest, 0.1f * r);    // then the same point stands above rest: the column
}

// Energy-weighted centroid (weights h^2) of the field.
glm::vec2 centroid(Scene& s) {
  std::vector<float> h;
  s.heights(h);
  int n = s.params().grid();
  double w = 0, x = 0, z = 0;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      double e = static_cast<double>(h[static_cast<size_t>(row) * n + col]);
      e *= e;
      w += e;
      x += e * s.worldOf(col);
      z += e * s.worldOf(row);
    }
  return w > 0 ? glm::vec2(x / w, z / w) : glm::vec2(0.0f);
}

TEST(Cannon, ObliqueShotsDisturbanceMovesOnAlongTheAzimuth) {
  for (float azimuth : {-30.0f, 0.0f, 25.0f}) {
    Params p = cannonPreset();
    p.set(ParamId::Azimuth, azimuth);
    p.set(ParamId::Elevation, 20.0);
    p.set(ParamId::Force, 1000.0);
    Scene s(p);
    Impact i = runToImpact(s, s.fire());
    glm::vec3 d = shotDirection(20.0f, azimuth);
    glm::vec2 dir = glm::normalize(glm::vec2(d.x, d.z));
    for (int k = 0; k < 30; ++k) s.step();
    glm::vec2 ahead = centroid(s) - glm::vec2(i.x, i.z);
    float along = glm::dot(ahead, dir), across = std::fabs(dir.x * ahead.y - dir.y * ahead.x);
    std::printf("azimuth %+.0f: centroid %.3f m ahead of impact, %.3f m across\n", azimuth, along,
                across);
    EXPECT_GT(along, 0.2f);  // ahead along the shot by more than two cells
    EXPECT_LT(across, 0.5f * along);
  }
  // NOTE: the shift comes from the oblique carve (the shell dents the water along its path
  // until it is under); a vertical drop at the same place gives none.
  Params p = cannonPreset();
  Scene s(p);
  s.dropSphere({0.0f, 0.0f, 0.25f, 2.0f, 1500.0f});
  runToImpact(s, 0);
  for (int k = 0; k < 30; ++k) s.step();
  EXPECT_LT(glm::length(centroid(s)), 0.02f);
}

// AF's effect on a vertical drop (Figure 5) is measured in test_af.cpp.

TEST(TableOne, ASubmergedSphereChangesNothing) {
  // Run A as is; run B removes the body at the step it is wholly under the water (step 2).
  Params p;
  p.set(ParamId::Grid, 128);
  Scene a(p), b(p);
  SphereDropSpec drop{1.0f, -2.0f, 0.3f, 1.0f, 2000.0f};
  int ia = a.dropSphere(drop), ib = b.dropSphere(drop);
  int removedAt = -1;
  for (int k = 0; k < 200; ++k) {
    const Body* body = b.body(ib);
    if (removedAt < 0 && body && body->position.y + 0.3f < 0.0f) {
      b.removeBody(ib);
      removedAt = b.steps();
    }
    a.step();
    b.step();
  }
  ASSERT_GT(removedAt, 0);
  EXPECT_TRUE(a.history()[static_cast<size_t>(ia)].firstImpact.has_value());
  EXPECT_EQ(fieldHash(a), fieldHash(b)) << "removed at step " << removedAt;
}

TEST(TableOne, FastestShellDentsAlongItsWholeEntry) {
  // 60 m/s, 15 degrees down: 1 m per step, four radii. Without the sweep the sphere would
  // touch the surface at a few isolated points of its path.
  Params p;
  p.set(ParamId::Grid, 256);
  Scene s(p);
  Body shell = makeShell(shotFrom(p), p.size());
  glm::vec3 dir = glm::normalize(glm::vec3(0.0f, -0.2679f, 1.0f));
  shell.velocity = dir * 60.0f;
  shell.position = glm::vec3(0.0f, 0.30f, -4.0f);
  float r = shell.spheres[0].radius;
  int id = s.addBody(shell);
  int steps = 0;
  while (s.body(id) && s.body(id)->position.y + r > 0.0f && steps < 10) {
    s.step();
    ++steps;
  }
  EXPECT_LE(steps, 3);  // a step moves 1 m: the whole entry takes two or three steps
  std::vector<float> h;
  s.heights(h);
  // From where the centre meets the rest level (the sphere half under) to where the sphere
  // is wholly under, every point of the path must be dented well below rest.
  float zHalf = -4.0f + 0.30f / 0.2679f, zUnder = -4.0f + (0.30f + r) / 0.2679f;
  int samples = 0;
  for (float z = zHalf; z <= zUnder; z += 0.05f, ++samples)
    EXPECT_LT(heightAt(h, p, 0.0f, z), -0.25f * r) << "no dent at z = " << z;
  EXPECT_GT(samples, 15);
}

TEST(Fish, RisingRaisesTheWaterFallingDentsIt) {
  Params p;
  applyScenarioPreset(p, Scenario::Fish);
  Scene s(p);
  int id = s.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  std::vector<float> h;
  float risingMax = 0.0f, fallingMin = 0.0f;
  int contacts = 0;
  for (int k = 0; k < 200 && s.body(id); ++k) {
    s.step();
    const Body* b = s.body(id);
    if (!b) break;
    contacts = b->contacts;
    if (!b->touching) continue;
    s.heights(h);
    if (b->velocity.y > 0) risingMax = std::max(risingMax, maxOf(h));
    else fallingMin = std::min(fallingMin, minOf(h));
  }
  std::printf("fish: rising bulge %.3f m, falling dent %.3f m, %d contacts\n", risingMax,
              fallingMin, contacts);
  EXPECT_EQ(contacts, 2);  // up through the surface, then back down: a new fixHeight each time
  EXPECT_GT(risingMax, 0.05f);
  EXPECT_LT(fallingMin, -0.05f);
}

TEST(Cannon, TwoShellsFarApartActIndependently) {
  Params p = cannonPreset();
  ShotSpec left = shotFrom(p), right = shotFrom(p);
  left.azimuthDeg = -35.0f;
  right.azimuthDeg = 35.0f;
  Scene a(p), b(p), both(p);
  a.fire(left);
  b.fire(right);
  both.fire(left);
  both.fire(right);
  for (int k = 0; k < 90; ++k) { a.step(); b.step(); both.step(); }
  ASSERT_TRUE(both.history()[0].firstImpact && both.history()[1].firstImpact);
  std::vector<float> ha, hb, hab;
  a.heights(ha);
  b.heights(hb);
  both.heights(hab);
  // Before their waves meet, each side of the field is what that shell alone made.
  int n = p.grid(), worst = 0;
  float diff = 0.0f;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      size_t i = static_cast<size_t>(row) * n + col;
      diff = std::max(diff, std::fabs(hab[i] - (ha[i] + hb[i])));
      worst += std::fabs(ha[i]) > 1e-6f && std::fabs(hb[i]) > 1e-6f;
    }
  EXPECT_GT(maxAbs(ha), 0.05f);
  EXPECT_GT(maxAbs(hb), 0.05f);
  EXPECT_EQ(worst, 0) << "the two disturbances overlap already";
  EXPECT_LE(diff, 1e-6f * maxAbs(hab));
}

TEST(TableOne, ABodyThatNeverReachesTheWaterChangesNothing) {
  Params p;
  p.set(ParamId::Force, 5000.0);   // far over the square: it lands beyond the far wall
  p.set(ParamId::Elevation, 45.0);
  Scene s(p);
  int id = s.fire();
  for (int k = 0; k < 400; ++k) s.step();
  std::vector<float> h;
  s.heights(h);
  EXPECT_EQ(maxAbs(h), 0.0f);
  EXPECT_FALSE(s.history()[static_cast<size_t>(id)].firstImpact.has_value());
}

}  // namespace

// The body cap (scene.h kMaxBodies, 48): a 49th body retires the oldest, which leaves
// bodies() and is marked gone in history(), as it was; every newer one stays alive there.
TEST(Scene, TheBodyCapRetiresTheOldestAndHistoryKnows) {
  Scene s(test::ParamsBuilder().set(ParamId::Grid, 64).build());
  std::vector<int> ids;
  for (int k = 0; k < 50; ++k) ids.push_back(s.fire());
  ASSERT_EQ(s.bodies().size(), 48u);
  EXPECT_EQ(s.bodies().front().id, ids[2]) << "the two oldest retired";
  ASSERT_EQ(s.history().size(), 50u);
  for (int k = 0; k < 50; ++k) {
    const Body& h = s.history()[static_cast<size_t>(ids[k])];
    EXPECT_EQ(h.id, ids[k]);
    EXPECT_EQ(h.alive, k >= 2) << "body " << k;
  }
  EXPECT_EQ(s.body(ids[0]), nullptr);
  EXPECT_NE(s.body(ids[2]), nullptr);
}
