// Orbit camera (see camera.h).
#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/bodies.h"
#include "render/mesh_shapes.h"

namespace sumyeon {
namespace {
constexpr float kPi = 3.14159265f;
// NOTE: the water is drawn from above only; below 5 degrees the grazing view shows the edge.
constexpr float kMinPitch = 5.0f * kPi / 180.0f;
constexpr float kMaxPitch = 85.0f * kPi / 180.0f;
// With the underwater view on: down to 60 degrees below the horizon, looking up at the surface.
constexpr float kUnderwaterPitch = -60.0f * kPi / 180.0f;
constexpr float kWallMargin = 0.05f;  // metres between an underwater eye and the pool's faces
constexpr float kFovY = 45.0f * kPi / 180.0f;
constexpr float kNarrowAspect = 1.33f;  // projection() widens taller views to this one's width
// The default view (frame()): the target a quarter of the way from the landing point to the
// cannon, the eye across the pool from the cannon turned 30 degrees west, 22 degrees up.
constexpr float kTowardCannon = 0.25f;
constexpr float kFrameYaw = -30.0f * kPi / 180.0f;
constexpr float kFramePitch = 22.0f * kPi / 180.0f;
constexpr float kFrameMargin = 0.9f;  // the cannon within this share of the 4:3 view's half-size

glm::vec3 orbitDirection(float yaw, float pitch) {
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw)};
}
}  // namespace

float OrbitCamera::minPitch() const { return underwater_ ? kUnderwaterPitch : kMinPitch; }
float OrbitCamera::surfacePitch() { return kMinPitch; }

void OrbitCamera::allowUnderwater(bool on) {
  if (on == underwater_) return;
  underwater_ = on;
  pitch = std::clamp(pitch, minPitch(), kMaxPitch);
  keepInPool();
}

void OrbitCamera::keepInPool() {
  distance = chosen_;
  if (!underwater_ || pitch >= 0.0f) return;
  float h = 0.5f * poolSize_ - kWallMargin, floor = -kPoolDepth + kWallMargin;
  // NOTE: a target outside the pool (a square so large that it lies under the floor) cannot
  // be looked at from inside: the view stays above the horizon.
  if (std::abs(target.x) >= h || std::abs(target.z) >= h || target.y <= floor || target.y > 0.0f) {
    pitch = kMinPitch;
    return;
  }
  glm::vec3 o = orbitDirection(yaw, pitch);
  float exit = (floor - target.y) / o.y;  // o.y < 0: the floor
  if (std::abs(o.x) > 1e-6f) exit = std::min(exit, ((o.x > 0 ? h : -h) - target.x) / o.x);
  if (std::abs(o.z) > 1e-6f) exit = std::min(exit, ((o.z > 0 ? h : -h) - target.z) / o.z);
  distance = std::min(chosen_, std::max(exit, 0.05f));
}

void OrbitCamera::frame(float size, std::optional<glm::vec3> landing) {
  poolSize_ = size;
  minDistance_ = 0.12f * size;
  maxDistance_ = 4.0f * size;
  dragMayDive_ = false;
  float half = 0.5f * size;
  glm::vec3 focus(0.0f);
  if (landing && std::abs(landing->x) < half && std::abs(landing->z) < half) focus = {landing->x, 0.0f, landing->z};
  glm::vec3 cannon = cannonPivot(size), toCannon(cannon.x - focus.x, 0.0f, cannon.z - focus.z);
  // NOTE: the target on the rest level, inside the pool: pitch 0 is where the eye meets the water.
  target = focus + kTowardCannon * toCannon;
  yaw = std::remainder(std::atan2(-toCannon.x, -toCannon.z) + kFrameYaw, 2.0f * kPi);
  pitch = kFramePitch;
  // kFrameWidth across at the landing point's depth in a 4:3 view (the narrowest: taller ones
  // are widened to its width), farther if the cannon would not be well inside that view.
  float tanHalfWide = std::tan(0.5f * kFovY) * kNarrowAspect;
  float d = kFrameWidth / (2.0f * tanHalfWide) + glm::dot(focus - target, orbitDirection(yaw, pitch));
  auto cannonInView = [&] {
    glm::mat4 m = projection(kNarrowAspect) * view();
    for (glm::vec3 p : {cannon, cannon + glm::vec3(0.0f, 0.8f, 0.0f)}) {
      glm::vec4 c = m * glm::vec4(p, 1.0f);
      if (!(c.w > 0.0f) || std::abs(c.x) > kFrameMargin * c.w || std::abs(c.y) > kFrameMargin * c.w) return false;
    }
    return true;
  };
  for (distance = std::clamp(d, minDistance_, maxDistance_); distance < maxDistance_ && !cannonInView();)
    distance = std::min(distance * 1.02f, maxDistance_);
  chosen_ = distance;
  keepInPool();
}

void OrbitCamera::beginDrag() { dragMayDive_ = underwater_ && pitch <= kMinPitch + 1e-4f; }

void OrbitCamera::orbit(float dx, float dy) {
  yaw -= dx * kPi;
  // The soft stop at the surface: a drag that began above the water ends there (an eye put
  // under without a drag may still turn up, never further down).
  float lowest = dragMayDive_ ? minPitch() : std::min(kMinPitch, pitch);
  pitch = std::clamp(pitch + dy * kPi * 0.5f, lowest, kMaxPitch);
  keepInPool();
}

void OrbitCamera::place(float y, float p, float d) {
  if (std::isfinite(y)) yaw = std::remainder(y, 2.0f * kPi);
  if (std::isfinite(p)) pitch = std::clamp(p, minPitch(), kMaxPitch);
  if (std::isfinite(d)) chosen_ = std::clamp(d, minDistance_, maxDistance_);
  keepInPool();
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0.0f)) return;
  // From the distance in use, so closer acts at once under the water; farther never gives up
  // the distance chosen above it (the pool's walls may hold the eye where it is).
  float next = distance * factor;
  chosen_ = std::clamp(factor > 1.0f ? std::max(chosen_, next) : next, minDistance_, maxDistance_);
  keepInPool();
}

glm::vec3 OrbitCamera::eye() const { return target + distance * orbitDirection(yaw, pitch); }

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  aspect = std::max(aspect, 0.01f);
  // NOTE: a tall viewport (a phone held upright) widens the vertical angle so the width still
  // takes in what a 4:3 view would: the cannon stays in the picture.
  float tanHalf = std::tan(0.5f * kFovY) * std::max(1.0f, kNarrowAspect / aspect);
  return glm::perspective(2.0f * std::atan(tanHalf), aspect, 0.05f, 60.0f * maxDistance_ / 4.0f);
}

Ray OrbitCamera::rayThrough(float u, float v, float aspect) const {
  glm::mat4 inverse = glm::inverse(projection(aspect) * view());
  glm::vec2 ndc(2.0f * u - 1.0f, 1.0f - 2.0f * v);
  glm::vec4 nearPoint = inverse * glm::vec4(ndc, -1.0f, 1.0f);
  glm::vec4 farPoint = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  glm::vec3 a = glm::vec3(nearPoint) / nearPoint.w, b = glm::vec3(farPoint) / farPoint.w;
  return {a, glm::normalize(b - a)};
}

}  // namespace sumyeon
