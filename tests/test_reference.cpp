// An independent reference for the body side and the field passes: closed forms where they
// exist (a ballistic flight, the terminal speed under drag, the buoyant start, the sphere
// cap's shape, one convolution step of a spike), and a small separate implementation of
// capture, imprint (hard edge, no rim) and the convolution step with its sponge, written
// from the formulas of src/core/README.md and sharing no code with src/core. Each test asserts values at
// the points that matter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/bodies.h"
#include "core/scene.h"
#include "core/step_isa.h"
#include "core/water_backend.h"

using namespace sumyeon;

namespace {

constexpr double kG = 9.81, kRhoW = 1000.0, kCd = 0.47, kPi = 3.14159265358979323846;

// ---- The reference ------------------------------------------------------------------------
// Vertex (col, row) at x = -L/2 + col * L/(N-1) (src/core/README.md, Units and coordinates).
struct Grid {
  int n;
  double size;
  double x(int i) const { return -0.5 * size + i * size / (n - 1); }
};

// Equation (1) with the clamped border: temp = sum C(i,j) h(x+i, y+j).
double refTemp(const std::vector<float>& h, int n, int col, int row, bool four) {
  auto at = [&](int c, int r) {
    c = std::clamp(c, 0, n - 1);
    r = std::clamp(r, 0, n - 1);
    return static_cast<double>(h[static_cast<size_t>(r) * n + c]);
  };
  double axis = at(col - 1, row) + at(col + 1, row) + at(col, row - 1) + at(col, row + 1);
  if (four) return 0.5 * axis;
  double diag = at(col - 1, row - 1) + at(col + 1, row - 1) + at(col - 1, row + 1) + at(col + 1, row + 1);
  return 0.25 * (axis + diag);
}

// b along one axis at index i: 1 / (1 + sigma / 2), sigma = 0.5 ((w - d) / w)^2 for d < w.
double refB(int i, int n, int w) {
  w = std::min(w, n / 2);
  int d = std::min(i, n - 1 - i);
  if (d >= w) return 1.0;
  double u = static_cast<double>(w - d) / w;
  return 1.0 / (1.0 + 0.25 * u * u);
}

// Equations (1)-(2) with the sponge (src/core/README.md, Borders): returns h[t+1].
std::vector<float> refStep(const std::vector<float>& cur, const std::vector<float>& prev, int n,
                           bool four, double dp, bool absorb, int sponge) {
  std::vector<float> next(cur.size());
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      double b = absorb ? refB(c, n, sponge) * refB(r, n, sponge) : 1.0;
      size_t i = static_cast<size_t>(r) * n + c;
      next[i] = static_cast<float>(dp * (b * refTemp(cur, n, c, r, four) - (2 * b - 1) * prev[i]));
    }
  return next;
}

struct RefImprint {
  double x, y, z, r, mode, af, travel;
};

// Table 1 step 1: fixHeight <- h[t] within the disc (distance <= radius).
void refCapture(const Grid& g, const std::vector<float>& h, std::vector<float>& fix, double x, double z,
                double radius) {
  for (int r = 0; r < g.n; ++r)
    for (int c = 0; c < g.n; ++c) {
      double dx = g.x(c) - x, dz = g.x(r) - z;
      if (dx * dx + dz * dz <= radius * radius) fix[static_cast<size_t>(r) * g.n + c] = h[static_cast<size_t>(r) * g.n + c];
    }
}

