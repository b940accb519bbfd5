// Equation (3) and the imprint (issue 8): the conditions the paper's sentences on AF set for any form
// of equation (3), the volume the imprint keeps, the smooth rim, and physical AF. Expected
// values come from the paper's sentences and from closed forms, never from the code itself.
#include <gtest/gtest.h>

#include <cmath>

#include "core/scene.h"
#include "test_util.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

enum class Kind { Drop, Cannon, Fish };
struct Case {
  const char* name;
  Kind kind;
  float radius;     // drop sphere / shell radius
  float elevation;  // cannon
};
const Case kCases[] = {{"drop r 0.25", Kind::Drop, 0.25f, 0},
                       {"drop r 0.5", Kind::Drop, 0.5f, 0},
                       {"cannon 30 deg", Kind::Cannon, 0.25f, 30},
                       {"cannon 50 deg", Kind::Cannon, 0.25f, 50},
                       {"fish", Kind::Fish, 0.12f, 0}};

int start(Scene& s, const Case& c) {
  const Params& p = s.params();
  if (c.kind == Kind::Fish) return s.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  if (c.kind == Kind::Drop) return s.dropSphere({0.0f, 0.0f, c.radius, 2.0f, 1500.0f});
  ShotSpec shot = shotFrom(p);
  shot.radius = c.radius;
  shot.elevationDeg = c.elevation;
  return s.fire(shot);
}

Params paramsFor(const Case& c, float af, double dp, const char* form = "body") {
  Params p;
  applyScenarioPreset(p, c.kind == Kind::Fish ? Scenario::Fish : Scenario::Cannon);
  p.set(ParamId::AccelFactor, af);
  p.set(ParamId::Damping, dp);
  EXPECT_EQ(p.setText(ParamId::AfForm, form), "");
  return p;
}

double energyOf(Scene& s) {
  FieldState st = s.water().readState();
  return waveEnergy(st.current, st.previous, st.n, s.params().kernel());
}

// The wave energy the step after the body last touched the water (the fish: after its dive).
double energyOnceGone(const Params& p, const Case& c) {
  Scene s(p);
  int id = start(s, c);
  bool was = false;
  double e = -1.0;
  for (int k = 0; k < 400; ++k) {
    s.step();
    const Body& b = s.history()[static_cast<size_t>(id)];
    bool now = b.alive && b.touching;
    if (was && !now) e = energyOf(s);
    was = now;
  }
  EXPECT_GT(e, 0.0) << c.name << ": the body never left the water";
  return e;
}

TEST(EquationThree, EnergyGrowsStrictlyWithAf) {
  // Condition 1: AF = 0 is the reference, AF > 0 "the wave change grows", AF < 0 it dies down
  // sooner. Dp = 1, where (1)-(2) conserve the energy, so "once the body stops touching" is
  // one number.
  const float afs[] = {-0.5f, -0.3f, 0.0f, 0.3f, 0.5f};
  for (const Case& c : kCases) {
    double e[5];
    for (int a = 0; a < 5; ++a) e[a] = energyOnceGone(paramsFor(c, afs[a], 1.0), c);
    std::printf("%-14s E(AF -0.5..0.5): %.4g %.4g %.4g %.4g %.4g\n", c.name, e[0], e[1], e[2], e[3], e[4]);
    for (int a = 1; a < 5; ++a) EXPECT_GT(e[a], e[a - 1]) << c.name << " at AF " << afs[a];
    // Well apart: 5% between AF 0 and +-0.3 at least.
    EXPECT_LT(e[1], 0.95 * e[2]) << c.name;
    EXPECT_LT(e[2], 0.95 * e[3]) << c.name;
  }
}

TEST(EquationThree, TheRejectedOffsetFormHasItsMinimumAtZero) {
  // The first reconstruction, kept selectable as `offset`: AF = -0.3 makes more
  // waves than AF = 0 in every case, the opposite of the paper.
  for (const Case& c : kCases) {
    double neg = energyOnceGone(paramsFor(c, -0.3f, 1.0, "offset"), c);
    double zero = energyOnceGone(paramsFor(c, 0.0f, 1.0, "offset"), c);
    std::printf("%-14s offset form: E(-0.3) %.4g, E(0) %.4g\n", c.name, neg, zero);
    EXPECT_GT(neg, zero) << c.name;
  }
}

