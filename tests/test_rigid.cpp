// Floaters as rigid bodies, against answers from outside the code under test: the inertia of a
// sphere set (solid balls, 2/5 m r^2, moved by the parallel-axis theorem), torque-free motion
// (Euler's equations conserve the world-frame angular momentum and the kinetic energy; the
// intermediate axis is unstable: the Dzhanibekov flip), the pool walls (bodies.cpp: a body
// moving outward past size/2 - horizontal reach is clamped there and bounces with -0.3 of its
// speed), and each kind's draft from the closed form of its spheres' caps.
//
// Torque-free motion without a test hook: a floater far above the water. In the air only
// gravity acts on it (integrateFloat: a sphere adds buoyancy, drag and damping only where the
// water plane is above its lowest point; the plane is the rest level 0 until samples come),
// and gravity acts at the centre of mass, so the rotation is free. advanceBody is called
// directly, as Scene does for every body.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/bodies.h"
#include "core/params.h"
#include "test_util.h"

using namespace sumyeon;

namespace {

constexpr double kPi = 3.14159265358979323846;

// An asymmetric body: two balls along x at +-0.6 m and two along y at +-0.3 m, all r 0.1 and
// equal mass. Principal axes are the body axes, I_x < I_y < I_z (y is the intermediate axis):
// per ball of mass m, I_x = 2 m 0.3^2 + 4 (2/5) m r^2, I_y = 2 m 0.6^2 + ..., I_z = 2 m (0.6^2 + 0.3^2) + ...
const std::vector<BoundingSphere> kCross = {
    {{0.6f, 0.0f, 0.0f}, 0.1f}, {{-0.6f, 0.0f, 0.0f}, 0.1f}, {{0.0f, 0.3f, 0.0f}, 0.1f}, {{0.0f, -0.3f, 0.0f}, 0.1f}};
constexpr float kCrossMass = 10.0f;

// Row-major 3x3 in double (glm's mat3 is column-major; m[col][row]).
struct M3 {
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
};

// The closed form, computed without the code's formula: the mass shared by volume (bodies.h:
// "the mass shared among the spheres by volume, each a solid ball at its offset"), the tensor
// about the set's own centroid c (2/5 m r^2 per ball plus each ball's parallel-axis term about
// c), then moved to the body origin (the body's reference point, which bodies.h calls the
// centre of mass) by the parallel-axis theorem for the whole mass M: I_0 = I_c + M (|c|^2 1 - c c^T).
M3 closedFormInertia(const std::vector<BoundingSphere>& spheres, double mass) {
  double total = 0;
  for (const BoundingSphere& s : spheres) total += std::pow(static_cast<double>(s.radius), 3);
  double c[3] = {0, 0, 0};
  for (const BoundingSphere& s : spheres) {
    double m = mass * std::pow(static_cast<double>(s.radius), 3) / total;
    for (int i = 0; i < 3; ++i) c[i] += m * s.offset[i] / mass;
  }
  M3 I;
  auto addPoint = [&](double m, const double d[3]) {  // m (|d|^2 delta_ij - d_i d_j)
    double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) I.a[i][j] += m * ((i == j ? dd : 0.0) - d[i] * d[j]);
  };
  for (const BoundingSphere& s : spheres) {
    double r = s.radius, m = mass * r * r * r / total;
    for (int i = 0; i < 3; ++i) I.a[i][i] += 0.4 * m * r * r;
    double d[3] = {s.offset.x - c[0], s.offset.y - c[1], s.offset.z - c[2]};
    addPoint(m, d);
  }
  addPoint(mass, c);
  return I;
}

glm::dvec3 toD(const glm::vec3& v) { return glm::dvec3(v); }

// World-frame angular momentum L = R I R^T w and kinetic energy w.L / 2, in double.
void momentumAndEnergy(const Body& b, glm::dvec3& L, double& E) {
  glm::dmat3 R(b.orientation()), I(b.inertia);
  glm::dvec3 w = toD(b.spin);
  L = R * I * glm::transpose(R) * w;
  E = 0.5 * glm::dot(w, L);
}

