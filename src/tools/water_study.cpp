// water-study: measures each form of equation (3) against the paper's claims (src/core/README.md,
// "Equation (3): four forms measured", conditions 1-4) and prints that table. Every number comes from runs of
// the core's Scene: energy once the body stops touching, the Figure 5 t+1 departure, the
// time the impact point takes to come back near rest, the crater depth, the speckle ratio.
// --spheres: the fish's sphere sets fitted to its mesh against the hand-placed one (src/core/README.md,
// "Sphere sets from meshes").
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <ctime>

#include "core/grid_coords.h"
#include "core/scene.h"
#include "core/sphere_fit.h"

using namespace sumyeon;

namespace {

struct Case {
  const char* name;
  Scenario scenario;
  float radius;     // drop: sphere radius; cannon: shell radius
  float elevation;  // cannon
};

struct Result {
  double energy = 0;      // wave energy the step after the body last touched the water
  float crater = 0;       // deepest h at the impact point, in radii (positive)
  float departure = 0;    // |h - fix| at the impact point the step after the body went under
  int recover = -1;       // steps from the first touch until the impact point has settled
  float halfway = -1;     // steps from the deepest point until it is back halfway to rest
  double speckle = 0;     // grid-scale share of the energy at the speckle step
};

// Share of the energy of h minus its 3x3 mean (the measure of grid-scale noise).
double speckleRatio(const std::vector<float>& h, int n) {
  double num = 0, den = 0;
  for (int r = 1; r < n - 1; ++r)
    for (int c = 1; c < n - 1; ++c) {
      double m = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc) m += h[static_cast<size_t>(r + dr) * n + c + dc];
      m /= 9.0;
      double v = h[static_cast<size_t>(r) * n + c];
      num += (v - m) * (v - m);
      den += v * v;
    }
  return den > 0 ? num / den : 0;
}

float at(const std::vector<float>& h, const Params& p, float x, float z) {
  int n = p.grid();
  float sp = gridSpacing(p.size(), n);
  int c = std::min(n - 1, std::max(0, static_cast<int>(std::lround(gridCoord(x, p.size(), sp)))));
  int r = std::min(n - 1, std::max(0, static_cast<int>(std::lround(gridCoord(z, p.size(), sp)))));
  return h[static_cast<size_t>(r) * n + c];
}

Result run(const Case& c, Params p, int speckleStep, int steps, float settle) {
  if (c.scenario == Scenario::Cannon) {
    p.set(ParamId::Radius, c.radius);
    p.set(ParamId::Elevation, c.elevation);
  }
  Scene s(p);
  int id = 0;
  if (c.scenario == Scenario::Cannon) id = s.fire();
  else if (c.scenario == Scenario::Fish) id = s.jumpFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  else id = s.dropSphere({0.0f, 0.0f, c.radius, 2.0f, 1500.0f});
  Result res;
  std::vector<float> h;
  bool wasTouching = false, released = false;
  float ix = 0, iz = 0, deepest = 0, last = 0;
  int deepestStep = -1, touches = 0, firstStep = -1;
  float r = c.scenario == Scenario::Fish ? 0.12f : c.radius;
  for (int k = 0; k < steps; ++k) {
    s.step();
    const Body& b = s.history()[static_cast<size_t>(id)];
    bool touching = b.alive && b.touching;
    if (b.firstImpact && touches == 0) { ix = b.position.x; iz = b.position.z; }
    if (touching && !wasTouching) ++touches;
    s.heights(h);
    if (touching && c.scenario != Scenario::Fish) { ix = b.position.x; iz = b.position.z; }
    if (wasTouching && !touching) {
      // The step after the body's last touch: its energy (the fish: after its dive).
      res.energy = waveEnergy(s.water().readState().current, s.water().readState().previous,
                              p.grid(), p.kernel(), p.filterWeights().data());
      if (!released) res.departure = std::fabs(at(h, p, ix, iz));
      released = true;
    }
    if (touches > 0 && c.scenario != Scenario::Fish) {
      float v = at(h, p, ix, iz);
      if (v < deepest) { deepest = v; deepestStep = k; res.halfway = -1; }
      else if (res.halfway < 0 && v >= 0.5f * deepest)
        res.halfway = static_cast<float>(k - 1 - deepestStep) + (0.5f * deepest - last) / (v - last);
      last = v;
      // The last step the impact point is further than `settle` from rest, counted from the
      // body's first touch: with less energy it settles sooner.
      if (std::fabs(v) > settle) res.recover = k - firstStep;
    }
    if (touches > 0 && firstStep < 0) firstStep = k;
    if (k + 1 == speckleStep) res.speckle = speckleRatio(h, p.grid());
    wasTouching = touching;
  }
  res.crater = -deepest / r;
  return res;
}