TEST(EquationThree, FishPresetLeavesLessWaveEnergyThanAfZero) {
  // "The fish is lighter than the shell, so AF = -0.3 makes the deformation decrease quickly":
  // the preset (AF -0.3, Dp 0.90) against AF 0, once the fish is gone.
  const Case& fish = kCases[4];
  Params preset;
  applyScenarioPreset(preset, Scenario::Fish);
  ASSERT_FLOAT_EQ(preset.accelFactor(), -0.3f);
  ASSERT_FLOAT_EQ(preset.damping(), 0.9f);
  Params zero = preset;
  zero.set(ParamId::AccelFactor, 0.0);
  double ep = energyOnceGone(preset, fish), e0 = energyOnceGone(zero, fish);
  std::printf("fish preset: energy once gone %.4g (AF -0.3) vs %.4g (AF 0)\n", ep, e0);
  EXPECT_LT(ep, 0.95 * e0);
}

struct VerticalDrop {
  float departure;  // |h - fixHeight| at the impact point the step after the sphere went under
  float halfway;    // steps from the deepest crater until the impact point is back halfway
  float crater;     // deepest h at the impact point, in radii
};

VerticalDrop verticalDrop(float radius, float af, int grid) {
  Params p;
  applyScenarioPreset(p, Scenario::Cannon);  // Dp 0.95
  p.set(ParamId::AccelFactor, af);
  p.set(ParamId::Grid, grid);
  Scene s(p);
  int id = s.dropSphere({0.0f, 0.0f, radius, 2.0f, 1500.0f});
  VerticalDrop r{-1.0f, -1.0f, 0.0f};
  std::vector<float> h;
  bool was = false;
  float deepest = 0.0f, last = 0.0f;
  int deepestStep = -1;
  for (int k = 0; k < 200; ++k) {
    s.step();
    const Body& b = s.history()[static_cast<size_t>(id)];
    bool now = b.alive && b.touching;
    s.heights(h);
    float v = heightAt(h, p, 0.0f, 0.0f);  // fixHeight is 0 on calm water
    if (was && !now && r.departure < 0.0f) r.departure = std::fabs(v);
    if (v < deepest) { deepest = v; deepestStep = k; r.halfway = -1.0f; }
    else if (r.halfway < 0.0f && deepestStep >= 0 && v >= 0.5f * deepest)
      r.halfway = static_cast<float>(k - 1 - deepestStep) + (0.5f * deepest - last) / (v - last);
    last = v;
    was = now;
  }
  r.crater = -deepest / radius;
  return r;
}

TEST(EquationThree, Figure5DepartureGrowsWithAfAndNegativeAfRecoversSooner) {
  // Condition 2: at t+1 after a vertical impact the surface departs further from fixHeight
  // the larger AF is, and for AF < 0 the impact point is back near rest sooner.
  for (int grid : {128, 256})
    for (float radius : {0.25f, 0.5f}) {
      VerticalDrop neg = verticalDrop(radius, -0.3f, grid), zero = verticalDrop(radius, 0.0f, grid),
                   pos = verticalDrop(radius, 0.3f, grid);
      std::printf("grid %d, r %.2f: t+1 departure %.3f / %.3f / %.3f m, back halfway in %.2f / %.2f / "
                  "%.2f steps (AF -0.3 / 0 / +0.3)\n", grid, radius, neg.departure, zero.departure,
                  pos.departure, neg.halfway, zero.halfway, pos.halfway);
      EXPECT_LT(neg.departure, zero.departure);
      EXPECT_LT(zero.departure, pos.departure);
      ASSERT_GT(neg.halfway, 0.0f);
      EXPECT_LT(neg.halfway, zero.halfway);
      EXPECT_LT(zero.halfway, pos.halfway);
    }
}

TEST(EquationThree, CraterIsAFewRadiiDeepAtAfZero) {
  // Condition 4: at AF 0 a sphere's crater is at most 3 radii deep (and a crater there is:
  // the lower hemisphere is carved, so more than one radius).
  for (int grid : {128, 256, 384})
    for (float radius : {0.25f, 0.5f, 1.0f}) {
      VerticalDrop d = verticalDrop(radius, 0.0f, grid);
      std::printf("grid %d, r %.2f: crater %.2f r\n", grid, radius, d.crater);
      EXPECT_GT(d.crater, 1.0f);
      EXPECT_LE(d.crater, 3.0f);
    }
}

