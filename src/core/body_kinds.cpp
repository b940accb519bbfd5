// The table of body kinds (see body_kinds.h).
#include "core/body_kinds.h"

#include <algorithm>
#include <cmath>

#include "core/bodies.h"

namespace sumyeon {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kRho = kWaterDensity;

// The mass that floats a kind upright on flat water with its body-frame plane y = level at
// the waterline, by the model's own buoyancy (each sphere's cap, bodies.cpp). The tests
// check the resulting draft against Archimedes computed independently.
float massFloatingAt(const std::vector<BoundingSphere>& spheres, float level) {
  float v = 0.0f;
  for (const BoundingSphere& s : spheres) v += sphereCapVolume(s.radius, level - (s.offset.y - s.radius));
  return kRho * v;
}

const glm::vec3 kIron(0.16f, 0.17f, 0.19f), kFishBack(0.16f, 0.26f, 0.34f),
    kDropRed(0.75f, 0.22f, 0.12f);

std::vector<MeshPart> sphereParts(glm::vec3 color, float shine) {
  return {{makeSphereMesh(14, 24), color, Surface::Plain, shine}};
}
std::vector<MeshPart> shellParts() { return sphereParts(kIron, 0.7f); }
std::vector<MeshPart> dropParts() { return sphereParts(kDropRed, 0.7f); }
std::vector<MeshPart> fishParts() { return {{makeFishMesh(), kFishBack, Surface::Scales, 0.5f}}; }

// The buoy: a red ball (its one bounding sphere, centre 6 cm above the centre of mass: a
// ballasted buoy rights itself) with a mast and a lamp, which stay above the water.
const std::vector<BoundingSphere> kBuoySpheres = {{{0.0f, 0.06f, 0.0f}, 0.3f}};
std::vector<MeshPart> buoyParts() {
  return {{makeEllipsoidMesh({0.0f, 0.06f, 0.0f}, glm::vec3(0.3f), 12, 20), {0.78f, 0.12f, 0.08f}, Surface::Plain, 0.5f},
          {makeCylinderMesh({0.0f, 0.3f, 0.0f}, 0.025f, 0.55f, 10), {0.85f, 0.85f, 0.82f}, Surface::Plain, 0.3f},
          {makeEllipsoidMesh({0.0f, 0.9f, 0.0f}, glm::vec3(0.06f), 6, 10), {1.0f, 0.82f, 0.25f}, Surface::Plain, 0.9f}};
}

// The boat: a 2 m hull over six spheres, two rows of three (the rows give it a waterplane
// wide enough to resist rolling); a cabin above.
const std::vector<BoundingSphere> kBoatSpheres = {
    {{-0.6f, 0.1f, -0.18f}, 0.25f}, {{0.0f, 0.1f, -0.18f}, 0.25f}, {{0.6f, 0.1f, -0.18f}, 0.25f},
    {{-0.6f, 0.1f, 0.18f}, 0.25f},  {{0.0f, 0.1f, 0.18f}, 0.25f},  {{0.6f, 0.1f, 0.18f}, 0.25f}};
std::vector<MeshPart> boatParts() {
  return {{makeEllipsoidMesh({0.0f, 0.1f, 0.0f}, {0.95f, 0.26f, 0.43f}, 10, 24), {0.92f, 0.92f, 0.88f}, Surface::Plain, 0.5f},
          {makeBoxMesh({0.0f, 0.32f, 0.0f}, {0.8f, 0.03f, 0.34f}), {0.55f, 0.38f, 0.22f}, Surface::Plain, 0.1f},
          {makeBoxMesh({-0.2f, 0.5f, 0.0f}, {0.3f, 0.16f, 0.26f}), {0.2f, 0.35f, 0.62f}, Surface::Plain, 0.4f}};
}

// The duck: a body of two spheres and a head that rides above the water.
const std::vector<BoundingSphere> kDuckSpheres = {
    {{-0.08f, 0.05f, 0.0f}, 0.17f}, {{0.09f, 0.05f, 0.0f}, 0.17f}, {{0.2f, 0.26f, 0.0f}, 0.11f}};
std::vector<MeshPart> duckParts() {
  glm::vec3 yellow(0.98f, 0.8f, 0.12f);
  return {{makeEllipsoidMesh({0.0f, 0.06f, 0.0f}, {0.28f, 0.16f, 0.19f}, 10, 20), yellow, Surface::Plain, 0.5f},
          {makeEllipsoidMesh({-0.24f, 0.14f, 0.0f}, {0.08f, 0.06f, 0.1f}, 6, 12), yellow, Surface::Plain, 0.5f},
          {makeEllipsoidMesh({0.2f, 0.26f, 0.0f}, glm::vec3(0.11f), 10, 16), yellow, Surface::Plain, 0.5f},
          {makeEllipsoidMesh({0.32f, 0.24f, 0.0f}, {0.07f, 0.025f, 0.05f}, 6, 12), {0.95f, 0.45f, 0.1f}, Surface::Plain, 0.4f}};
}

}  // namespace

