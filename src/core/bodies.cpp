// Body motion and the Table 1 decisions for each bounding sphere (see bodies.h).
#include "core/bodies.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/det_math.h"
#include "core/float_pressure.h"
#include "core/sphere_fit.h"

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

// The water plane the last samples gave, at a world point.
float waterAt(const Body& b, float x, float z) {
  return b.waterLevel + b.waterSlope.x * (x - b.position.x) + b.waterSlope.y * (z - b.position.z);
}

}  // namespace

float horizontalExtent(const Body& b) {
  glm::mat3 r = b.orientation();
  float e = 0.0f;
  for (const BoundingSphere& s : b.spheres) {
    glm::vec3 a = r * s.offset;
    e = std::max(e, std::sqrt(a.x * a.x + a.z * a.z) + s.radius);
  }
  return e;
}

namespace {

// One semi-implicit Euler sub-step of a floating body: gravity; for each sphere, buoyancy
// rho g V (V: the cap under the local water plane; a sphere's pressure force passes through
// its centre), the pressure-gradient push -rho g V grad(level) (a wave's slope pushes the
// body down it) and quadratic drag on the submerged share against the water's rise rate.
// Forces at sphere centres give the torque; walls keep the body in the pool.
void integrateFloat(Body& b, float h, float size) {
  glm::mat3 rot = b.orientation();
  glm::vec3 force(0.0f, -kGravity * b.mass, 0.0f), torque(0.0f);
  for (const BoundingSphere& s : b.spheres) {
    glm::vec3 arm = rot * s.offset;
    glm::vec3 c = b.position + arm;
    float d = waterAt(b, c.x, c.z) - (c.y - s.radius);
    if (!(d > 0.0f)) continue;
    float v = sphereCapVolume(s.radius, d);
    float share = v / ((4.0f / 3.0f) * kSpherePi * s.radius * s.radius * s.radius);
    float lift = kWaterDensity * kGravity * v;
    // The slope's push fades out with the samples' age (the GPU's come a frame late; a slow
    // frame of many steps would push the body along a wave that has moved on).
    float fresh = std::clamp(1.0f - static_cast<float>(b.sampleAge - kFreshSteps) / kFreshSteps, 0.0f, 1.0f);
    glm::vec3 f(-lift * fresh * b.waterSlope.x, lift, -lift * fresh * b.waterSlope.y);
    glm::vec3 rel = b.velocity + glm::cross(b.spin, arm) - glm::vec3(0.0f, b.waterRate, 0.0f);
    f -= 0.5f * kWaterDensity * kDragCoefficient * kSpherePi * s.radius * s.radius * share *
         glm::length(rel) * rel;
    // Wave-making (radiation) damping of the vertical motion, linear, shared by waterline
    // area: a floater that bobs sends its energy away in rings; the height field carries the
    // rings, but their pull on the body through the ring samples comes a few steps late and
    // would pump a light, wide hull (the boat) instead of damping it.
    float rr = s.radius - std::min(d, 2.0f * s.radius);
    f.y -= b.dampingScale * b.heaveDamping * kSpherePi * (s.radius * s.radius - rr * rr) * rel.y;
    force += f;
    torque += glm::cross(arm, f);
  }
  b.velocity += force * (h / b.mass);
  glm::mat3 inertiaWorld = rot * b.inertia * glm::transpose(rot);
  b.spin += glm::inverse(inertiaWorld) * (torque - glm::cross(b.spin, inertiaWorld * b.spin)) * h;
  b.position += b.velocity * h;
  glm::quat w(0.0f, b.spin.x, b.spin.y, b.spin.z);
  b.attitude = glm::normalize(b.attitude + (0.5f * h) * (w * b.attitude));
  float wall = 0.5f * size - horizontalExtent(b);
  for (int axis : {0, 2}) {
    if (std::fabs(b.position[axis]) > wall && b.position[axis] * b.velocity[axis] > 0.0f)
      b.velocity[axis] *= -0.3f;  // a soft bounce off the pool wall
    b.position[axis] = std::clamp(b.position[axis], -std::max(wall, 0.0f), std::max(wall, 0.0f));
  }
}

// One semi-implicit Euler sub-step of length h.
void integrate(Body& b, float h, float size) {
  glm::vec3 a(0.0f, -kGravity, 0.0f);
  switch (b.motion) {
    case Motion::Float:
      integrateFloat(b, h, size);
      return;
    case Motion::Leap:
      b.velocity += a * h;
      b.position += b.velocity * h;
      {
        // The fish is pitched along its velocity.
        float vh = std::sqrt(b.velocity.x * b.velocity.x + b.velocity.z * b.velocity.z);
        b.pitch = static_cast<float>(det::atan2(b.velocity.y, vh));
      }
      return;
    case Motion::Ballistic:
    case Motion::Drop:
      if (b.position.y < 0.0f) {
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
      return;
  }
}

int substepsFor(const Body& b, double dt) {
  // NOTE: a sub-step moves at most a quarter of the smallest radius, so the swept spheres
  // overlap and a fast shell cannot tunnel through the surface between two steps.
  double travel = glm::length(b.velocity) * dt + kGravity * dt * dt;
  if (b.motion == Motion::Float) travel += glm::length(b.spin) * b.extent() * dt;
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
    // Table 1, step 2: a sphere wholly below the water (or above it) changes nothing. A
    // floater is measured against the water around it (its plane), a flying body against
    // the rest level.
    bool floats = b.motion == Motion::Float;
    if (floats) {
      float level = waterAt(b, c.x, c.z), reach = 0.5f * params.size() + r;
      if (!(std::fabs(c.x) < reach && std::fabs(c.z) < reach && c.y - r < level && c.y + r > level)) continue;
    } else if (!crossesWater(c, r, params.size())) {
      continue;
    }
    if (floats && !touchingNow && params.floatCoupling() == FloatCoupling::Imprint) {
      // A floater stays in the water for good: fixHeight is saved around it every step
      // (the surface it presses down moves with the waves), so its dent holds the water
      // only where it would be inside the hull.
      plan.captures.push_back({b.position.x, b.position.z, horizontalExtent(b) + 2.0f * spacing});
    }
    const bool presses = floats && params.floatCoupling() == FloatCoupling::Pressure;
    if (!b.touching && !touchingNow) {
      // Table 1, steps 1 and 5: first contact saves fixHeight and fixes AF for the contact.
      if (!presses) plan.captures.push_back(captureFor(b, spacing));
      b.accelFactor = contactAccelFactor(params, b);
      ++b.contacts;
      if (!b.firstImpact) b.firstImpact = Impact{b.position.x, b.position.z, step};
    }
    touchingNow = true;
    // With floatCoupling pressure a floater presses through its displacement instead
    // (advanceBody, float_pressure.h): no capture, no imprint.
    if (presses) continue;
    // Down: the lower part; up: the upper part. A floater always presses with its lower part
    // (rising, it lets the water follow; lifting water onto its deck is not modelled).
    float mode = floats || b.velocity.y < 0.0f ? -1.0f : 1.0f;
    float travel = static_cast<float>(b.velocity.y * dt);  // form `body` of equation (3)
    plan.imprints.push_back({c.x, c.y, c.z, r, mode, b.accelFactor, travel});
  }
}

void retireIfDone(Body& b, float size) {
  switch (b.motion) {
    case Motion::Leap:
      if (b.velocity.y < 0.0f && b.position.y < b.spawnY) b.alive = false;
      break;
    case Motion::Ballistic:
    case Motion::Drop:
      if (b.position.y < -std::max(1.0f, 4.0f * b.spheres.front().radius))
        b.alive = false;  // deep enough: Table 1 step 2 holds for good
      break;
    case Motion::Float:
      if (b.position.y < -std::max(1.0f, 4.0f * b.extent())) b.alive = false;  // it sank
      break;
  }
  float far = 2.0f * size;
  if (std::fabs(b.position.x) > far || std::fabs(b.position.z) > far || b.position.y < -50.0f)
    b.alive = false;
}

}  // namespace