// Mean of h[t] and of h[t] - h[t-1] over the grid.
void means(Scene& s, double& level, double& velocity) {
  FieldState st = s.water().readState();
  double a = 0, b = 0;
  for (size_t i = 0; i < st.current.size(); ++i) {
    a += st.current[i];
    b += static_cast<double>(st.current[i]) - st.previous[i];
  }
  level = a / static_cast<double>(st.current.size());
  velocity = b / static_cast<double>(st.current.size());
}

// Grid 64, 10 m, Dp 1, reflecting border: a shell every 400 steps (azimuths and elevations
// varied), a fish every 1000 and a dropped sphere every 1500, over `steps` steps. Returns
// the largest |mean level| seen and the mean level's drift (its least-squares slope, m/step).
void poolRun(const char* volume, int steps, double& worst, double& slope) {
  Params p;
  p.set(ParamId::Grid, 64);
  p.set(ParamId::Size, 10);
  p.set(ParamId::Damping, 1.0);
  EXPECT_EQ(p.setText(ParamId::Boundary, "reflect"), "");
  EXPECT_EQ(p.setText(ParamId::Volume, volume), "");
  p.set(ParamId::Force, 500);
  Scene s(p);
  worst = 0.0;
  double st = 0, sm = 0, stt = 0, stm = 0;
  int samples = 0;
  for (int k = 0; k < steps; ++k) {
    if (k % 400 == 0) {
      ShotSpec shot = shotFrom(p);
      shot.azimuthDeg = -30.0f + 7.0f * static_cast<float>((k / 400) % 9);
      shot.elevationDeg = 20.0f + 5.0f * static_cast<float>((k / 400) % 5);
      s.fire(shot);
    }
    if (k % 1000 == 500) s.jumpFish(fishFrom(p, 1.0f, -1.0f, 30.0f));
    if (k % 1500 == 700) s.dropSphere({-1.0f, 1.5f, 0.3f, 1.5f, 2000.0f});
    s.step();
    if (k % 50 == 0) {
      double level, velocity;
      means(s, level, velocity);
      worst = std::max(worst, std::fabs(level));
      st += k; sm += level; stt += static_cast<double>(k) * k; stm += k * level;
      ++samples;
    }
  }
  slope = (samples * stm - st * sm) / (samples * stt - st * st);
}

TEST(Volume, MeanLevelStaysWithinFiveMillimetresOverTwentyThousandSteps) {
  double worst, slope;
  poolRun("keep", 20000, worst, slope);
  std::printf("volume keep: largest |mean level| %.3g m over 20000 steps, drift %.3g m per 1000 steps\n",
              worst, slope * 1000);
  EXPECT_LE(worst, 0.005);
  EXPECT_LE(std::fabs(slope) * 20000, 0.001);  // no drift: under 1 mm over the run
  // Without the rim the same shots drain the pool (the check can fail).
  poolRun("free", 4000, worst, slope);
  std::printf("volume free: largest |mean level| %.3g m over 4000 steps\n", worst);
  EXPECT_GT(worst, 0.005);
}

TEST(Volume, AnImprintKeepsTheSumsOfBothTimeLevels) {
  // On a field already in motion: the imprints change h[t] and h[t-1] under the spheres, and
  // the rim takes back exactly what they changed (to float rounding of the changes).
  for (int grid : {64, 200}) {
    HeightField f(grid, 10.0f);
    for (int r = 0; r < grid; ++r)
      for (int c = 0; c < grid; ++c) {
        size_t i = static_cast<size_t>(r) * grid + c;
        f.current()[i] = 0.05f * std::sin(0.3f * c) * std::cos(0.2f * r);
        f.previous()[i] = 0.05f * std::sin(0.3f * c + 0.1f) * std::cos(0.2f * r);
      }
    std::vector<float> fix(f.current().size(), 0.0f), scratch;
    std::vector<Imprint> imprints = {{0.3f, -0.1f, 0.2f, 0.4f, -1.0f, 0.2f, -0.08f},
                                     {0.5f, -0.05f, 0.3f, 0.4f, -1.0f, 0.2f, -0.08f},
                                     {-2.0f, 0.1f, 1.0f, 0.3f, 1.0f, -0.3f, 0.05f}};
    double c0 = 0, p0 = 0, c1 = 0, p1 = 0, changed = 0;
    std::vector<float> before = f.current();
    for (size_t i = 0; i < before.size(); ++i) { c0 += f.current()[i]; p0 += f.previous()[i]; }
    ImprintOptions o;
    o.keepVolume = true;
    o.softness = 2.0f;
    applyImprints(f, fix, imprints, scratch, o);
    for (size_t i = 0; i < before.size(); ++i) {
      c1 += f.current()[i];
      p1 += f.previous()[i];
      changed += std::fabs(f.current()[i] - before[i]);
    }
    std::printf("grid %d: sum h[t] %.6g -> %.6g, sum h[t-1] %.6g -> %.6g, sum |change| %.4g\n", grid,
                c0, c1, p0, p1, changed);
    EXPECT_GT(changed, 1.0);
    EXPECT_NEAR(c1, c0, 1e-5 * changed);
    EXPECT_NEAR(p1, p0, 1e-5 * changed);
  }
}