// Steps 3-6 with the hard edge and no rim (src/core/README.md, Table 1 and Equation (3)): for rho < r,
// s = sqrt(r^2 - rho^2); a dent y = cy - s applies where y < fixHeight, a bulge y = cy + s
// where y > fixHeight; the deepest dent wins, else the highest bulge. Then h[t-1]:
//   offset: y - AF (y - fix);  else (S y)/2 - (1 + AF) p with p by the form.
void refImprint(const Grid& g, std::vector<float>& cur, std::vector<float>& prev, const std::vector<float>& fix,
                const std::vector<RefImprint>& ims, AfForm form, bool four) {
  int n = g.n;
  struct Win { bool dent = false, any = false; double y = 0, af = 0, travel = 0; };
  std::vector<Win> win(cur.size());
  for (const RefImprint& m : ims)
    for (int r = 0; r < n; ++r)
      for (int c = 0; c < n; ++c) {
        double dx = g.x(c) - m.x, dz = g.x(r) - m.z, rho2 = dx * dx + dz * dz;
        if (!(rho2 < m.r * m.r)) continue;
        size_t i = static_cast<size_t>(r) * n + c;
        double s = std::sqrt(m.r * m.r - rho2);
        Win& w = win[i];
        if (m.mode < 0) {
          double y = m.y - s;
          if (y < fix[i] && (!w.dent || y < w.y)) w = {true, true, y, m.af, m.travel};
        } else if (!w.dent) {
          double y = m.y + s;
          if (y > fix[i] && (!w.any || y > w.y)) w = {false, true, y, m.af, m.travel};
        }
      }
  std::vector<float> before = cur;
  for (size_t i = 0; i < cur.size(); ++i)
    if (win[i].any) cur[i] = static_cast<float>(win[i].y);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      size_t i = static_cast<size_t>(r) * n + c;
      const Win& w = win[i];
      if (!w.any) continue;
      double y = cur[i];
      if (form == AfForm::Offset) { prev[i] = static_cast<float>(y - w.af * (y - fix[i])); continue; }
      double depth = std::fabs(y - fix[i]);
      double p = form == AfForm::Push ? y - before[i]
               : form == AfForm::Share ? 0.5 * (y - fix[i])
                                       : std::clamp(w.travel, -depth, depth);
      prev[i] = static_cast<float>(0.5 * refTemp(cur, n, c, r, four) - (1 + w.af) * p);
    }
}

double maxDiff(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(static_cast<double>(a[i]) - b[i]));
  return m;
}

std::vector<float> randomField(std::mt19937& rng, int n, double amplitude) {
  std::uniform_real_distribution<double> d(-amplitude, amplitude);
  std::vector<float> v(static_cast<size_t>(n) * n);
  for (float& x : v) x = static_cast<float>(d(rng));
  return v;
}

Params params(std::initializer_list<std::pair<ParamId, const char*>> values) {
  Params p;
  for (auto [id, text] : values) EXPECT_EQ(p.setText(id, text), "");
  EXPECT_EQ(p.checkConsistency(), "");
  return p;
}

// ---- Field passes against the reference ---------------------------------------------------

TEST(Reference, ConvolutionStepOfASpikeIsTheFilter) {
  for (const char* kernel : {"4", "8"}) {
    Params p = params({{ParamId::Grid, "9"}, {ParamId::Size, "8"}, {ParamId::Damping, "0.5"},
                       {ParamId::Kernel, kernel}, {ParamId::Boundary, "reflect"}});
    Scene s(p);
    FieldState st = FieldState::atRest(9);
    st.current[4 * 9 + 4] = 1.0f;
    s.water().writeState(st);
    s.step();
    std::vector<float> h;
    s.heights(h);
    // h[t+1] = Dp * (temp - h[t-1]): 0.5 * C on the neighbours, 0 at the spike itself.
    bool four = kernel[0] == '4';
    EXPECT_FLOAT_EQ(h[4 * 9 + 4], 0.0f) << kernel;
    EXPECT_FLOAT_EQ(h[4 * 9 + 5], four ? 0.25f : 0.125f) << kernel;
    EXPECT_FLOAT_EQ(h[3 * 9 + 4], four ? 0.25f : 0.125f) << kernel;
    EXPECT_FLOAT_EQ(h[3 * 9 + 3], four ? 0.0f : 0.125f) << kernel;
    EXPECT_FLOAT_EQ(h[2 * 9 + 4], 0.0f) << kernel;
    // The old h[t] is now h[t-1].
    EXPECT_FLOAT_EQ(s.water().readState().previous[4 * 9 + 4], 1.0f);
  }
}

// Every vector width the CPU has (the base SSE2 build always), so the reference is met on a
// CPU without AVX2 too; grids 24 and 37 end their rows in a full lane group and in a remainder.
TEST(Reference, SceneStepsMatchTheReferenceForEveryFilterBorderAndSponge) {
  std::mt19937 rng(5);
  const StepIsa chosen = stepIsa();
  for (StepIsa isa : {StepIsa::Base, StepIsa::Avx2, StepIsa::Avx512}) {
    if (!stepIsaSupported(isa)) continue;
    ASSERT_TRUE(setStepIsa(isa));
    for (int n : {24, 37})
    for (const char* kernel : {"4", "8"})
      for (const char* boundary : {"reflect", "absorb"})
        for (const char* sponge : {"2", "5"}) {
          std::string grid = std::to_string(n);
          Params p = params({{ParamId::Grid, grid.c_str()}, {ParamId::Size, "6"}, {ParamId::Damping, "0.97"},
                             {ParamId::Kernel, kernel}, {ParamId::Boundary, boundary}, {ParamId::Sponge, sponge}});
          Scene s(p);
          FieldState st = FieldState::atRest(n);
          st.current = randomField(rng, n, 0.1);
          st.previous = randomField(rng, n, 0.1);
          s.water().writeState(st);
          std::vector<float> cur = st.current, prev = st.previous;
          for (int k = 0; k < 5; ++k) {
            std::vector<float> next = refStep(cur, prev, n, kernel[0] == '4', 0.97,
                                              boundary[0] == 'a', std::atoi(sponge));
            prev = cur;
            cur = next;
            s.step();
          }
          FieldState got = s.water().readState();
          std::string at = std::string(stepIsaName(isa)) + " n " + grid + " " + kernel + " " + boundary + " " + sponge;
          EXPECT_LT(maxDiff(got.current, cur), 1e-6) << at;
          EXPECT_LT(maxDiff(got.previous, prev), 1e-6) << at;
        }
  }
  setStepIsa(chosen);
}

