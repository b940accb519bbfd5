// Body motion and the Table 1 decisions for each bounding sphere (see bodies.h).
#include "core/bodies.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/det_math.h"

namespace sumyeon {
namespace {

constexpr float kSpherePi = 3.14159265358979f;

float sphereMass(float radius, float density) {
  return density * (4.0f / 3.0f) * kSpherePi * radius * radius * radius;
}

float minRadius(const Body& b) {
  float r = b.spheres.front().radius;
  for (const BoundingSphere& s : b.spheres) r = std::min(r, s.radius);
  return r;
}

// One semi-implicit Euler sub-step of length h.
void integrate(Body& b, float h) {
  glm::vec3 a(0.0f, -kGravity, 0.0f);
  bool sinks = b.kind != BodyKind::Fish;
  if (sinks && b.position.y < 0.0f) {
    // In the water: buoyancy, and quadratic drag taken implicitly so it never overshoots.
    float r = b.spheres.front().radius;
    float volume = (4.0f / 3.0f) * kSpherePi * r * r * r;
    a.y += kGravity * kWaterDensity * volume / b.mass;
    b.velocity += a * h;
    float k = 0.5f * kWaterDensity * kDragCoefficient * kSpherePi * r * r / b.mass;
    b.velocity /= 1.0f + k * glm::length(b.velocity) * h;
  } else {
    b.velocity += a * h;
  }
  b.position += b.velocity * h;
  if (b.kind == BodyKind::Fish) {
    // The fish is pitched along its velocity.
    float vh = std::sqrt(b.velocity.x * b.velocity.x + b.velocity.z * b.velocity.z);
    b.pitch = static_cast<float>(det::atan2(b.velocity.y, vh));
  }
}

int substepsFor(const Body& b, double dt) {
  // NOTE: a sub-step moves at most a quarter of the smallest radius, so the swept spheres
  // overlap and a fast shell cannot tunnel through the surface between two steps.
  double travel = glm::length(b.velocity) * dt + kGravity * dt * dt;
  double n = std::ceil(travel / (0.25 * minRadius(b)));
  return static_cast<int>(std::clamp(n, 1.0, 512.0));
}

// The sphere cuts the rest level somewhere over the square of water.
bool crossesWater(const glm::vec3& c, float r, float size) {
  float reach = 0.5f * size + r;
  bool over = std::fabs(c.x) < reach && std::fabs(c.z) < reach;
  return over && c.y - r < 0.0f && c.y + r > 0.0f;
}

CaptureDisk captureFor(const Body& b, float spacing) {
  // Table 1, step 1 saves the surface the body will cut through between first contact (B)
  // and full submersion (D): its own extent plus its horizontal travel in that time.
  float e = b.extent();
  float vh = std::sqrt(b.velocity.x * b.velocity.x + b.velocity.z * b.velocity.z);
  float crossing = 2.0f * e / std::max(std::fabs(b.velocity.y), 0.5f);
  float radius = std::min(e + vh * crossing, 12.0f * e) + 2.0f * spacing;
  return {b.position.x, b.position.z, radius};
}

// Emits the Table 1 work of the body at its current position.
void emitContacts(Body& b, const Params& params, float spacing, double dt, int step,
                  StepPlan& plan, bool& touchingNow) {
  for (size_t i = 0; i < b.spheres.size(); ++i) {
    glm::vec3 c = b.sphereCentre(i);
    float r = b.spheres[i].radius;
    // Table 1, step 2: a sphere wholly below the water (or above it) changes nothing.
    if (!crossesWater(c, r, params.size())) continue;
    if (!b.touching && !touchingNow) {
      // Table 1, steps 1 and 5: first contact saves fixHeight and fixes AF for the contact.
      plan.captures.push_back(captureFor(b, spacing));
      b.accelFactor = contactAccelFactor(params, b);
      ++b.contacts;
      if (!b.firstImpact) b.firstImpact = Impact{b.position.x, b.position.z, step};
    }
    touchingNow = true;
    float mode = b.velocity.y < 0.0f ? -1.0f : 1.0f;  // down: lower part; up: upper part
    float travel = static_cast<float>(b.velocity.y * dt);  // form `body` of equation (3)
    plan.imprints.push_back({c.x, c.y, c.z, r, mode, b.accelFactor, travel});
  }
}

void retireIfDone(Body& b, float size) {
  if (b.kind == BodyKind::Fish) {
    if (b.velocity.y < 0.0f && b.position.y < b.spawnY) b.alive = false;
  } else if (b.position.y < -std::max(1.0f, 4.0f * b.spheres.front().radius)) {
    b.alive = false;  // deep enough: Table 1 step 2 holds for good
  }
  float far = 2.0f * size;
  if (std::fabs(b.position.x) > far || std::fabs(b.position.z) > far || b.position.y < -50.0f)
    b.alive = false;
}

}  // namespace

glm::mat3 Body::orientation() const {
  float ch = static_cast<float>(det::cos(heading)), sh = static_cast<float>(det::sin(heading));
  float cp = static_cast<float>(det::cos(pitch)), sp = static_cast<float>(det::sin(pitch));
  glm::vec3 forward(cp * sh, sp, cp * ch);
  glm::vec3 up(-sp * sh, cp, -sp * ch);
  glm::vec3 side = glm::cross(forward, up);
  return glm::mat3(forward, up, side);
}

glm::vec3 Body::sphereCentre(size_t i) const {
  const glm::vec3& o = spheres[i].offset;
  if (o == glm::vec3(0.0f)) return position;
  return position + orientation() * o;
}

float Body::extent() const {
  float e = 0.0f;
  for (const BoundingSphere& s : spheres) e = std::max(e, glm::length(s.offset) + s.radius);
  return e;
}

glm::vec3 cannonPivot(float size) { return {0.0f, kCannonHeight, -0.5f * size}; }

glm::vec3 shotDirection(float elevationDeg, float azimuthDeg) {
  double el = det::radians(elevationDeg), az = det::radians(azimuthDeg);
  double ce = det::cos(el);
  return glm::vec3(static_cast<float>(ce * det::sin(az)), static_cast<float>(det::sin(el)),
                   static_cast<float>(ce * det::cos(az)));
}

Body makeShell(const ShotSpec& shot, float size) {
  Body b;
  b.kind = BodyKind::Shell;
  b.spheres = {{glm::vec3(0.0f), shot.radius}};
  b.mass = sphereMass(shot.radius, shot.density);
  glm::vec3 dir = shotDirection(shot.elevationDeg, shot.azimuthDeg);
  b.position = cannonPivot(size) + dir * kBarrelLength;
  b.velocity = dir * std::min(shot.force / b.mass, kMaxLaunchSpeed);  // impulse: v0 = J / m
  b.heading = static_cast<float>(det::radians(shot.azimuthDeg));
  return b;
}

Body makeFish(const FishSpec& f) {
  Body b;
  b.kind = BodyKind::Fish;
  // Figure 9: spheres cover only part of the fish (head, middle, rear), not its tail.
  b.spheres = {{{0.28f, 0.0f, 0.0f}, 0.10f}, {{0.04f, 0.0f, 0.0f}, 0.12f},
               {{-0.20f, 0.0f, 0.0f}, 0.085f}};
  b.mass = kFishMass;
  b.spawnY = -0.7f;
  b.position = {f.x, b.spawnY, f.z};
  b.heading = static_cast<float>(det::radians(f.headingDeg));
  double a = det::radians(f.angleDeg);
  float horizontal = f.speed * static_cast<float>(det::cos(a));
  b.velocity = {horizontal * static_cast<float>(det::sin(b.heading)),
                f.speed * static_cast<float>(det::sin(a)),
                horizontal * static_cast<float>(det::cos(b.heading))};
  b.pitch = static_cast<float>(a);
  return b;
}

Body makeSphereDrop(const SphereDropSpec& d) {
  Body b;
  b.kind = BodyKind::Sphere;
  b.spheres = {{glm::vec3(0.0f), d.radius}};
  b.mass = sphereMass(d.radius, d.density);
  b.position = {d.x, d.height, d.z};  // H is the centre's height above the rest level
  return b;
}

std::optional<ParamSpec> sphereDropSpec(const std::string& key, const Params& p) {
  if (key == "x" || key == "z") return worldSpec(key == "x" ? "x" : "z", p.size());
  if (key == "radius") return actionSpec(ActionValue::DropRadius);
  if (key == "height") return actionSpec(ActionValue::DropHeight);
  if (key == "density") return paramSpec(ParamId::Density);
  return std::nullopt;
}

std::string checkSphereDrop(const SphereDropSpec& d, const Params& p) {
  for (auto [key, v] : {std::pair<const char*, float>{"x", d.x}, {"z", d.z}, {"radius", d.radius},
                        {"height", d.height}, {"density", d.density}})
    if (std::string e = checkRange(key, v, *sphereDropSpec(key, p)); !e.empty()) return e;
  return "";
}

SphereDropSpec defaultSphereDrop(const Params& p) {
  return {0.0f, 0.0f, static_cast<float>(actionSpec(ActionValue::DropRadius).def),
          static_cast<float>(actionSpec(ActionValue::DropHeight).def),
          static_cast<float>(p.shellDensity())};
}

ShotSpec shotFrom(const Params& p) {
  auto f = [&](ParamId id) { return static_cast<float>(p.value(id)); };
  return {f(ParamId::Elevation), f(ParamId::Azimuth), f(ParamId::Force), f(ParamId::Radius),
          static_cast<float>(p.shellDensity())};
}

FishSpec fishFrom(const Params& p, float x, float z, float headingDeg) {
  return {x, z, headingDeg, static_cast<float>(p.value(ParamId::FishSpeed)),
          static_cast<float>(p.value(ParamId::FishAngle))};
}

Trajectory predictShot(const ShotSpec& shot, float size, double dt) {
  Trajectory t;
  Body b = makeShell(shot, size);
  float r = b.spheres.front().radius;
  t.points.push_back(b.position);
  for (int step = 0; step < 4000 && !t.landing; ++step) {
    int n = substepsFor(b, dt);
    for (int k = 0; k < n && !t.landing; ++k) {
      if (b.position.y - r < 0.0f) t.landing = b.position;
      else integrate(b, static_cast<float>(dt / n));
    }
    if (!t.landing && b.position.y - r < 0.0f) t.landing = b.position;
    t.points.push_back(b.position);
    if (b.position.y < -10.0f) break;
  }
  return t;
}

float contactAccelFactor(const Params& p, const Body& b) {
  if (p.afMode() == AfMode::Fixed) return p.accelFactor();
  // Table 1, step 5: AF grows with "the weight and the speed" of the body, through its
  // momentum at contact, on a log scale so that the paper's two experiments both fit:
  // the 98 kg shell at 10.4 m/s (1030 kg m/s) gets about 0, the 4 kg fish at 5 m/s about -0.3.
  double momentum = static_cast<double>(b.mass) * glm::length(b.velocity);
  if (!(momentum > 0.0)) return -1.0f;
  double af = p.afCoeff() * det::log(momentum / p.afRef());
  return static_cast<float>(std::clamp(af, -1.0, 1.0));
}

void advanceBody(Body& b, double dt, const Params& params, float spacing, int step,
                 StepPlan& plan) {
  if (!b.alive) return;
  bool touchingNow = false;
  int n = substepsFor(b, dt);
  float h = static_cast<float>(dt / n);
  emitContacts(b, params, spacing, dt, step, plan, touchingNow);
  for (int k = 0; k < n; ++k) {
    integrate(b, h);  // Table 1, step 7, swept in sub-steps
    emitContacts(b, params, spacing, dt, step, plan, touchingNow);
  }
  b.touching = touchingNow;
  retireIfDone(b, static_cast<float>(params.size()));
}

void limitImprints(std::vector<Imprint>& imprints) {
  size_t total = imprints.size();
  if (total <= static_cast<size_t>(kMaxImprints)) return;
  std::vector<Imprint> kept;
  kept.reserve(kMaxImprints);
  for (size_t i = 0; i < static_cast<size_t>(kMaxImprints); ++i)
    kept.push_back(imprints[i * (total - 1) / (kMaxImprints - 1)]);
  imprints.swap(kept);
}

}  // namespace sumyeon