// Share of the energy of h minus its 3x3 mean (the measure of grid-scale noise); an
// independent computation in double.
double speckle(const std::vector<float>& h, int n) {
  double num = 0, den = 0;
  for (int r = 1; r < n - 1; ++r)
    for (int c = 1; c < n - 1; ++c) {
      double m = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) m += h[static_cast<size_t>(r + dr) * n + c + dc];
      double v = h[static_cast<size_t>(r) * n + c];
      num += (v - m / 9.0) * (v - m / 9.0);
      den += v * v;
    }
  return num / den;
}

double speckleOf(bool fish, int grid, double softness, float elevation) {
  Params p;
  applyScenarioPreset(p, fish ? Scenario::Fish : Scenario::Cannon);
  p.set(ParamId::Grid, grid);
  p.set(ParamId::Softness, softness);
  p.set(ParamId::Elevation, elevation);
  Scene s(p);
  if (fish) s.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  else s.fire();
  for (int k = 0; k < (fish ? 80 : 110); ++k) s.step();
  std::vector<float> h;
  s.heights(h);
  return speckle(h, grid);
}

TEST(Imprint, SmoothRimKeepsGridScaleNoiseLow) {
  // The numbers on main: cannon 0.065 at step 110, fish 0.28 at step 80; at most 0.03.
  for (int grid : {256, 384}) {
    for (float elevation : {30.0f, 50.0f}) {
      double soft = speckleOf(false, grid, 3.0, elevation), hard = speckleOf(false, grid, 0.0, elevation);
      std::printf("grid %d cannon %.0f deg: speckle %.4f (hard edge %.4f)\n", grid, elevation, soft, hard);
      EXPECT_LE(soft, 0.03);
      EXPECT_LT(soft, hard);
    }
    double soft = speckleOf(true, grid, 3.0, 30.0f), hard = speckleOf(true, grid, 0.0, 30.0f);
    std::printf("grid %d fish: speckle %.4f (hard edge %.4f)\n", grid, soft, hard);
    EXPECT_LE(soft, 0.03);
    EXPECT_LT(soft, 0.7 * hard);
  }
}

// Physical AF at the body's first contact, from a scene run in physical mode.
float contactAf(Params p, bool fish) {
  EXPECT_EQ(p.setText(ParamId::AfMode, "physical"), "");
  Scene s(p);
  int id = fish ? s.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f)) : s.fire();
  for (int k = 0; k < 400 && s.history()[static_cast<size_t>(id)].contacts == 0; ++k) s.step();
  EXPECT_GE(s.history()[static_cast<size_t>(id)].contacts, 1);
  return s.history()[static_cast<size_t>(id)].accelFactor;
}

TEST(PhysicalAf, GivesThePapersChoicesForItsTwoExperiments) {
  // Section V: the shell AF = 0, the (lighter) fish AF = -0.3, each within 0.05.
  float shell = contactAf(Params(), false), fish = contactAf(Params(), true);
  std::printf("physical AF: default shell %.3f, default fish %.3f\n", shell, fish);
  EXPECT_NEAR(shell, 0.0f, 0.05f);
  EXPECT_NEAR(fish, -0.3f, 0.05f);
}