bool parseForm(const char* s, Params& p) { return p.setText(ParamId::AfForm, s).empty(); }

// --spheres: the fish's hand-placed set against sets fitted to its mesh (sphere_fit.h): their
// coverage and excess, and the wave each makes in the fish preset: the energy once the fish
// has gone back under (at Dp 1, where it is one number), and the highest |h| over the run
// anywhere and at a probe 1.5 m beyond the re-entry, at the preset's Dp.
struct FishWave {
  double energy = 0;
  float peak = 0, probe = 0;
};

FishWave fishWave(const Params& preset, const std::vector<BoundingSphere>& spheres, float probeZ) {
  FishWave w;
  for (int pass = 0; pass < 2; ++pass) {
    Params p = preset;
    if (pass == 0) p.set(ParamId::Damping, 1.0);
    Scene s(p);
    Body b = makeFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
    b.spheres = spheres;
    int id = s.addBody(b);
    std::vector<float> h;
    bool was = false;
    for (int k = 0; k < 400; ++k) {
      s.step();
      const Body& body = s.history()[static_cast<size_t>(id)];
      bool touching = body.alive && body.touching;
      if (pass == 0 && was && !touching)
        w.energy = waveEnergy(s.water().readState().current, s.water().readState().previous, p.grid(),
                              p.kernel(), p.filterWeights().data());
      was = touching;
      if (pass == 1) {
        s.heights(h);
        for (float v : h) w.peak = std::max(w.peak, std::fabs(v));
        w.probe = std::max(w.probe, std::fabs(at(h, p, 0.0f, probeZ)));
      }
    }
  }
  return w;
}

// Process CPU time: the fits are single-threaded, and the machine may be shared.
double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// The re-entry: where the hand-placed fish first touches the water on its way down (z, m).
float fishEntryZ(const Params& p) {
  Scene s(p);
  Body b = makeFish(fishFrom(p, 0.0f, 0.0f, 0.0f));
  int id = s.addBody(b);
  bool was = true, up = false;
  for (int k = 0; k < 400; ++k) {
    s.step();
    const Body& body = s.history()[static_cast<size_t>(id)];
    if (!body.touching && body.position.y > 0) up = true;
    if (up && body.touching && !was) return body.position.z;
    was = body.touching;
  }
  return 0;
}

