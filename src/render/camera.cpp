// Orbit camera (see camera.h).
#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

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
}  // namespace

float OrbitCamera::minPitch() const { return underwater_ ? kUnderwaterPitch : kMinPitch; }

void OrbitCamera::allowUnderwater(bool on) {
  if (on == underwater_) return;
  underwater_ = on;
  pitch = std::clamp(pitch, minPitch(), kMaxPitch);
  keepInPool();
}

void OrbitCamera::keepInPool() {
  if (!underwater_ || pitch >= 0.0f) return;
  float h = 0.5f * poolSize_ - kWallMargin, floor = -kPoolDepth + kWallMargin;
  // NOTE: a target outside the pool (a square so large that it lies under the floor) cannot
  // be looked at from inside: the view stays above the horizon.
  if (std::abs(target.x) >= h || std::abs(target.z) >= h || target.y <= floor || target.y >= 0.0f) {
    pitch = kMinPitch;
    return;
  }
  glm::vec3 o(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  float exit = (floor - target.y) / o.y;  // o.y < 0: the floor
  if (std::abs(o.x) > 1e-6f) exit = std::min(exit, ((o.x > 0 ? h : -h) - target.x) / o.x);
  if (std::abs(o.z) > 1e-6f) exit = std::min(exit, ((o.z > 0 ? h : -h) - target.z) / o.z);
  distance = std::min(distance, std::max(exit, 0.05f));
}

void OrbitCamera::frame(float size) {
  // Behind the cannon (south wall, -z) and a little to its left, looking across the water.
  yaw = kPi + 0.55f;
  pitch = 0.40f;
  distance = 0.92f * size;
  target = {0.04f * size, -0.04f * size, 0.0f};
  minDistance_ = 0.12f * size;
  maxDistance_ = 4.0f * size;
  poolSize_ = size;
}

void OrbitCamera::orbit(float dx, float dy) {
  yaw -= dx * kPi;
  pitch = std::clamp(pitch + dy * kPi * 0.5f, minPitch(), kMaxPitch);
  keepInPool();
}

void OrbitCamera::place(float y, float p, float d) {
  if (std::isfinite(y)) yaw = std::remainder(y, 2.0f * kPi);
  if (std::isfinite(p)) pitch = std::clamp(p, minPitch(), kMaxPitch);
  if (std::isfinite(d)) distance = std::clamp(d, minDistance_, maxDistance_);
  keepInPool();
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0.0f)) return;
  distance = std::clamp(distance * factor, minDistance_, maxDistance_);
  keepInPool();
}

glm::vec3 OrbitCamera::eye() const {
  glm::vec3 offset(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  return target + distance * offset;
}

glm::mat4 OrbitCamera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  aspect = std::max(aspect, 0.01f);
  // NOTE: a tall viewport (a phone held upright) widens the vertical angle so the width still
  // takes in what a 4:3 view would: the cannon stays in the picture.
  float tanHalf = std::tan(glm::radians(22.5f)) * std::max(1.0f, 1.33f / aspect);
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