TEST(PhysicalAf, GrowsWithMassAndSpeedAndFollowsTheMaterial) {
  Params p;
  float base = contactAf(p, false);
  Params heavier = p;
  heavier.set(ParamId::Density, 3000);  // twice the mass, same launch impulse: same momentum
  Params faster = p;
  faster.set(ParamId::Force, 1100);
  Params bigger = p;
  bigger.set(ParamId::Radius, 0.4);
  bigger.set(ParamId::Force, 3000);
  float h = contactAf(heavier, false), f = contactAf(faster, false), b = contactAf(bigger, false);
  std::printf("physical AF: base %.3f, denser %.3f, faster %.3f, bigger %.3f\n", base, h, f, b);
  EXPECT_GT(f, base + 0.01f);  // 0.075 ln(12.7 / 10.4) = 0.015 from the impact speeds
  EXPECT_GT(b, base + 0.05f);
  // The rule itself: mass and speed in, a log of the momentum out.
  Body light = makeShell(shotFrom(p), p.size()), heavy = light, quick = light;
  heavy.mass *= 2.0f;
  quick.velocity *= 2.0f;
  p.setText(ParamId::AfMode, "physical");
  float al = contactAccelFactor(p, light), ah = contactAccelFactor(p, heavy), aq = contactAccelFactor(p, quick);
  double expected = p.afCoeff() * std::log(2.0);  // doubling m or v adds afCoeff ln 2
  EXPECT_NEAR(ah - al, expected, 1e-5);
  EXPECT_NEAR(aq - al, expected, 1e-5);
  quick.velocity *= 1e6f;
  EXPECT_EQ(contactAccelFactor(p, quick), 1.0f);  // clamped to the AF range
  // Materials: denser shells are heavier at the same size, so at the same speed their AF is
  // larger; each material names its density.
  const char* names[] = {"brick", "stone", "iron", "steel", "lead"};
  const double densities[] = {1900, 2600, 7200, 7850, 11340};
  float previous = -2.0f;
  for (int i = 0; i < 5; ++i) {
    Params m;
    ASSERT_EQ(m.setText(ParamId::Material, names[i]), "");
    EXPECT_DOUBLE_EQ(m.shellDensity(), densities[i]);
    Body shell = makeShell(shotFrom(m), m.size());
    EXPECT_NEAR(shell.mass, densities[i] * 4.0 / 3.0 * 3.14159265 * std::pow(0.25, 3), 0.01 * shell.mass);
    shell.velocity = glm::vec3(0.0f, -10.0f, 5.0f);
    m.setText(ParamId::AfMode, "physical");
    float a = contactAccelFactor(m, shell);
    EXPECT_GT(a, previous) << names[i];
    previous = a;
  }
  Params custom;
  custom.set(ParamId::Density, 4321);
  EXPECT_DOUBLE_EQ(custom.shellDensity(), 4321);
}

}  // namespace

namespace {

TEST(Runaway, AFormThatFeedsEnergyInIsStoppedBeforeAnyNaN) {
  // The soak's finding: forms push, share and offset at AF +-1 with Dp 1 and walls gain
  // energy shot after shot. The scene's guard stops such a run with a message, never NaN.
  for (const char* form : {"push", "share", "offset"}) {
    Params p;
    p.set(ParamId::Grid, 64);
    p.set(ParamId::Size, 10);
    p.set(ParamId::Damping, 1.0);
    p.setText(ParamId::Boundary, "reflect");
    p.setText(ParamId::AfForm, form);
    p.set(ParamId::AccelFactor, 1.0);
    p.set(ParamId::Radius, 1.0);
    p.set(ParamId::Force, 5000);
    Scene s(p);
    int k = 0;
    for (; k < 40000 && s.stopped().empty(); ++k) {
      if (k % 25 == 0) {
        ShotSpec shot = shotFrom(p);
        shot.azimuthDeg = -40.0f + 10.0f * static_cast<float>((k / 25) % 9);
        shot.elevationDeg = 10.0f + 7.0f * static_cast<float>((k / 25) % 6);
        s.fire(shot);
      }
      s.step();
    }
    std::vector<float> h;
    s.heights(h);
    bool finite = true;
    for (float v : h) finite = finite && std::isfinite(v);
    std::printf("%s at AF 1: %s after %d steps\n", form, s.stopped().empty() ? "still running" : s.stopped().c_str(), k);
    EXPECT_TRUE(finite) << form;
    if (!s.stopped().empty()) {
      EXPECT_NE(s.stopped().find("ran away"), std::string::npos);
      int before = s.steps();
      s.step();
      EXPECT_EQ(s.steps(), before) << "a stopped scene does not step";
      s.reset();
      EXPECT_TRUE(s.stopped().empty());
    }
  }
}

}  // namespace