// A 5,000-triangle body of revolution (an ellipsoid), a mesh the page might get.
TriMesh ellipsoidMesh() {
  TriMesh m;
  int rings = 51, segs = 50;
  m.positions.push_back({-0.5f, 0, 0});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      double t = 3.14159265358979 * (rings - i) / rings, a = 2 * 3.14159265358979 * j / segs;
      m.positions.push_back({static_cast<float>(0.5 * std::cos(t)), static_cast<float>(0.5 * std::sin(t) * std::cos(a)),
                             static_cast<float>(0.3 * std::sin(t) * std::sin(a))});
    }
  m.positions.push_back({0.5f, 0, 0});
  auto ring = [&](int i, int j) { return static_cast<uint32_t>(1 + (i - 1) * segs + j % segs); };
  uint32_t tip = static_cast<uint32_t>(m.positions.size() - 1);
  for (int j = 0; j < segs; ++j) m.indices.insert(m.indices.end(), {0u, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segs; ++j)
      m.indices.insert(m.indices.end(), {ring(i, j), ring(i + 1, j + 1), ring(i + 1, j), ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
  for (int j = 0; j < segs; ++j) m.indices.insert(m.indices.end(), {tip, ring(rings - 1, j), ring(rings - 1, j + 1)});
  return m;
}

// Fit speed: 16 spheres fitted to the ellipsoid by each method at two resolutions.
void fitSpeed() {
  TriMesh m = ellipsoidMesh();
  for (const char* method : {"bisect", "inscribed"})
    for (int res : {64, 96}) {
      SphereFitOptions o;
      o.count = 16;
      o.method = method;
      o.resolution = res;
      double best = 1e9;
      SphereFit fit;
      for (int k = 0; k < 3; ++k) {
        double t0 = cpuSeconds();
        fit = fitSpheres(m, o);
        best = std::min(best, cpuSeconds() - t0);
      }
      std::printf("fit 16 spheres (%s, resolution %d) of a %zu-triangle ellipsoid: %.0f ms (CPU time, best of 3, measure included); "
                  "coverage %.3f, excess %.3f\n", method, res, m.triangles(), 1000 * best, fit.quality.coverage, fit.quality.excess);
    }
}

int sphereStudy(int grid) {
  Params p;
  p.set(ParamId::Grid, grid);
  applyScenarioPreset(p, Scenario::Fish);
  TriMesh fish = fishTriMesh();
  std::vector<BoundingSphere> hand = makeFish(fishFrom(p, 0, 0, 0)).spheres;
  float entryZ = fishEntryZ(p);
  float probeZ = entryZ + 1.5f;
  std::printf("fish: %zu triangles closed part (of makeFishMesh), volume %.5f m^3; grid %d, size %g m, "
              "probe at (0, %.2f) m, re-entry z %.2f m\n", fish.triangles(), signedVolume(fish), grid, p.size(), probeZ, entryZ);
  std::printf("| set | spheres | coverage | excess | misplaced | fit (CPU ms) | energy after the dive | peak abs h (m) | peak abs h at probe (m) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  auto row = [&](const char* name, const std::vector<BoundingSphere>& set, double ms) {
    std::vector<FitSphere> f;
    for (const BoundingSphere& b : set) f.push_back({b.offset, b.radius});
    SphereSetQuality q = measureSpheres(fish, f, 128);
    FishWave w = fishWave(p, set, probeZ);
    // The share of the mesh's volume the set gets wrong: missed, plus sphere volume outside.
    double misplaced = (1.0 - q.coverage) + q.excess * q.unionVolume / q.meshVolume;
    std::printf("| %s | %zu | %.3f | %.3f | %.3f | %s | %.4g | %.4f | %.4f |\n", name, set.size(), q.coverage, q.excess, misplaced,
                ms < 0 ? "-" : std::to_string(static_cast<int>(std::lround(ms))).c_str(), w.energy, w.peak, w.probe);
  };
  row("hand-placed (bodies.cpp)", hand, -1);
  for (const char* method : {"inscribed", "bisect"})
    for (int n : {3, 8, 16}) {
      SphereFitOptions o;
      o.count = n;
      o.method = method;
      o.resolution = 96;
      double t0 = cpuSeconds();
      SphereFit fit = fitSpheres(fish, o);
      double ms = 1000 * (cpuSeconds() - t0);
      std::vector<BoundingSphere> set;
      for (const FitSphere& s : fit.spheres) set.push_back({s.centre, s.radius});
      row((std::string(method) + (std::string(method) == "inscribed" ? " (default)" : "")).c_str(), set, ms);
    }
  fitSpeed();
  return 0;
}

// water-study's flags.
struct StudyArgs {
  std::vector<std::string> forms = {"offset", "push", "body", "share"};
  float softness = 3.0f;
  int grid = 256;
  std::string volume = "keep";
  bool speckleOnly = false, spheres = false;
};

// The flags into `a`; false (the usage printed) if one is unknown.
bool parseStudyArgs(int argc, char** argv, StudyArgs& a) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--forms") && i + 1 < argc) {
      a.forms.clear();
      std::string all = argv[++i];
      size_t pos = 0;
      while (pos <= all.size()) {
        size_t e = all.find(',', pos);
        if (e == std::string::npos) e = all.size();
        a.forms.push_back(all.substr(pos, e - pos));
        pos = e + 1;
      }
    } else if (!std::strcmp(argv[i], "--softness") && i + 1 < argc) a.softness = std::stof(argv[++i]);
    else if (!std::strcmp(argv[i], "--grid") && i + 1 < argc) a.grid = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--volume") && i + 1 < argc) a.volume = argv[++i];
    else if (!std::strcmp(argv[i], "--speckle")) a.speckleOnly = true;
    else if (!std::strcmp(argv[i], "--spheres")) a.spheres = true;
    else {
      std::fprintf(stderr, "usage: water-study [--forms a,b] [--softness C] [--grid N] [--volume keep|free] [--speckle] [--spheres]\n");
      return false;
    }
  }
  return true;
}