Body airborne(const std::vector<BoundingSphere>& spheres, float mass, const glm::quat& attitude,
              const glm::vec3& bodySpin) {
  FloatSpec f;
  f.kind = BodyKind::Mesh;
  f.height = 1000.0f;  // 6 s of fall is 177 m: it never nears the water
  Body b = makeFloater(f, spheres, mass);
  b.attitude = glm::normalize(attitude);
  b.spin = b.orientation() * bodySpin;  // spin is in the world frame
  return b;
}

void fly(Body& b, const Params& p, double dt, int steps, std::vector<glm::vec3>* bodySpin = nullptr) {
  float spacing = p.size() / static_cast<float>(p.grid() - 1);
  for (int k = 0; k < steps; ++k) {
    StepPlan plan;
    advanceBody(b, dt, p, spacing, k + 1, plan);
    ASSERT_TRUE(plan.imprints.empty() && plan.captures.empty()) << "it touched the water at step " << k;
    if (bodySpin) bodySpin->push_back(glm::transpose(b.orientation()) * b.spin);
  }
}

double capVolume(double r, double d) {
  d = std::clamp(d, 0.0, 2.0 * r);
  return kPi * d * d * (3.0 * r - d) / 3.0;
}

}  // namespace

// b.inertia equals the closed form above for the kinds' sets and the asymmetric cross, at a
// heading (the tensor is in the body frame: turning the body must not change it).
TEST(RigidBody, InertiaOfTheSphereSetIsTheClosedForm) {
  struct Case { const char* name; std::vector<BoundingSphere> spheres; float mass; };
  std::vector<Case> cases = {{"cross", kCross, kCrossMass},
                             {"buoy", kindDef(BodyKind::Buoy).spheres, kindDef(BodyKind::Buoy).mass},
                             {"boat", kindDef(BodyKind::Boat).spheres, kindDef(BodyKind::Boat).mass},
                             {"duck", kindDef(BodyKind::Duck).spheres, kindDef(BodyKind::Duck).mass},
                             // unequal balls off every axis: off-diagonal terms and a centroid away from 0
                             {"skew", {{{0.3f, 0.1f, -0.2f}, 0.2f}, {{-0.1f, 0.25f, 0.15f}, 0.1f}, {{0.05f, -0.2f, 0.3f}, 0.15f}}, 3.0f}};
  for (const Case& c : cases) {
    FloatSpec f;
    f.kind = BodyKind::Mesh;
    f.headingDeg = 37.0f;
    f.height = 2.0f;
    Body b = makeFloater(f, c.spheres, c.mass);
    M3 want = closedFormInertia(c.spheres, c.mass);
    double scale = std::fabs(want.a[0][0]) + std::fabs(want.a[1][1]) + std::fabs(want.a[2][2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(b.inertia[j][i], want.a[i][j], 2e-6 * scale) << c.name << " I[" << i << "][" << j << "]";
  }
  // The cross by hand: m = 2.5 kg a ball, 2/5 m r^2 = 0.01: I = diag(0.49, 1.84, 2.29), principal.
  FloatSpec f;
  f.height = 2.0f;
  Body b = makeFloater(f, kCross, kCrossMass);
  EXPECT_NEAR(b.inertia[0][0], 2 * 2.5 * 0.09 + 0.04, 1e-5);
  EXPECT_NEAR(b.inertia[1][1], 2 * 2.5 * 0.36 + 0.04, 1e-5);
  EXPECT_NEAR(b.inertia[2][2], 2 * 2.5 * 0.45 + 0.04, 1e-5);
}

// Torque-free spin of the asymmetric cross about no principal axis, attitude tilted: over 4 s
// (dt 1/120 s) the world-frame angular momentum and the kinetic energy stay put. The integrator
// is first order (semi-implicit Euler on Euler's equations, then a first-order quaternion step):
// each step errs by O((w h)^2), so after T / h steps the drift is O(w h . w T) relative; with
// |w| = 2 rad/s, h <= 1/120 s, T = 4 s that is ~ 2 * 0.0083 * 8 = 0.13 times a constant of
// order the inertia ratios' spread. Measured: 0.39% (L), 0.40% (E); the bound 2% leaves room and
// is still far below what a wrong frame or a missing gyroscopic term does (tens of percent).
TEST(RigidBody, TorqueFreeSpinKeepsAngularMomentumAndEnergy) {
  Params p;
  glm::quat tilt = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, 1.0f, -0.5f)));
  Body b = airborne(kCross, kCrossMass, tilt, {1.2f, 0.9f, 1.3f});
  glm::dvec3 L0;
  double E0;
  momentumAndEnergy(b, L0, E0);
  double worstL = 0, worstE = 0;
  float spacing = p.size() / static_cast<float>(p.grid() - 1);
  for (int k = 0; k < 480; ++k) {
    StepPlan plan;
    advanceBody(b, 1.0 / 120.0, p, spacing, k + 1, plan);
    ASSERT_TRUE(plan.imprints.empty());
    glm::dvec3 L;
    double E;
    momentumAndEnergy(b, L, E);
    worstL = std::max(worstL, glm::length(L - L0) / glm::length(L0));
    worstE = std::max(worstE, std::fabs(E - E0) / E0);
  }
  std::printf("torque-free 4 s: |dL|/|L| %.5f, |dE|/E %.5f\n", worstL, worstE);
  EXPECT_LT(worstL, 0.02);
  EXPECT_LT(worstE, 0.02);
  // It did turn (a frozen body conserves both trivially): the attitude moved by over a radian.
  EXPECT_LT(std::fabs(glm::dot(glm::normalize(tilt), b.attitude)), std::cos(0.5));
  // And the spin is not fixed in the body: w moves in the body frame (Euler's equations).
  glm::vec3 wb = glm::transpose(b.orientation()) * b.spin;
  EXPECT_GT(glm::length(wb - glm::vec3(1.2f, 0.9f, 1.3f)), 0.1f);
}

