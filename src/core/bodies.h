// Bodies that meet the water: cannon shells, the jumping fish, dropped spheres and floaters.
// Each carries bounding spheres (paper section IV); advanceBody() moves one a fixed step and
// says, by Table 1, which spheres reshape the field: captures (step 1) and imprints (steps
// 3-6), or a floater's pressure (float_pressure.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/body_kinds.h"
#include "core/params.h"
#include "core/float_pressure.h"
#include "core/sphere_contact.h"

namespace sumyeon {

constexpr float kGravity = 9.81f;        // m/s^2
constexpr float kWaterDensity = 1000.0f; // kg/m^3
constexpr float kDragCoefficient = 0.47f;// a sphere's Cd
constexpr float kFishMass = 4.0f;        // kg (a 1 m fish)
// The cannon's muzzle speed is v0 = J / m up to this cap, so the sweep (sub-steps of a
// quarter radius, at most kMaxImprints imprints a step) always covers a shell's path.
constexpr float kMaxLaunchSpeed = 60.0f; // m/s
// A floater's wave-making damping as a share of its heave's critical damping (bodies.cpp).
constexpr float kFloatDamping = 0.1f;


struct Impact {
  float x, z;
  int step;
};

struct Body {
  int id = 0;
  BodyKind kind = BodyKind::Shell;
  Motion motion = Motion::Ballistic;  // kindDef(kind).motion
  float scale = 1.0f;        // the drawn shape's scale (a shell's or a drop's radius)
  glm::vec3 position{0.0f};  // metres, world (y up, 0 = rest level)
  glm::vec3 velocity{0.0f};  // m/s
  float mass = 1.0f;         // kg
  float heading = 0.0f;      // radians, from +z toward +x (fish orientation)
  float pitch = 0.0f;        // radians above the horizon, along the velocity
  std::vector<BoundingSphere> spheres;
  float spawnY = 0.0f;       // the fish's start depth: it is gone when it sinks back there
  float accelFactor = 0.0f;  // paper: AF, set at each first contact (Table 1, step 5)
  bool touching = false;     // a sphere crosses the water this step
  int contacts = 0;          // how many times Table 1 step 1 ran for this body
  std::optional<Impact> firstImpact;
  bool alive = true;
  // Motion::Float only: the attitude (body frame -> world) and the angular velocity (world,
  // rad/s); the inertia tensor in the body frame; the water around the body as a plane
  // fitted to the last samples (level at the centre of mass, its slope, its rise rate).
  glm::quat attitude{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 spin{0.0f};
  glm::mat3 inertia{1.0f};
  float waterLevel = 0.0f, waterRate = 0.0f;
  glm::vec2 waterSlope{0.0f};
  bool sampled = false;       // waterLevel holds samples (else flat water at rest is assumed)
  int sampleAge = 0;          // steps since the water of the samples was read
  float heaveDamping = 0.0f;  // N s/m per m^2 of waterplane (makeFloater)
  float dampingScale = 1.0f;  // kPressureDamping with floatCoupling pressure (advanceBody)

  glm::mat3 orientation() const;             // body frame -> world
  glm::vec3 sphereCentre(size_t i) const;    // world centre of sphere i
  float extent() const;                      // farthest sphere surface from the origin
};

// What one fixed step does to the water.
struct StepPlan {
  std::vector<CaptureDisk> captures;
  std::vector<Imprint> imprints;
  std::vector<Displacement> displacements;  // the floaters' pressure (floatCoupling pressure)
};

struct ShotSpec {
  float elevationDeg, azimuthDeg, force, radius, density;
};
struct FishSpec {
  float x, z, headingDeg, speed, angleDeg;
  int sphereSet = 0;  // 0: the paper's three spheres; n: the set of n fitted to its mesh
};
struct SphereDropSpec {
  float x, z, radius, height, density;
};

// The cannon stands on the wall at the south edge (z = -L/2), centred in x, its pivot
// kCannonHeight above the water; azimuth 0 fires along +z, across the square.
constexpr float kCannonHeight = 1.5f;
constexpr float kBarrelLength = 1.0f;
glm::vec3 cannonPivot(float size);
glm::vec3 shotDirection(float elevationDeg, float azimuthDeg);

Body makeShell(const ShotSpec& shot, float size);
Body makeFish(const FishSpec& fish);
Body makeSphereDrop(const SphereDropSpec& drop);

// A floating body (Motion::Float) of a placeable kind at (x, z), turned by headingDeg about
// +y, resting at its draft on flat water unless `height` (the centre of mass above the rest
// level) is given; `velocity` throws it. For BodyKind::Mesh pass the fitted spheres and the
// mass (the kind's own otherwise).
struct FloatSpec {
  BodyKind kind = BodyKind::Buoy;
  float x = 0.0f, z = 0.0f, headingDeg = 0.0f;
  std::optional<float> height;
  glm::vec3 velocity{0.0f};
};
Body makeFloater(const FloatSpec& spec, const std::vector<BoundingSphere>& spheres, float mass);
// The one rule for a floater (water-sim --float, the page's add()): "" or the one formatter's
// message. The kind must be placeable (placeableKindNames()); x, z on the water; heading,
// height and each velocity component in the action table's ranges.
std::string checkFloat(const FloatSpec& spec, const Params& params);
Body makeFloater(const FloatSpec& spec);
// The farthest horizontal reach of a sphere surface from the centre of mass, as turned now.
float horizontalExtent(const Body& body);
// The height of the centre of mass at which a floater of these spheres and mass rests
// upright on flat water (bisection on the buoyancy of bodies.cpp); the sphere set's lowest
// point minus a little if it cannot float (it sinks).
float restHeight(const std::vector<BoundingSphere>& spheres, float mass);

// The water a floater feels comes from kRingSamples heights on a ring around it, outside
// everything its own contact changes (its own dent would otherwise read as the water level):
// with floatCoupling pressure two cells past its footprint's soft edge (float_pressure.h),
// with imprint max(r, 2 cells) + 4 cells past its spheres (inside the rim, bodies.cpp). The
// ring's radius, its points for the body's current position, and the plane fitted to them.
constexpr int kRingSamples = 16;
float ringRadius(const Body& body, const Params& params);  // float_pressure.cpp, as the next two
void ringPoints(const Body& body, const Params& params, std::vector<glm::vec2>& out);
// `age`: steps since the water was sampled (0: it is this step's water).
void setWaterSamples(Body& body, const float* heights, const Params& params, int age);
// Samples up to kFreshSteps old push with their full slope; older ones less, none at twice that.
constexpr int kFreshSteps = 8;

// The one rule for a dropped sphere (water-sim --drop-sphere, the page's drop()): x and z on
// the water, radius and height in the action table's ranges (actionSpec), density in the
// `density` parameter's. "" or the one formatter's message ("radius: '3' is out of range ...").
std::string checkSphereDrop(const SphereDropSpec& drop, const Params& params);
// The spec each of a drop's values is checked against, by key (x, z, radius, height,
// density); nullptr for another key.
std::optional<ParamSpec> sphereDropSpec(const std::string& key, const Params& params);
// The drop the page makes unless told otherwise: the action table's defaults at (0, 0).
SphereDropSpec defaultSphereDrop(const Params& params);

ShotSpec shotFrom(const Params& params);
FishSpec fishFrom(const Params& params, float x, float z, float headingDeg);

// The shot's flight until its sphere first touches the rest level, by the same integrator
// the body uses: the points (every step) and the landing point.
struct Trajectory {
  std::vector<glm::vec3> points;
  std::optional<glm::vec3> landing;
};
Trajectory predictShot(const ShotSpec& shot, float size, double dt);

// How AF is chosen at contact (Table 1, step 5).
float contactAccelFactor(const Params& params, const Body& body);

// Moves one body by dt (sub-stepped so no sphere jumps the surface) and appends what it
// does to the water. `step` numbers the step being computed (1 = the first), for the impact
// record: the field after step `step` is the first to show the body's touch.
void advanceBody(Body& body, double dt, const Params& params, float spacing, int step,
                 StepPlan& plan);

// Keeps at most kMaxImprints, evenly spread, in the order given.
void limitImprints(std::vector<Imprint>& imprints);

}  // namespace sumyeon
