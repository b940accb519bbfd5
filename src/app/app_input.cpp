// The orbit camera's pointer input and the click that drops a sphere (see app.h).
#include <cmath>

#include "app/app.h"
#include "core/action_table.h"

namespace sumyeon {
namespace {
constexpr float kClickSlop = 0.01f;  // viewport fractions a click may move
}  // namespace

void App::pointerDown(int id, float u, float v) {
  if (pointers_.empty()) {
    dragged_ = false;
    camera_.beginDrag();
  }
  pointers_[id] = {u, v, u, v};
  if (pointers_.size() > 1) dragged_ = true;  // a pinch is never a click
}

void App::pointerMove(int id, float u, float v) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return;
  Pointer& p = it->second;
  if (std::hypot(u - p.startU, v - p.startV) > kClickSlop) dragged_ = true;
  float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  if (pointers_.size() == 1) {
    camera_.orbit(u - p.u, v - p.v);
  } else if (pointers_.size() == 2) {
    // Pinch: the distance between the two pointers before and after this move.
    const Pointer& other = id == pointers_.begin()->first ? std::next(pointers_.begin())->second
                                                           : pointers_.begin()->second;
    float before = std::hypot((p.u - other.u) * aspect, p.v - other.v);
    float after = std::hypot((u - other.u) * aspect, v - other.v);
    if (before > 1e-4f && after > 1e-4f) camera_.zoom(before / after);
  }
  p.u = u;
  p.v = v;
}

bool App::pointerUp(int id, float u, float v) {
  auto it = pointers_.find(id);
  if (it == pointers_.end()) return false;
  pointers_.erase(it);
  if (dragged_ || !pointers_.empty()) return false;
  float x = 0, z = 0;
  if (!waterPoint(u, v, x, z)) return false;
  SphereDropSpec spec;
  if (!dropWith(params(), {{"x", x}, {"z", z}}, spec).empty()) return false;
  drop(spec);
  return true;
}

void App::wheel(float delta) { camera_.zoom(std::exp(0.0015f * delta)); }

bool App::waterPoint(float u, float v, float& x, float& z) const {
  Ray ray = camera_.rayThrough(u, v, static_cast<float>(width_) / static_cast<float>(height_));
  if (!(ray.direction.y < -1e-4f)) return false;
  float t = -ray.origin.y / ray.direction.y;
  x = ray.origin.x + t * ray.direction.x;
  z = ray.origin.z + t * ray.direction.z;
  float half = 0.5f * params().size();
  return std::fabs(x) <= half && std::fabs(z) <= half;
}

}  // namespace sumyeon
