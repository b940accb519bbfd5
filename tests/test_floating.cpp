// Body kinds as data and the floating bodies (issue 10): the kind table, Archimedes' draft,
// the bob period of the waterplane, the push of a wave, and a crowd under fire. Expected
// values come from closed forms computed here (spherical caps, the heave oscillator), not
// from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/scene.h"
#include "core/sphere_fit.h"
#include "test_util.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A sphere's waterline circle under depth d, in double (archimedesY: test_util.h).
double waterline(double r, double d) {
  d = std::clamp(d, 0.0, 2.0 * r);
  return kPi * (r * r - (r - d) * (r - d));
}

// The draft: how deep the body's lowest point is below the waterline.
double lowestOffset(const std::vector<BoundingSphere>& spheres) {
  double low = 1e9;
  for (const BoundingSphere& s : spheres) low = std::min(low, static_cast<double>(s.offset.y - s.radius));
  return low;
}

Params floatParams(int grid, double size) {
  return ParamsBuilder().set(ParamId::Grid, grid).set(ParamId::Size, size).build();
}

struct Track {
  std::vector<double> y, level;
};
Track run(Scene& s, int id, int steps) {
  Track t;
  for (int k = 0; k < steps; ++k) {
    s.step();
    const Body* b = s.body(id);
    if (!b) break;
    t.y.push_back(b->position.y);
    t.level.push_back(b->waterLevel);
  }
  return t;
}

double meanTail(const std::vector<double>& v, size_t n) {
  double sum = 0.0;
  for (size_t i = v.size() - n; i < v.size(); ++i) sum += v[i];
  return sum / static_cast<double>(n);
}

}  // namespace

TEST(BodyKinds, EveryKindHasOneRowWithAUniqueNameAndAShape) {
  std::set<std::string> names;
  for (BodyKind k : {BodyKind::Shell, BodyKind::Fish, BodyKind::Sphere, BodyKind::Buoy, BodyKind::Boat,
                     BodyKind::Duck, BodyKind::Mesh}) {
    const BodyKindDef& d = kindDef(k);
    EXPECT_EQ(d.kind, k) << d.name;
    EXPECT_TRUE(names.insert(d.name).second) << d.name;
    EXPECT_EQ(kindByName(d.name), &d);
    if (k != BodyKind::Mesh) {
      ASSERT_NE(d.parts, nullptr) << d.name;
      EXPECT_FALSE(d.spheres.empty()) << d.name;
      for (const MeshPart& p : d.parts()) EXPECT_FALSE(p.mesh.indices.empty()) << d.name;
    }
  }
  EXPECT_EQ(names.size(), bodyKinds().size());
  EXPECT_EQ(kindByName("submarine"), nullptr);
  EXPECT_EQ(placeableKindNames(), "buoy|boat|duck|mesh");
}

TEST(BodyKinds, TheFishAndShellKeepThePapersSpheres) {
  Body fish = makeFish({0, 0, 0, 5, 60});
  ASSERT_EQ(fish.spheres.size(), 3u);  // Figure 9: head, middle, rear
  EXPECT_FLOAT_EQ(fish.spheres[1].radius, 0.12f);
  EXPECT_EQ(fish.motion, Motion::Leap);
  Params p;
  Body shell = makeShell(shotFrom(p), p.size());
  EXPECT_EQ(shell.motion, Motion::Ballistic);
  EXPECT_FLOAT_EQ(shell.scale, static_cast<float>(p.value(ParamId::Radius)));
}

TEST(BodyKinds, AFloaterIsCheckedNamingTheValue) {
  Params p;
  FloatSpec f;
  EXPECT_EQ(checkFloat(f, p), "");
  f.kind = BodyKind::Fish;
  EXPECT_NE(checkFloat(f, p).find("kind: 'fish' cannot be placed; valid kinds: buoy|boat|duck|mesh"), std::string::npos);
  f = FloatSpec{};
  f.x = 1000.0f;
  EXPECT_EQ(checkFloat(f, p).rfind("x:", 0), 0u) << checkFloat(f, p);
  f = FloatSpec{};
  f.velocity.y = 1e9f;
  EXPECT_EQ(checkFloat(f, p).rfind("vy:", 0), 0u) << checkFloat(f, p);
  f = FloatSpec{};
  f.height = -7.0f;
  EXPECT_EQ(checkFloat(f, p).rfind("height:", 0), 0u) << checkFloat(f, p);
  // No imported object yet: a mesh floater is refused by the scene.
  Scene s(floatParams(32, 10));
  f = FloatSpec{};
  f.kind = BodyKind::Mesh;
  EXPECT_EQ(s.addFloater(f), -1);
}