const std::vector<BodyKindDef>& bodyKinds() {
  static const std::vector<BodyKindDef> kinds = {
      {BodyKind::Shell, "shell", "Cannon shell", "포탄", Motion::Ballistic, {{glm::vec3(0.0f), 1.0f}}, 0.0f,
       shellParts, false, "the cannon's shell (fire()): radius, material or density from the parameters"},
      {BodyKind::Fish, "fish", "Fish", "물고기", Motion::Leap,
       {{{0.28f, 0.0f, 0.0f}, 0.10f}, {{0.04f, 0.0f, 0.0f}, 0.12f}, {{-0.20f, 0.0f, 0.0f}, 0.085f}}, 4.0f,
       fishParts, false, "the paper's leaping fish (jumpFish()); Figure 9's three spheres"},
      {BodyKind::Sphere, "sphere", "Dropped sphere", "떨어지는 구", Motion::Drop, {{glm::vec3(0.0f), 1.0f}}, 0.0f,
       dropParts, false, "a sphere dropped from a height (drop())"},
      {BodyKind::Buoy, "buoy", "Buoy", "부표", Motion::Float, kBuoySpheres, massFloatingAt(kBuoySpheres, 0.06f),
       buoyParts, true, "a ballasted ball with a mast, half under water at rest"},
      {BodyKind::Boat, "boat", "Boat", "보트", Motion::Float, kBoatSpheres, massFloatingAt(kBoatSpheres, 0.0f),
       boatParts, true, "a 2 m boat on six spheres"},
      {BodyKind::Duck, "duck", "Duck", "오리", Motion::Float, kDuckSpheres, massFloatingAt(kDuckSpheres, 0.0f),
       duckParts, true, "a 0.6 m toy duck"},
      {BodyKind::Mesh, "mesh", "Your own object", "내 물체", Motion::Float, {}, 0.0f, nullptr, true,
       "the imported mesh (water-sim --mesh, the page's mesh file), its sphere set fitted to it"},
  };
  return kinds;
}

float sphereCapVolume(float r, float d) {
  d = std::clamp(d, 0.0f, 2.0f * r);
  return kPi * d * d * (3.0f * r - d) / 3.0f;
}

const char* motionName(Motion m) {
  switch (m) {
    case Motion::Ballistic: return "ballistic";
    case Motion::Leap: return "leap";
    case Motion::Drop: return "drop";
    case Motion::Float: return "float";
  }
  return "?";
}

const BodyKindDef& kindDef(BodyKind kind) {
  for (const BodyKindDef& d : bodyKinds())
    if (d.kind == kind) return d;
  return bodyKinds().front();  // unreachable: every BodyKind has its row (tests check)
}

const BodyKindDef* kindByName(const std::string& name) {
  for (const BodyKindDef& d : bodyKinds())
    if (name == d.name) return &d;
  return nullptr;
}

std::string placeableKindNames() {
  std::string s;
  for (const BodyKindDef& d : bodyKinds())
    if (d.placeable) s += (s.empty() ? "" : "|") + std::string(d.name);
  return s;
}

}  // namespace sumyeon