// The tennis-racket theorem: spin about the intermediate axis (y) with a 1% wobble flips (the
// body-frame w_y reverses, to near -w) within 6 s; about the smallest (x) and largest (z) axes
// the same wobble stays small. Linearised rate for y: lambda = w sqrt((Iy-Ix)(Iz-Iy)/(Ix Iz))
// = 3 * 0.96 = 2.9 /s with I = (0.49, 1.84, 2.29): from 1% the flip takes ln(100)/lambda ~ 1.6 s.
TEST(RigidBody, IntermediateAxisFlipsTheOthersDoNot) {
  Params p;
  glm::quat tilt = glm::angleAxis(0.4f, glm::normalize(glm::vec3(1.0f, 0.2f, 0.7f)));
  const float w = 3.0f, e = 0.03f;
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 spin(e);
    spin[axis] = w;
    Body b = airborne(kCross, kCrossMass, tilt, spin);
    std::vector<glm::vec3> trace;
    fly(b, p, 1.0 / 120.0, 720, &trace);
    float lo = w, hi = -w;
    for (const glm::vec3& v : trace) { lo = std::min(lo, v[axis]); hi = std::max(hi, v[axis]); }
    std::printf("spin about body axis %d: w_axis in [%.3f, %.3f]\n", axis, lo, hi);
    if (axis == 1) {
      EXPECT_LT(lo, -0.9f * w) << "the intermediate axis flips";
    } else {
      EXPECT_GT(lo, 0.95f * w) << "axis " << axis << " is stable";
    }
  }
}