// Archimedes: dropped 8 cm above its rest, each floater settles with its lowest point as deep
// below the water around it as the closed form says (within 2% of the draft), on two grids.
TEST(Floating, RestsAtTheDraftArchimedesGives) {
  for (BodyKind kind : {BodyKind::Buoy, BodyKind::Boat, BodyKind::Duck})
    for (int grid : {128, 192}) {
      const BodyKindDef& d = kindDef(kind);
      Scene s(floatParams(grid, 12.0));
      FloatSpec f;
      f.kind = kind;
      f.x = 0.7f;
      f.z = -0.4f;
      f.headingDeg = 30.0f;
      f.height = static_cast<float>(archimedesY(d.spheres, d.mass, 0.0) + 0.08);
      int id = s.addFloater(f);
      Track t = run(s, id, 1500);  // 25 s
      ASSERT_EQ(t.y.size(), 1500u) << d.name;
      double draft = -(archimedesY(d.spheres, d.mass, 0.0) + lowestOffset(d.spheres));  // depth of the lowest point
      // Measured over the last 5 s: the lowest point against the level the ring reads.
      double y = meanTail(t.y, 300), level = meanTail(t.level, 300);
      double measured = level - (y + lowestOffset(d.spheres));
      EXPECT_NEAR(measured, draft, 0.02 * draft) << d.name << " grid " << grid;
      const Body* b = s.body(id);
      EXPECT_GT(b->orientation()[1][1], std::cos(0.1)) << d.name << " stays upright";
      if (kind == BodyKind::Buoy) { EXPECT_NEAR(draft, 0.30, 1e-3); }  // half a 0.3 m ball
      std::vector<float> h;
      s.heights(h);
      float far = sampleHeight(h.data(), grid, 12.0f, -5.0f, 5.0f);
      std::printf("%s grid %d: draft %.4f m (Archimedes %.4f); ring level %+.4f m, far water %+.5f m, below far water %.4f m, tilt %.4f\n",
                  d.name, grid, measured, draft, level, far, far - (y + lowestOffset(d.spheres)), std::acos(std::min(1.0f, b->orientation()[1][1])));
    }
}

// The heave period of a floater is the waterplane's: T = 2 pi sqrt(m / (rho g A)), A the
// sum of the spheres' waterline circles at rest (the model's buoyancy is a sum over spheres).
TEST(Floating, BobsWithThePeriodItsWaterplaneGives) {
  for (BodyKind kind : {BodyKind::Buoy, BodyKind::Duck, BodyKind::Boat}) {
    const BodyKindDef& d = kindDef(kind);
    Scene s(floatParams(160, 12.0));
    double rest = archimedesY(d.spheres, d.mass, 0.0);
    double area = 0.0;
    for (const BoundingSphere& b : d.spheres) area += waterline(b.radius, -(rest + b.offset.y - b.radius));
    double expected = 2.0 * kPi * std::sqrt(d.mass / (1000.0 * 9.81 * area));
    FloatSpec f;
    f.kind = kind;
    f.height = static_cast<float>(rest + 0.04);
    int id = s.addFloater(f);
    Track t = run(s, id, 360);
    // The first full cycle (a light hull is damped within two): from the first two peaks and
    // the first two troughs of y.
    std::vector<double> peaks, troughs;
    for (size_t k = 1; k + 1 < t.y.size(); ++k) {
      double at = static_cast<double>(k) * s.params().dt();
      if (t.y[k] > t.y[k - 1] && t.y[k] >= t.y[k + 1] && peaks.size() < 2) peaks.push_back(at);
      if (t.y[k] < t.y[k - 1] && t.y[k] <= t.y[k + 1] && troughs.size() < 2) troughs.push_back(at);
    }
    ASSERT_EQ(peaks.size(), 2u) << d.name;
    ASSERT_EQ(troughs.size(), 2u) << d.name;
    double period = 0.5 * ((peaks[1] - peaks[0]) + (troughs[1] - troughs[0]));
    if (kind == BodyKind::Boat) {
      // Known: the boat's own rings reach its sample ring within a period and stiffen it
      // (src/core/README.md, "Floating bodies"): shorter than the waterplane's, not by half.
      EXPECT_LT(period, expected) << d.name;
      EXPECT_GT(period, 0.6 * expected) << d.name;
    } else {
      EXPECT_NEAR(period, expected, 0.1 * expected) << d.name;
    }
    std::printf("%s: bob period %.3f s, waterplane gives %.3f s\n", d.name, period, expected);
  }
}