// setParams takes effect on the next step: a new filter, Dp, border or sponge width.
TEST(Reference, SetParamsChangesTheNextStepsFilterAndSponge) {
  std::mt19937 rng(9);
  Params a = params({{ParamId::Grid, "24"}, {ParamId::Size, "6"}, {ParamId::Sponge, "2"}});
  Scene s(a);
  FieldState st = FieldState::atRest(24);
  st.current = randomField(rng, 24, 0.1);
  st.previous = randomField(rng, 24, 0.1);
  s.water().writeState(st);
  s.step();  // the sponge profile of width 2 is in use now
  FieldState mid = s.water().readState();
  for (auto [kernel, sponge, dp] : {std::tuple{"8", "5", "0.9"}, std::tuple{"4", "5", "0.9"},
                                    std::tuple{"4", "3", "1"}}) {
    Params b = params({{ParamId::Grid, "24"}, {ParamId::Size, "6"}, {ParamId::Sponge, sponge},
                       {ParamId::Kernel, kernel}, {ParamId::Damping, dp}});
    s.water().writeState(mid);
    s.setParams(b);
    s.step();
    std::vector<float> want = refStep(mid.current, mid.previous, 24, kernel[0] == '4', std::atof(dp), true,
                                      std::atoi(sponge));
    std::vector<float> got;
    s.heights(got);
    EXPECT_LT(maxDiff(got, want), 1e-6) << "kernel " << kernel << " sponge " << sponge << " dp " << dp;
  }
  EXPECT_EQ(stepOptionsFrom(params({{ParamId::Kernel, "4"}})).kernel, Kernel::Four);
  StepOptions o = stepOptionsFrom(params({{ParamId::Kernel, "8"}, {ParamId::Damping, "0.5"},
                                          {ParamId::Boundary, "reflect"}, {ParamId::Sponge, "7"}}));
  EXPECT_EQ(o.kernel, Kernel::Eight);
  EXPECT_EQ(o.damping, 0.5f);
  EXPECT_EQ(o.boundary, Boundary::Reflect);
  EXPECT_EQ(o.sponge, 7);
}

TEST(Reference, SetParamsRebuildsTheClock) {
  Params a = params({{ParamId::StepsPerFrame, "64"}});
  Scene s(a);
  EXPECT_EQ(s.advanceFrame(0.5), 30);  // dt 1/60
  Params b = params({{ParamId::StepsPerFrame, "64"}, {ParamId::Dt, "0.05"}});
  s.setParams(b);
  EXPECT_EQ(s.advanceFrame(0.5), 10);
  Params c = params({{ParamId::StepsPerFrame, "4"}, {ParamId::Dt, "0.05"}});
  s.setParams(c);
  EXPECT_EQ(s.advanceFrame(0.5), 4);  // the new cap
}

TEST(Reference, CaptureSavesTheCurrentHeightsInsideTheDiscOnly) {
  std::mt19937 rng(2);
  Grid g{32, 8.0};
  CpuWater w(32, 8.0f);
  FieldState st = FieldState::atRest(32);
  st.current = randomField(rng, 32, 0.3);
  st.fixHeight = randomField(rng, 32, 0.3);
  w.writeState(st);
  std::vector<float> want = st.fixHeight;
  refCapture(g, st.current, want, 0.7, -1.1, 1.6);
  refCapture(g, st.current, want, -3.0, 2.0, 0.9);
  w.capture({{0.7f, -1.1f, 1.6f}, {-3.0f, 2.0f, 0.9f}});
  EXPECT_EQ(maxDiff(w.fixHeight(), want), 0.0);
  int inside = 0;
  for (size_t i = 0; i < want.size(); ++i) inside += want[i] == st.current[i];
  EXPECT_GT(inside, 100);  // the discs hold many vertices
}

