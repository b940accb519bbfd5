// An orbit camera around a target on the water: yaw and pitch by dragging, distance by the
// wheel or a pinch. Gives the matrices and the ray through a point of the viewport.
#pragma once

#include <optional>

#include <glm/glm.hpp>

namespace sumyeon {

struct Ray {
  glm::vec3 origin, direction;
};

class OrbitCamera {
 public:
  // The default view of a square of water of side `size` (metres): the water around
  // `landing` (where the shot comes down; the square's middle if none, or off the square)
  // some kFrameWidth metres across a 4:3 view at its depth, seen from across the pool with
  // the cannon (south wall) in view beyond it. Sets the zoom range from `size`.
  void frame(float size, std::optional<glm::vec3> landing = std::nullopt);
  static constexpr float kFrameWidth = 8.5f;

  // A drag begins (the first pointer down). One that starts above the surface stops at the
  // lowest pitch from above (5 degrees): only a new drag from there (or from under the water)
  // takes the eye under, with the underwater view on.
  void beginDrag();
  // dx, dy: the drag as fractions of the viewport (a full-width drag turns half a circle).
  void orbit(float dx, float dy);
  // factor < 1 moves closer.
  void zoom(float factor);
  // Sets the orientation (radians) and distance (metres), each clamped to its range (a
  // shared link restores the view with it).
  void place(float yawRadians, float pitchRadians, float distanceMetres);

  // On: the pitch may go below the horizon (to 60 degrees below it) so the eye dips under the
  // water; below it the distance is cut so the eye stays inside the pool (its walls and floor),
  // and given back (the distance last chosen by the wheel, a pinch, place() or frame()) above.
  // Off: the view from above only (pitch at least 5 degrees), as before.
  void allowUnderwater(bool on);

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  glm::vec3 eye() const;
  // u, v in [0, 1] from the viewport's top-left corner.
  Ray rayThrough(float u, float v, float aspect) const;
  // The lowest pitch from above the water (radians), where a drag from above stops.
  static float surfacePitch();

  // Read them; change them through the calls above (distance is the one in use: under the
  // water it may be shorter than the one chosen).
  float yaw = 0.0f, pitch = 0.0f, distance = 1.0f;  // radians, metres
  glm::vec3 target{0.0f};

 private:
  float minPitch() const;
  // Keeps an eye below the horizon inside the pool (see allowUnderwater); the chosen
  // distance above it.
  void keepInPool();

  float minDistance_ = 1.0f, maxDistance_ = 100.0f;
  float chosen_ = 1.0f;  // the distance asked for; `distance` is it, or less under the water
  float poolSize_ = 1.0f;
  bool underwater_ = false;
  bool dragMayDive_ = false;  // this drag began at the surface stop or under the water
};

}  // namespace sumyeon