// A floater thrown at each of the four walls (in the air, so nothing but the walls changes its
// horizontal velocity): every step its horizontal reach stays within the pool, |x| or |z| <=
// size/2 - reach, with the reach of the upright body at heading 0 computed here (body +x is
// world +z): the boat's corner spheres at (+-0.6, +-0.18) in the body's (x, z):
// sqrt(0.6^2 + 0.18^2) + 0.25; the duck's head at body x 0.2, r 0.11: 0.31 (its reach in 3-D,
// with the head 0.26 up, would be 0.438: the wall is horizontal). At the wall it bounces
// (bodies.cpp: "a soft bounce"): the speed along that axis becomes -0.3 of what it was, the
// other axis untouched, and it comes back.
TEST(RigidBody, FloaterStaysInsideThePoolOnEveryWall) {
  Params p;
  float spacing = p.size() / static_cast<float>(p.grid() - 1);
  const double dt = p.dt();
  struct Case { BodyKind kind; double reach; };
  for (Case c : {Case{BodyKind::Boat, std::sqrt(0.6 * 0.6 + 0.18 * 0.18) + 0.25}, Case{BodyKind::Duck, 0.31}})
  for (int axis : {0, 2})
    for (float sign : {1.0f, -1.0f}) {
      const double wall = 0.5 * p.size() - c.reach;
      FloatSpec f;
      f.kind = c.kind;
      f.height = 30.0f;
      (axis == 0 ? f.x : f.z) = sign * static_cast<float>(wall - 0.5);
      (axis == 0 ? f.z : f.x) = 0.3f;
      Body b = makeFloater(f);
      b.velocity[axis] = sign * 4.0f;
      int other = 2 - axis;
      int bounced = -1;
      for (int k = 0; k < 60; ++k) {
        float before = b.velocity[axis];
        StepPlan plan;
        advanceBody(b, dt, p, spacing, k + 1, plan);
        ASSERT_TRUE(plan.imprints.empty());
        EXPECT_LE(std::fabs(b.position[axis]), wall + 1e-4) << "axis " << axis << " sign " << sign << " step " << k;
        EXPECT_FLOAT_EQ(b.position[other], 0.3f);
        EXPECT_FLOAT_EQ(b.velocity[other], 0.0f);
        if (bounced < 0 && b.velocity[axis] != before) {
          bounced = k;
          EXPECT_FLOAT_EQ(b.velocity[axis], -0.3f * before) << "axis " << axis << " sign " << sign;
          // Clamped at the wall in the sub-step that bounced; the rest of the step moves it back
          // at 1.2 m/s: within 1.2 dt of the wall.
          EXPECT_NEAR(b.position[axis], sign * wall, 1.2 * dt + 1e-4) << "clamped at the wall";
        }
      }
      ASSERT_GE(bounced, 0) << "axis " << axis << " sign " << sign << " never reached the wall";
      // 0.5 m at 4 m/s: the wall within 8 steps; then back inward at 1.2 m/s.
      EXPECT_LE(bounced, 8);
      EXPECT_LT(sign * b.position[axis], wall - 0.5 * 1.2 * (59 - bounced) * dt);
    }
}