// A sphere dropped near a floater sends a wave that pushes it away, on either side, on grids
// that resolve the wave (spacing 7.5 cm or less; src/core/README.md, "Floating bodies": on a coarse grid
// the passing trough can win and pull it in).
TEST(Floating, IsPushedAwayFromAnImpact) {
  struct Case { BodyKind kind; float x, z; };  // the drop is at (0, 0.5)
  for (int grid : {160, 192})
  for (Case c : {Case{BodyKind::Buoy, 2.0f, 0.5f}, Case{BodyKind::Boat, -2.5f, 0.5f}, Case{BodyKind::Duck, 0.0f, 2.0f},
                 Case{BodyKind::Buoy, 0.0f, -1.5f}}) {
    Scene s(floatParams(grid, 12.0));
    auto [away, across] = pushByADrop(s, c.kind, c.x, c.z);
    EXPECT_GT(away, 0.1f) << kindDef(c.kind).name << " at " << c.x << "," << c.z;
    EXPECT_LT(across, 0.5f * away) << kindDef(c.kind).name << " at " << c.x << "," << c.z;
    std::printf("%s at (%.1f, %.1f), grid %d: pushed %.3f m away in 6 s (%.3f m across)\n", kindDef(c.kind).name,
                c.x, c.z, grid, away, across);
    // Without the impact it stays put.
    Scene calm(floatParams(grid, 12.0));
    FloatSpec f;
    f.kind = c.kind;
    f.x = c.x;
    f.z = c.z;
    int still = calm.addFloater(f);
    for (int k = 0; k < 180; ++k) calm.step();
    glm::vec3 before = calm.body(still)->position;  // where the other scene's drop found it
    for (int k = 0; k < 360; ++k) calm.step();
    float drift = glm::length(calm.body(still)->position - before);
    EXPECT_LT(drift, 0.25f * away) << kindDef(c.kind).name;
  }
}

// Twenty floaters under continuous fire: no NaN, no runaway, every floater still afloat.
TEST(Floating, TwentyFloatersUnderFireStayFinite) {
  Params p = ParamsBuilder().set(ParamId::Grid, 128).set(ParamId::Size, 20.0).build();
  Scene s(p);
  BodyKind kinds[] = {BodyKind::Buoy, BodyKind::Boat, BodyKind::Duck};
  for (int i = 0; i < 20; ++i) {
    FloatSpec f;
    f.kind = kinds[i % 3];
    f.x = -7.0f + 3.5f * static_cast<float>(i % 5);
    f.z = -6.0f + 4.0f * static_cast<float>(i / 5);
    f.headingDeg = static_cast<float>((37 * i) % 360);
    ASSERT_EQ(checkFloat(f, p), "");
    s.addFloater(f);
  }
  std::vector<float> h;
  for (int k = 0; k < 2400; ++k) {
    if (k % 20 == 0) {
      ShotSpec shot = shotFrom(p);
      shot.azimuthDeg = -30.0f + static_cast<float>((k / 20) % 7) * 10.0f;
      shot.elevationDeg = 20.0f + static_cast<float>((k / 20) % 5) * 8.0f;
      s.fire(shot);
    }
    s.step();
  }
  EXPECT_EQ(s.stopped(), "");
  s.heights(h);
  for (float v : h) ASSERT_TRUE(std::isfinite(v));
  EXPECT_LT(maxAbs(h), 5.0f);
  int floaters = 0;
  for (const Body& b : s.bodies()) {
    if (b.motion != Motion::Float) continue;
    ++floaters;
    EXPECT_TRUE(std::isfinite(b.position.x) && std::isfinite(b.position.y) && std::isfinite(b.spin.x));
    EXPECT_LT(std::fabs(b.position.y), 1.0f);
  }
  EXPECT_EQ(floaters, 20);
}

// The page's choice of the fish's sphere set (Figure 9's view shows whichever is chosen): the
// paper's three by default, else the set fitted to the fish's mesh, inside its body (excess 0
// measured against the mesh, independently of the fit's own bookkeeping), and it still makes
// a wave.
TEST(BodyKinds, TheFishTakesTheChosenSphereSet) {
  Params p;
  EXPECT_EQ(makeFish(fishFrom(p, 0, 0, 0)).spheres.size(), 3u);
  for (auto [choice, n] : {std::pair<const char*, size_t>{"fit3", 3}, {"fit8", 8}, {"fit16", 16}}) {
    ASSERT_EQ(p.setText(ParamId::FishSpheres, choice), "");
    Body fish = makeFish(fishFrom(p, 0, 0, 0));
    ASSERT_EQ(fish.spheres.size(), n) << choice;
    std::vector<FitSphere> set;
    for (const BoundingSphere& s : fish.spheres) set.push_back({s.offset, s.radius});
    SphereSetQuality q = measureSpheres(fishTriMesh(), set, 96);
    EXPECT_LT(q.excess, 0.02) << choice;
    EXPECT_GT(q.coverage, 0.25) << choice;
    Scene s(ParamsBuilder().set(ParamId::Grid, 128).build());
    s.addBody(fish);
    std::vector<float> h;
    float peak = 0.0f;
    for (int k = 0; k < 120; ++k) { s.step(); s.heights(h); peak = std::max(peak, maxAbs(h)); }
    EXPECT_GT(peak, 0.02f) << choice;
  }
  EXPECT_NE(p.setText(ParamId::FishSpheres, "fit5"), "");
}