glm::mat3 Body::orientation() const {
  if (motion == Motion::Float) return glm::mat3_cast(attitude);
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
  b.motion = Motion::Ballistic;
  b.scale = shot.radius;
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
  b.motion = Motion::Leap;
  // Figure 9: spheres cover only part of the fish (head, middle, rear), not its tail.
  b.spheres = kindDef(BodyKind::Fish).spheres;
  if (f.sphereSet > 0) {
    b.spheres.clear();
    for (const FitSphere& s : fishSphereSet(f.sphereSet)) b.spheres.push_back({s.centre, s.radius});
  }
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
  b.motion = Motion::Drop;
  b.scale = d.radius;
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
          static_cast<float>(p.value(ParamId::FishAngle)), p.fishSphereCount()};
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
      else integrate(b, static_cast<float>(dt / n), size);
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
  float size = static_cast<float>(params.size());
  // A floater that moves less than a quarter radius a step presses the water once, where it
  // ends the step (20 boats must not take the step's whole imprint budget); a fast one, and
  // every other body, is swept through its sub-steps.
  bool sweep = b.motion != Motion::Float || n > 1;
  b.dampingScale = params.floatCoupling() == FloatCoupling::Pressure ? kPressureDamping : 1.0f;
  if (sweep) emitContacts(b, params, spacing, dt, step, plan, touchingNow);
  for (int k = 0; k < n; ++k) {
    integrate(b, h, size);  // Table 1, step 7, swept in sub-steps
    if (sweep || k == n - 1) emitContacts(b, params, spacing, dt, step, plan, touchingNow);
  }
  if (b.motion == Motion::Float) ++b.sampleAge;
  if (b.motion == Motion::Float && params.floatCoupling() == FloatCoupling::Pressure) appendDisplacements(b, plan.displacements);
  b.touching = touchingNow;
  retireIfDone(b, static_cast<float>(params.size()));
}