// On the water, driven at the walls by a push every step (10 m/s^2 outward, far more than the
// drag lets it keep): it never leaves the pool on either axis, either side.
TEST(RigidBody, FloaterDrivenOnTheWaterStaysInside) {
  Params p;
  float spacing = p.size() / static_cast<float>(p.grid() - 1);
  for (BodyKind kind : {BodyKind::Buoy, BodyKind::Duck, BodyKind::Boat})
    for (int axis : {0, 2})
      for (float sign : {1.0f, -1.0f}) {
        FloatSpec f;
        f.kind = kind;
        f.headingDeg = 60.0f;
        (axis == 0 ? f.x : f.z) = sign * (0.5f * p.size() - 2.0f);
        Body b = makeFloater(f);
        for (int k = 0; k < 240; ++k) {
          b.velocity[axis] += sign * 10.0f * static_cast<float>(p.dt());
          StepPlan plan;
          advanceBody(b, p.dt(), p, spacing, k + 1, plan);
          // The reach at the current attitude, from the spheres' world centres.
          double reach = 0;
          for (size_t i = 0; i < b.spheres.size(); ++i) {
            glm::vec3 c = b.sphereCentre(i) - b.position;
            reach = std::max(reach, std::hypot(static_cast<double>(c.x), static_cast<double>(c.z)) + b.spheres[i].radius);
          }
          for (int a : {0, 2})
            ASSERT_LE(std::fabs(b.position[a]) + reach, 0.5 * p.size() + 1e-4)
                << kindDef(kind).name << " axis " << axis << " sign " << sign << " step " << k;
        }
        EXPECT_GT(sign * b.position[axis], 0.5 * p.size() - 2.0) << "it did reach the wall";
      }
}

// Each kind's waterline from its mass: the table's mass is rho times the closed-form cap
// volumes below the documented waterline (body_kinds.cpp: buoy at the ball's centre, 0.06 above
// the centre of mass; boat and duck at the centre of mass), and restHeight / makeFloater put the
// centre of mass there. Hand values: buoy half a 0.3 m ball, 1000 * 2/3 pi 0.3^3 = 56.549 kg,
// draft 0.30 m; boat six caps of r 0.25, depth 0.15: 6 * pi 0.15^2 (0.75 - 0.15) / 3 = 0.084823
// m^3, draft 0.15 m; duck two caps of r 0.17, depth 0.12 (the head, lowest at +0.15, is dry):
// 2 * pi 0.12^2 (0.51 - 0.12) / 3 = 0.011762 m^3, draft 0.12 m.
TEST(RigidBody, EachKindsDraftIsItsCapsClosedForm) {
  struct Case { BodyKind kind; double mass, draft, comY; };
  Case cases[] = {{BodyKind::Buoy, 1000.0 * 2.0 / 3.0 * kPi * 0.027, 0.30, -0.06},
                  {BodyKind::Boat, 1000.0 * 6.0 * kPi * 0.0225 * 0.60 / 3.0, 0.15, 0.0},
                  {BodyKind::Duck, 1000.0 * 2.0 * kPi * 0.0144 * 0.39 / 3.0, 0.12, 0.0}};
  EXPECT_NEAR(cases[0].mass, 56.549, 1e-3);
  EXPECT_NEAR(cases[1].mass, 84.823, 1e-3);
  EXPECT_NEAR(cases[2].mass, 11.762, 1e-3);
  for (const Case& c : cases) {
    const BodyKindDef& d = kindDef(c.kind);
    EXPECT_NEAR(d.mass, c.mass, 1e-4 * c.mass) << d.name;
    float y = restHeight(d.spheres, d.mass);
    EXPECT_NEAR(y, c.comY, 2e-4) << d.name;
    FloatSpec spec;
    spec.kind = c.kind;
    Body b = makeFloater(spec);
    EXPECT_NEAR(b.position.y, c.comY, 2e-4) << d.name;
    double lowest = 1e9;
    for (const BoundingSphere& s : d.spheres) lowest = std::min(lowest, static_cast<double>(s.offset.y - s.radius));
    EXPECT_NEAR(-(y + lowest), c.draft, 2e-4) << d.name << " draft";
  }
  // Another mass, solved here by Newton on the cubic (the boat's six equal caps): 60 kg needs
  // 0.01 m^3 a sphere, pi d^2 (0.75 - d) / 3 = 0.01.
  double target = 0.06 / 6.0, dd = 0.1;
  for (int i = 0; i < 50; ++i) {
    double f = capVolume(0.25, dd) - target, df = kPi * (2.0 * 0.25 * dd - dd * dd);
    dd -= f / df;
  }
  float y = restHeight(kindDef(BodyKind::Boat).spheres, 60.0f);
  EXPECT_NEAR(-(y + 0.1 - 0.25), dd, 2e-4) << "boat at 60 kg: draft " << dd;
}