// The sphere cap: a dent of radius r centred at cy on calm water is cy - sqrt(r^2 - rho^2)
// wherever that is below the rest level, and the water is untouched elsewhere.
TEST(Reference, DentIsTheLowerSphereCap) {
  Grid g{41, 4.0};  // spacing 0.1 m
  CpuWater w(41, 4.0f);
  ImprintOptions o;  // hard edge, no rim
  o.form = AfForm::Offset;
  w.imprint({{0.0f, 0.1f, 0.0f, 0.5f, -1.0f, 0.0f, 0.0f}}, o);
  std::vector<float> h;
  w.readHeights(h);
  for (int c = 15; c <= 25; ++c) {
    double rho = std::fabs(g.x(c));
    double cap = rho < 0.5 ? 0.1 - std::sqrt(0.25 - rho * rho) : 1.0;
    double want = cap < 0.0 ? cap : 0.0;
    EXPECT_NEAR(h[20 * 41 + c], want, 1e-6) << "col " << c;
  }
  EXPECT_NEAR(h[20 * 41 + 20], -0.4, 1e-6);  // the deepest point: cy - r
}

// Rising, the upper part applies: a bulge cy + sqrt(r^2 - rho^2) above the rest level.
TEST(Reference, BulgeIsTheUpperSphereCap) {
  Grid g{41, 4.0};
  CpuWater w(41, 4.0f);
  ImprintOptions o;
  o.form = AfForm::Offset;
  w.imprint({{0.0f, -0.2f, 0.0f, 0.5f, +1.0f, 0.0f, 0.0f}}, o);
  std::vector<float> h;
  w.readHeights(h);
  for (int c = 15; c <= 25; ++c) {
    double rho = std::fabs(g.x(c));
    double cap = rho < 0.5 ? -0.2 + std::sqrt(0.25 - rho * rho) : -1.0;
    EXPECT_NEAR(h[20 * 41 + c], cap > 0.0 ? cap : 0.0, 1e-6) << "col " << c;
  }
  EXPECT_NEAR(h[20 * 41 + 20], 0.3, 1e-6);
}

// Several imprints of both modes on a random field with a random fixHeight, each form of
// equation (3), both filters: the core's hard-edge imprint equals the reference.
TEST(Reference, ImprintMatchesTheReferenceForEveryForm) {
  std::mt19937 rng(4);
  Grid g{33, 4.0};
  for (AfForm form : {AfForm::Offset, AfForm::Push, AfForm::Body, AfForm::Share})
    for (bool four : {false, true}) {
      FieldState st = FieldState::atRest(33);
      st.current = randomField(rng, 33, 0.05);
      st.previous = randomField(rng, 33, 0.05);
      st.fixHeight = randomField(rng, 33, 0.05);
      std::vector<RefImprint> ref = {{0.3, 0.05, -0.2, 0.45, -1, -0.3, -0.08},
                                     {0.6, -0.02, 0.1, 0.4, -1, 0.5, -0.2},
                                     {-1.0, -0.1, 0.9, 0.5, +1, 0.2, 0.06},
                                     {-0.8, -0.3, 1.1, 0.6, +1, -0.6, 0.1},
                                     {0.5, 0.0, 0.0, 0.35, +1, 0.9, 0.01}};  // a bulge where a dent wins
      std::vector<Imprint> ims;
      for (const RefImprint& m : ref)
        ims.push_back({float(m.x), float(m.y), float(m.z), float(m.r), float(m.mode), float(m.af), float(m.travel)});
      // The reference works on the floats the core gets.
      for (size_t k = 0; k < ref.size(); ++k)
        ref[k] = {ims[k].x, ims[k].y, ims[k].z, ims[k].radius, ims[k].mode, ims[k].accelFactor, ims[k].travel};
      CpuWater w(33, 4.0f);
      w.writeState(st);
      ImprintOptions o;
      o.form = form;
      o.kernel = four ? Kernel::Four : Kernel::Eight;
      w.imprint(ims, o);
      std::vector<float> cur = st.current, prev = st.previous;
      refImprint(g, cur, prev, st.fixHeight, ref, form, four);
      FieldState got = w.readState();
      EXPECT_LT(maxDiff(got.current, cur), 1e-6) << int(form) << four;
      EXPECT_LT(maxDiff(got.previous, prev), 1e-6) << int(form) << four;
      EXPECT_GT(maxDiff(cur, st.current), 0.1);  // the imprints did change the field
    }
}