// One case's row of a form's table (or its speckle line with --speckle).
void caseRow(const Case& c, Params p, bool speckleOnly) {
  const float afs[] = {-0.5f, -0.3f, 0.0f, 0.3f, 0.5f};
  bool fish = c.scenario == Scenario::Fish;
  applyScenarioPreset(p, fish ? Scenario::Fish : Scenario::Cannon);
  if (speckleOnly) {
    if (c.scenario == Scenario::Drop) return;
    Result r0 = run(c, p, fish ? 80 : 110, fish ? 81 : 111, 0.0f);
    std::printf("  speckle %s: %.4f\n", c.name, r0.speckle);
    return;
  }
  // Energy at Dp = 1, where (1)-(2) conserve it: "once the body stops touching" is then
  // one number. The settling time runs at the preset's Dp.
  Params pe = p;
  pe.set(ParamId::Damping, 1.0);
  float settle = 0.05f * (fish ? 0.1f : c.radius);
  Result res[5];
  for (int a = 0; a < 5; ++a) {
    pe.set(ParamId::AccelFactor, afs[a]);
    res[a].energy = run(c, pe, 0, 300, settle).energy;
  }
  for (int a = 0; a < 5; ++a) {
    p.set(ParamId::AccelFactor, afs[a]);
    double e = res[a].energy;
    res[a] = run(c, p, 0, 300, settle);
    res[a].energy = e;
  }
  bool rising = true;
  for (int a = 1; a < 5; ++a) rising = rising && res[a].energy > res[a - 1].energy;
  std::printf("| %s | %.3g | %.3g | %.3g | %.3g | %.3g | %s | %.3f / %.3f / %.3f | %d / %d / %d | %.2f / %.2f / %.2f | %.2f |\n", c.name,
              res[0].energy, res[1].energy, res[2].energy, res[3].energy, res[4].energy,
              rising ? "yes" : "NO", res[1].departure, res[2].departure, res[3].departure,
              res[1].recover, res[2].recover, res[3].recover, res[1].halfway, res[2].halfway, res[3].halfway, fish ? 0.0f : res[2].crater);
}

}  // namespace

int main(int argc, char** argv) {
  StudyArgs a;
  if (!parseStudyArgs(argc, argv, a)) return 2;
  if (a.spheres) return sphereStudy(a.grid);
  const Case cases[] = {{"drop r 0.25", Scenario::Drop, 0.25f, 0},
                        {"drop r 0.5", Scenario::Drop, 0.5f, 0},
                        {"cannon 30 deg", Scenario::Cannon, 0.25f, 30},
                        {"cannon 50 deg", Scenario::Cannon, 0.25f, 50},
                        {"fish", Scenario::Fish, 0, 0}};
  for (const std::string& form : a.forms) {
    Params base;
    base.set(ParamId::Grid, a.grid);
    base.set(ParamId::Softness, a.softness);
    if (!parseForm(form.c_str(), base) || !base.setText(ParamId::Volume, a.volume).empty()) {
      std::fprintf(stderr, "water-study: bad form or volume\n");
      return 2;
    }
    std::printf("form %s (softness %.1f, volume %s, grid %d)\n", form.c_str(), a.softness, a.volume.c_str(), a.grid);
    if (!a.speckleOnly)
      std::printf("| case | E(-0.5) | E(-0.3) | E(0) | E(+0.3) | E(+0.5) | rising | t+1 dep. -0.3/0/+0.3 (m) | settled after -0.3/0/+0.3 (steps) | back halfway -0.3/0/+0.3 (steps) | crater at AF 0 (r) |\n");
    for (const Case& c : cases) caseRow(c, base, a.speckleOnly);
  }
  return 0;
}