float restHeight(const std::vector<BoundingSphere>& spheres, float mass) {
  // The buoyancy of the upright body with its centre of mass at y on flat water grows
  // monotonically as y falls: bisect for weight = buoyancy.
  float lo = 0.0f, hi = 0.0f;
  for (const BoundingSphere& s : spheres) {
    lo = std::min(lo, -(s.offset.y + s.radius));
    hi = std::max(hi, s.radius - s.offset.y);
  }
  auto lift = [&](float y) {
    float v = 0.0f;
    for (const BoundingSphere& s : spheres) v += sphereCapVolume(s.radius, -(y + s.offset.y - s.radius));
    return kWaterDensity * v;
  };
  if (lift(lo) < mass) return lo - 0.01f;  // it sinks
  for (int i = 0; i < 60; ++i) {
    float mid = 0.5f * (lo + hi);
    (lift(mid) > mass ? lo : hi) = mid;
  }
  return 0.5f * (lo + hi);
}

Body makeFloater(const FloatSpec& f, const std::vector<BoundingSphere>& spheres, float mass) {
  Body b;
  b.kind = f.kind;
  b.motion = Motion::Float;
  b.spheres = spheres;
  b.mass = mass;
  b.heading = static_cast<float>(det::radians(f.headingDeg));
  // Heading 0 points the body's +x (forward) along +z, as the fish's does.
  b.attitude = glm::angleAxis(b.heading - 0.5f * kSpherePi, glm::vec3(0.0f, 1.0f, 0.0f));
  b.position = {f.x, f.height ? *f.height : restHeight(spheres, mass), f.z};
  b.velocity = f.velocity;
  // Inertia: the mass shared among the spheres by volume, each a solid ball at its offset.
  float total = 0.0f;
  for (const BoundingSphere& s : spheres) total += s.radius * s.radius * s.radius;
  glm::mat3 inertia(0.0f);
  for (const BoundingSphere& s : spheres) {
    float m = mass * s.radius * s.radius * s.radius / total;
    const glm::vec3& o = s.offset;
    inertia += m * (0.4f * s.radius * s.radius + glm::dot(o, o)) * glm::mat3(1.0f) -
               m * glm::outerProduct(o, o);
  }
  b.inertia = inertia;
  // The radiation damping's coefficient per square metre of waterplane: a share
  // kFloatDamping of critical for the upright body's heave at rest,
  // c = 2 zeta sqrt(k m), k = rho g A.
  float area = 0.0f;
  for (const BoundingSphere& s : spheres) {
    float d = std::clamp(-(restHeight(spheres, mass) + s.offset.y - s.radius), 0.0f, 2.0f * s.radius);
    float rr = s.radius - d;
    area += kSpherePi * (s.radius * s.radius - rr * rr);
  }
  if (area > 0.0f)
    b.heaveDamping = 2.0f * kFloatDamping * std::sqrt(kWaterDensity * kGravity * area * mass) / area;
  return b;
}

std::string checkFloat(const FloatSpec& f, const Params& p) {
  if (!kindDef(f.kind).placeable)
    return std::string("kind: '") + kindDef(f.kind).name + "' cannot be placed; valid kinds: " + placeableKindNames();
  if (std::string e = checkRange("x", f.x, worldSpec("x", p.size())); !e.empty()) return e;
  if (std::string e = checkRange("z", f.z, worldSpec("z", p.size())); !e.empty()) return e;
  if (std::string e = checkRange("heading", f.headingDeg, actionSpec(ActionValue::FloatHeading)); !e.empty()) return e;
  if (f.height)
    if (std::string e = checkRange("height", *f.height, actionSpec(ActionValue::FloatHeight)); !e.empty()) return e;
  const char* axis[] = {"vx", "vy", "vz"};
  for (int i = 0; i < 3; ++i)
    if (std::string e = checkRange(axis[i], f.velocity[i], actionSpec(ActionValue::FloatVelocity)); !e.empty()) return e;
  return "";
}

Body makeFloater(const FloatSpec& f) {
  const BodyKindDef& d = kindDef(f.kind);
  return makeFloater(f, d.spheres, d.mass);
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