// ---- The body side against closed forms ---------------------------------------------------

// In the air a shell follows the parabola (semi-implicit Euler: within g t dt / 2 in height).
TEST(Reference, ShellFliesTheBallisticParabola) {
  Params p = params({{ParamId::Elevation, "40"}, {ParamId::Azimuth, "20"}, {ParamId::Force, "850"}});
  ShotSpec shot = shotFrom(p);
  Scene s(p);
  int id = s.fire(shot);
  double m = 1500.0 * 4.0 / 3.0 * kPi * 0.25 * 0.25 * 0.25;
  double v0 = 850.0 / m;
  double el = 40 * kPi / 180, az = 20 * kPi / 180;
  glm::dvec3 dir(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  glm::dvec3 start = glm::dvec3(0.0, 1.5, -10.0) + dir;  // pivot (0, 1.5, -L/2), barrel 1 m
  const Body* b = s.body(id);
  EXPECT_NEAR(b->position.x, start.x, 1e-5);
  EXPECT_NEAR(b->position.y, start.y, 1e-5);
  EXPECT_NEAR(b->position.z, start.z, 1e-5);
  EXPECT_NEAR(glm::length(b->velocity), v0, 1e-4);
  for (int k = 1; k <= 30; ++k) {
    s.step();
    double t = k / 60.0;
    b = s.body(id);
    ASSERT_NE(b, nullptr);
    EXPECT_NEAR(b->position.x, start.x + v0 * dir.x * t, 1e-4) << k;
    EXPECT_NEAR(b->position.z, start.z + v0 * dir.z * t, 1e-4) << k;
    EXPECT_NEAR(b->position.y, start.y + v0 * dir.y * t - 0.5 * kG * t * t, kG * t / 60.0) << k;
    EXPECT_NEAR(b->velocity.y, v0 * dir.y - kG * t, 1e-3) << k;
  }
  // The predicted landing: where the parabola's lowest point of the sphere meets y = 0.
  Trajectory tr = predictShot(shot, 20.0f, 1.0 / 60.0);
  ASSERT_TRUE(tr.landing.has_value());
  double vy = v0 * dir.y, land = (vy + std::sqrt(vy * vy + 2 * kG * (start.y - 0.25))) / kG;
  EXPECT_NEAR(tr.landing->x, start.x + v0 * dir.x * land, 0.05);
  EXPECT_NEAR(tr.landing->z, start.z + v0 * dir.z * land, 0.1);
}

// Under water a sphere's speed tends to the terminal speed where drag balances gravity less
// buoyancy: 0.5 rho_w Cd pi r^2 v^2 = (m - rho_w V) g. Started there it stays there.
TEST(Reference, SubmergedSphereKeepsItsTerminalSpeed) {
  for (double density : {1500.0, 7850.0}) {
    double r = 0.2, V = 4.0 / 3.0 * kPi * r * r * r, m = density * V;
    double vt = std::sqrt((m - kRhoW * V) * kG / (0.5 * kRhoW * kCd * kPi * r * r));
    Body b = makeSphereDrop({0.0f, 0.0f, static_cast<float>(r), 0.0f, static_cast<float>(density)});
    b.position = {0.0f, -0.45f, 0.0f};
    b.velocity = {0.0f, static_cast<float>(-vt), 0.0f};
    Params p;
    StepPlan plan;
    advanceBody(b, 1.0 / 600.0, p, 0.1f, 1, plan);
    EXPECT_NEAR(b.velocity.y, -vt, 1e-3 * vt) << density;
    EXPECT_TRUE(plan.imprints.empty());  // wholly under water: Table 1 step 2
    // From rest it starts at (1 - rho_w / rho) g, drag being second order in the speed.
    Body c = makeSphereDrop({0.0f, 0.0f, static_cast<float>(r), 0.0f, static_cast<float>(density)});
    c.position = {0.0f, -0.45f, 0.0f};
    advanceBody(c, 1.0 / 600.0, p, 0.1f, 1, plan);
    EXPECT_NEAR(c.velocity.y, -(1.0 - kRhoW / density) * kG / 600.0, 1e-3 * kG / 600.0) << density;
  }
  // And a shell slowed from a fast entry approaches the same speed from above.
  double r = 0.2, V = 4.0 / 3.0 * kPi * r * r * r, m = 1500.0 * V;
  double vt = std::sqrt((m - kRhoW * V) * kG / (0.5 * kRhoW * kCd * kPi * r * r));
  Body d = makeSphereDrop({0.0f, 0.0f, 0.2f, 0.0f, 1500.0f});
  d.position = {0.0f, -0.3f, 0.0f};
  d.velocity = {0.0f, static_cast<float>(-4 * vt), 0.0f};
  Params p;
  StepPlan plan;
  for (int k = 0; k < 120 && d.alive; ++k) {
    d.position.y = -0.3f;  // held at one depth: only the speed is watched
    advanceBody(d, 1.0 / 60.0, p, 0.1f, 1, plan);
  }
  EXPECT_NEAR(d.velocity.y, -vt, 0.02 * vt);
}

// First contact: the capture disc, AF and the imprint of each sub-step, from src/core/README.md's
// Table 1: disc radius min(e + v_h 2e / max(|v_y|, 0.5), 12e) + 2 cells; the imprint's mode
// by the sign of v_y and its travel v_y dt.
TEST(Reference, FirstContactCapturesTheDiscAndImprintsTheSweep) {
  Params p = params({{ParamId::AccelFactor, "0.4"}});
  Body b = makeSphereDrop({1.0f, -2.0f, 0.25f, 0.3f, 1500.0f});
  b.velocity = {3.0f, -4.0f, 0.0f};
  StepPlan plan;
  double dt = 1.0 / 60.0, spacing = 0.1;
  advanceBody(b, dt, p, static_cast<float>(spacing), 7, plan);
  ASSERT_EQ(plan.captures.size(), 1u);
  double e = 0.25, vh = 3.0, crossing = 2 * e / 4.0;
  double radius = std::min(e + vh * crossing, 12 * e) + 2 * spacing;
  EXPECT_NEAR(plan.captures[0].radius, radius, 0.02);  // the velocity after the first sub-step
  EXPECT_NEAR(plan.captures[0].x, 1.0, 0.06);
  EXPECT_NEAR(plan.captures[0].z, -2.0, 1e-6);
  ASSERT_FALSE(plan.imprints.empty());
  for (const Imprint& m : plan.imprints) {
    EXPECT_EQ(m.mode, -1.0f);
    EXPECT_FLOAT_EQ(m.accelFactor, 0.4f);
    EXPECT_NEAR(m.travel, b.velocity.y * dt, 0.2 * dt);
    EXPECT_FLOAT_EQ(m.radius, 0.25f);
  }
  EXPECT_TRUE(b.touching);
  EXPECT_EQ(b.contacts, 1);
  ASSERT_TRUE(b.firstImpact.has_value());
  EXPECT_EQ(b.firstImpact->step, 7);
  // The next step touches still: no second capture.
  StepPlan next;
  advanceBody(b, dt, p, static_cast<float>(spacing), 8, next);
  EXPECT_TRUE(next.captures.empty());
  EXPECT_EQ(b.contacts, 1);
  // Moving up the imprint is a bulge.
  Body up = makeSphereDrop({0.0f, 0.0f, 0.25f, -0.1f, 1500.0f});
  up.velocity = {0.0f, 2.0f, 0.0f};
  StepPlan rising;
  advanceBody(up, dt, p, static_cast<float>(spacing), 1, rising);
  ASSERT_FALSE(rising.imprints.empty());
  EXPECT_EQ(rising.imprints[0].mode, 1.0f);
  EXPECT_GT(rising.imprints[0].travel, 0.0f);
}

// Physical AF from the momentum m |v| (the speed, not its vertical part).
TEST(Reference, PhysicalAfUsesTheSpeed) {
  Params p = params({{ParamId::AfMode, "physical"}, {ParamId::AfCoeff, "0.1"}, {ParamId::AfRef, "100"}});
  Body b = makeSphereDrop({0.0f, 0.0f, 0.25f, 0.0f, 1500.0f});
  b.velocity = {6.0f, -8.0f, 0.0f};  // |v| = 10
  double m = b.mass;
  EXPECT_NEAR(contactAccelFactor(p, b), 0.1 * std::log(m * 10.0 / 100.0), 1e-5);
  b.velocity = {0.0f, -0.001f, 30.0f};
  EXPECT_NEAR(contactAccelFactor(p, b), std::clamp(0.1 * std::log(m * 30.0 / 100.0), -1.0, 1.0), 1e-5);
  Params big = params({{ParamId::AfMode, "physical"}, {ParamId::AfCoeff, "1"}, {ParamId::AfRef, "1"}});
  EXPECT_FLOAT_EQ(contactAccelFactor(big, b), 1.0f);  // clamped
  Params fixed = params({{ParamId::AccelFactor, "-0.7"}});
  EXPECT_FLOAT_EQ(contactAccelFactor(fixed, b), -0.7f);
}

// At most kMaxImprints act, evenly spread, the first and the last kept, in order.
TEST(Reference, ImprintCapKeepsSixtyFourEvenlyIncludingBothEnds) {
  for (size_t total : {64u, 65u, 100u, 513u}) {
    std::vector<Imprint> ims;
    for (size_t i = 0; i < total; ++i) ims.push_back({static_cast<float>(i), 0, 0, 1, -1, 0, 0});
    limitImprints(ims);
    ASSERT_EQ(ims.size(), 64u) << total;
    EXPECT_EQ(ims.front().x, 0.0f);
    EXPECT_EQ(ims.back().x, static_cast<float>(total - 1)) << total;
    for (size_t i = 1; i < ims.size(); ++i) {
      double gap = ims[i].x - ims[i - 1].x, even = (total - 1) / 63.0;
      EXPECT_GE(gap, std::floor(even)) << total;
      EXPECT_LE(gap, std::ceil(even)) << total;
    }
  }
  std::vector<Imprint> few(10, Imprint{0, 0, 0, 1, -1, 0, 0});
  limitImprints(few);
  EXPECT_EQ(few.size(), 10u);
}

// Scene::step captures before it imprints: fixHeight holds the water the body first met.
TEST(Reference, SceneCapturesTheWaterBeforeTheImprint) {
  // Dp 1 and walls keep a level water level (the filter's weights sum to 2).
  // Vertex 32 of 65 sits at x = z = 0, under the sphere's lowest point.
  Params p = params({{ParamId::Grid, "65"}, {ParamId::Size, "8"}, {ParamId::Softness, "0"},
                     {ParamId::Volume, "free"}, {ParamId::Damping, "1"}, {ParamId::Boundary, "reflect"}});
  Scene s(p);
  FieldState st = FieldState::atRest(65);
  for (float& v : st.current) v = 0.02f;  // the water stands 2 cm high
  for (float& v : st.previous) v = 0.02f;
  s.water().writeState(st);
  s.dropSphere({0.0f, 0.0f, 0.3f, 1.5f, 1500.0f});
  int steps = 0;
  while (s.history()[0].contacts == 0 && steps < 60) { s.step(); ++steps; }
  ASSERT_EQ(s.history()[0].contacts, 1);
  FieldState after = s.water().readState();
  size_t centre = 32 * 65 + 32;
  EXPECT_FLOAT_EQ(after.fixHeight[centre], 0.02f);  // the water before the dent
  EXPECT_LT(after.current[centre], 0.0f);            // which the imprint then made
  EXPECT_EQ(after.fixHeight[0], 0.0f);              // outside the disc: as it was
}

// --drop / addDent: a cosine dent in both time levels, so it starts from rest.
TEST(Reference, DentStartsFromRestInBothTimeLevels) {
  Params p = params({{ParamId::Grid, "41"}, {ParamId::Size, "4"}, {ParamId::Sponge, "4"}});
  Scene s(p);
  s.addDent(0.0f, 0.0f, 0.2f, 1.0f);
  FieldState st = s.water().readState();
  Grid g{41, 4.0};
  for (int c = 20; c <= 32; ++c) {
    double d = std::fabs(g.x(c));
    double want = d < 1.0 ? -0.2 * 0.5 * (1 + std::cos(kPi * d)) : 0.0;
    EXPECT_NEAR(st.current[20 * 41 + c], want, 1e-6) << c;
    EXPECT_NEAR(st.previous[20 * 41 + c], want, 1e-6) << c;
  }
}

// The fish flies the parabola and is gone once it sinks back below its start depth, moving
// down: after 2 v_y / g, v_y = speed sin(angle) (no drag in the air or the water for it).
TEST(Reference, FishIsGoneWhenBackAtItsStartDepth) {
  Params p;
  Scene s(p);
  int id = s.jumpFish({1.0f, -2.0f, 30.0f, 6.0f, 60.0f});
  double vy = 6.0 * std::sin(60 * kPi / 180), flight = 2 * vy / kG;
  int steps = 0;
  while (s.body(id) && steps < 1000) { s.step(); ++steps; }
  EXPECT_NEAR(steps, flight * 60.0, 1.5);
  const Body& gone = s.history()[static_cast<size_t>(id)];
  EXPECT_LT(gone.position.y, -0.7f);
  EXPECT_GT(gone.position.y, -0.7f - vy / 60.0 - 0.01);  // within one step of it
  EXPECT_LT(gone.velocity.y, 0.0f);
}

// The muzzle speed J / m, capped at 60 m/s.
TEST(Reference, LaunchSpeedIsTheImpulseOverTheMassCappedAtSixty) {
  ShotSpec slow{30, 0, 850, 0.25f, 1500};
  double m = 1500.0 * 4.0 / 3.0 * kPi * 0.25 * 0.25 * 0.25;
  EXPECT_NEAR(glm::length(makeShell(slow, 20.0f).velocity), 850.0 / m, 1e-4);
  ShotSpec fast{30, 0, 5000, 0.05f, 1500};  // J / m = 6366 m/s
  EXPECT_NEAR(glm::length(makeShell(fast, 20.0f).velocity), 60.0, 1e-4);
}

// A fast shell's sweep: within a step the imprinted positions are at most a quarter of the
// radius apart, so the swept spheres overlap (src/core/README.md, Table 1 step 7).
TEST(Reference, SweptImprintsAreAtMostAQuarterRadiusApart) {
  for (float speed : {10.0f, 35.0f, 60.0f}) {
    Body b = makeSphereDrop({0.0f, 0.0f, 0.25f, 0.1f, 1500.0f});
    b.velocity = {0.6f * speed, -0.8f * speed, 0.0f};
    Params p;
    StepPlan plan;
    advanceBody(b, 1.0 / 60.0, p, 0.08f, 1, plan);
    ASSERT_GE(plan.imprints.size(), 2u) << speed;
    for (size_t k = 1; k < plan.imprints.size(); ++k) {
      const Imprint &a = plan.imprints[k - 1], &c = plan.imprints[k];
      double d = std::sqrt((a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y) + (a.z - c.z) * (a.z - c.z));
      EXPECT_LE(d, 0.25 * 0.25 + 1e-5) << speed << " imprint " << k;
    }
  }
}

// The soft edge's coverage is smoothstep 3u^2 - 2u^3: at a vertex in the edge band the
// height moves that share of the way to the sphere's surface.
TEST(Reference, SoftEdgeCoverageIsSmoothstep) {
  for (double u : {0.0, 0.25, 0.5, 0.75, 1.0, 1.5})
    EXPECT_NEAR(smoothCoverage(static_cast<float>(u)), u >= 1 ? 1.0 : 3 * u * u - 2 * u * u * u, 1e-6) << u;
  EXPECT_EQ(smoothCoverage(-0.5f), 0.0f);
  // Radius 0.5, spacing 0.1, softness 2 cells: hw = 0.1, the edge spans rho in (0.4, 0.6).
  CpuWater w(41, 4.0f);
  ImprintOptions o;
  o.softness = 2.0f;
  o.form = AfForm::Offset;
  w.imprint({{0.0f, -0.1f, 0.0f, 0.5f, -1.0f, 0.0f, 0.0f}}, o);
  std::vector<float> h;
  w.readHeights(h);
  Grid g{41, 4.0};
  for (int c = 24; c <= 27; ++c) {  // rho = 0.4 .. 0.7
    double rho = g.x(c), u = (0.6 - rho) / 0.2;
    double a = u <= 0 ? 0 : u >= 1 ? 1 : 3 * u * u - 2 * u * u * u;
    double y = -0.1 - std::sqrt(std::max(0.25 - rho * rho, 0.0));
    EXPECT_NEAR(h[20 * 41 + c], rho < 0.6 ? a * y : 0.0, 1e-6) << "rho " << rho;
  }
}

// writeState's contract (water_backend.h): a wrong-sized state is refused, nothing changes.
TEST(Reference, CpuWaterRefusesAWrongSizedState) {
  CpuWater w(16, 2.0f);
  FieldState good = FieldState::atRest(16);
  good.current[5] = 0.5f;
  ASSERT_EQ(w.writeState(good), "");
  FieldState bad = good;
  bad.previous.resize(15 * 15);
  std::string e = w.writeState(bad);
  EXPECT_EQ(e, "writeState: the state's fields do not each hold n * n = 16 * 16 values (h[t] 256, "
               "h[t-1] 225, fixHeight 256); nothing changed");
  EXPECT_EQ(w.readState().current, good.current);
  bad = good;
  bad.n = 1;
  EXPECT_NE(w.writeState(bad), "");
  EXPECT_EQ(w.field().n(), 16);
}

}  // namespace