// The slope's push fades with the samples' age as bodies.h states: full up to kFreshSteps
// (8) steps, linearly less, none at twice that. A buoy at rest on a tilted plane read from
// its ring (heights c cos a: a plane rising along +x, slope c / R for the ring's radius R)
// gains horizontal speed in one step in proportion to that factor, taken here from the
// stated rule, not from bodies.cpp.
TEST(RigidBody, SlopePushFadesWithTheSamplesAge) {
  Params p = test::ParamsBuilder().set(ParamId::Grid, 128).set(ParamId::Size, 12.0).build();
  float spacing = 12.0f / 127.0f;
  auto pushAfter = [&](int age) {
    FloatSpec f;
    f.kind = BodyKind::Buoy;
    Body b = makeFloater(f);
    std::vector<float> h(kRingSamples);
    for (int k = 0; k < kRingSamples; ++k) h[k] = 0.01f * static_cast<float>(std::cos(2.0 * 3.14159265358979 * k / kRingSamples));
    setWaterSamples(b, h.data(), p, 0);
    b.sampleAge = age;  // as if the samples had waited `age` steps (the GPU's fence)
    StepPlan plan;
    advanceBody(b, p.dt(), p, spacing, 1, plan);
    return b.velocity.x;
  };
  float fresh = pushAfter(0);
  EXPECT_LT(fresh, -1e-4f) << "the plane rises along +x: the push is toward -x";
  for (int age : {4, 8, 10, 12, 14, 16, 20, 40}) {
    double stated = std::clamp(1.0 - (age - 8) / 8.0, 0.0, 1.0);
    EXPECT_NEAR(pushAfter(age) / fresh, stated, 0.02) << "age " << age;
  }
}

namespace {

// A sphere's waterline circle under depth d, in double (closed form).
double waterlineArea(double r, double d) {
  d = std::clamp(d, 0.0, 2.0 * r);
  return kPi * (r * r - (r - d) * (r - d));
}
}  // namespace

// The radiation damping (bodies.h): a share kFloatDamping (0.1) of critical for the upright
// heave at rest, c = 2 zeta sqrt(k m) with k = rho g A, spread over the rest waterplane A:
// heaveDamping = c / A. A comes from the closed form of the caps at the rest draft, for the
// three kinds and for single balls floating shallow (A well under the cross-section) and
// deeper than their middle (the waterline narrows again).
TEST(RigidBody, RadiationDampingIsATenthOfCriticalOnTheRestWaterplane) {
  struct Case { const char* name; std::vector<BoundingSphere> spheres; double mass; };
  std::vector<Case> cases = {{"buoy", kindDef(BodyKind::Buoy).spheres, kindDef(BodyKind::Buoy).mass},
                             {"boat", kindDef(BodyKind::Boat).spheres, kindDef(BodyKind::Boat).mass},
                             {"duck", kindDef(BodyKind::Duck).spheres, kindDef(BodyKind::Duck).mass},
                             {"ball 20 kg", {{{0.0f, 0.0f, 0.0f}, 0.3f}}, 20.0},
                             {"ball 90 kg", {{{0.0f, 0.0f, 0.0f}, 0.3f}}, 90.0}};
  for (const Case& c : cases) {
    FloatSpec f;
    Body b = makeFloater(f, c.spheres, static_cast<float>(c.mass));
    double y = test::archimedesY(c.spheres, c.mass), area = 0.0;
    for (const BoundingSphere& s : c.spheres) area += waterlineArea(s.radius, -(y + s.offset.y - s.radius));
    double expected = 2.0 * 0.1 * std::sqrt(1000.0 * 9.81 * area * c.mass) / area;
    EXPECT_NEAR(b.heaveDamping, expected, 2e-3 * expected) << c.name << " (waterplane " << area << " m^2)";
  }
}

// The damping force on a sphere is heaveDamping times its waterline circle now, which
// narrows again once the sphere is deeper than its middle: a 0.3 m ball with its centre
// 0.1 m under the water (depth 0.4 m) has pi (0.3^2 - 0.1^2), not pi 0.3^2. Measured from one
// step of advanceBody: the part of the velocity change odd in v_y is -(h/m) (c v + q v|v|)
// (linear damping c, quadratic drag q); with v and 2v, c = -m (4 O(v) - O(2v)) / (2 v h).
TEST(RigidBody, HeaveDampingFollowsTheWaterlineCircleAtEachDepth) {
  Params p = test::ParamsBuilder().set(ParamId::Grid, 128).set(ParamId::Size, 12.0).build();
  float spacing = 12.0f / 127.0f;
  const float r = 0.3f, mass = 60.0f;
  for (double centre : {0.15, 0.0, -0.1, -0.2}) {
    auto dv = [&](double v) {
      FloatSpec f;
      f.height = static_cast<float>(centre);
      f.velocity = glm::vec3(0.0f, static_cast<float>(v), 0.0f);
      Body b = makeFloater(f, {{{0.0f, 0.0f, 0.0f}, r}}, mass);
      StepPlan plan;
      advanceBody(b, p.dt(), p, spacing, 1, plan);
      return static_cast<double>(b.velocity.y) - v;
    };
    const double v = 0.1, h = p.dt();
    auto odd = [&](double s) { return 0.5 * (dv(s) - dv(-s)); };
    double c = -mass * (4.0 * odd(v) - odd(2.0 * v)) / (2.0 * v * h);
    FloatSpec f;
    Body ref = makeFloater(f, {{{0.0f, 0.0f, 0.0f}, r}}, mass);
    double depth = r - centre;  // below the rest level 0 (no samples yet: flat water)
    double expected = ref.heaveDamping * waterlineArea(r, depth);
    EXPECT_NEAR(c, expected, 0.02 * expected) << "centre " << centre << " m (depth " << depth << " m)";
  }
}

// A floater's dent must meet a fixHeight saved this step everywhere it presses (bodies.cpp:
// the surface it presses down moves with the waves): each imprint's footprint, rho < r + hw
// with hw half the soft edge (sphere_contact.h, softness 3 cells), lies inside a capture disc
// of the same step, for each kind at several headings and after the first contact (whose own
// wider disc would hide a narrow one).
TEST(RigidBody, EveryStepsCaptureCoversTheFloatersFootprint) {
  for (int grid : {96, 192}) {
    Params p = test::ParamsBuilder().set(ParamId::Grid, grid).set(ParamId::Size, 12.0).build();
    float spacing = 12.0f / static_cast<float>(grid - 1);
    double hw = 0.5 * p.softness() * spacing;
    for (BodyKind kind : {BodyKind::Buoy, BodyKind::Boat, BodyKind::Duck})
      for (float heading : {0.0f, 35.0f, 90.0f}) {
        FloatSpec f;
        f.kind = kind;
        f.x = 1.0f;
        f.headingDeg = heading;
        Body b = makeFloater(f);
        StepPlan first, second;
        advanceBody(b, p.dt(), p, spacing, 1, first);
        advanceBody(b, p.dt(), p, spacing, 2, second);
        ASSERT_FALSE(second.imprints.empty()) << kindDef(kind).name;
        for (const Imprint& m : second.imprints) {
          bool covered = false;
          for (const CaptureDisk& d : second.captures)
            covered = covered || std::hypot(m.x - d.x, m.z - d.z) + m.radius + hw <= d.radius + 1e-5;
          EXPECT_TRUE(covered) << kindDef(kind).name << " heading " << heading << " grid " << grid
                               << ": footprint at (" << m.x << ", " << m.z << ") r " << m.radius;
        }
      }
  }
}
