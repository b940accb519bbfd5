// An orbit camera around a target on the water: yaw and pitch by dragging, distance by the
// wheel or a pinch. Gives the matrices and the ray through a point of the viewport.
#pragma once

#include <glm/glm.hpp>

namespace sumyeon {

struct Ray {
  glm::vec3 origin, direction;
};

class OrbitCamera {
 public:
  // Frames a square of water of side `size` (metres) from behind the cannon.
  void frame(float size);

  // dx, dy: the drag as fractions of the viewport (a full-width drag turns half a circle).
  void orbit(float dx, float dy);
  // factor < 1 moves closer.
  void zoom(float factor);
  // Sets the orientation (radians) and distance (metres), each clamped to its range (a
  // shared link restores the view with it).
  void place(float yawRadians, float pitchRadians, float distanceMetres);

  // On: the pitch may go below the horizon (to -kUnderwaterPitch) so the eye dips under the
  // water; below it the distance is cut so the eye stays inside the pool (its walls and floor).
  // Off: the view from above only (pitch at least 5 degrees), as before.
  void allowUnderwater(bool on);
  bool underwaterAllowed() const { return underwater_; }

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  glm::vec3 eye() const;
  // u, v in [0, 1] from the viewport's top-left corner.
  Ray rayThrough(float u, float v, float aspect) const;

  float yaw = 0.0f, pitch = 0.0f, distance = 1.0f;  // radians, metres
  glm::vec3 target{0.0f};

 private:
  float minPitch() const;
  // Keeps an eye below the horizon inside the pool (see allowUnderwater).
  void keepInPool();

  float minDistance_ = 1.0f, maxDistance_ = 100.0f;
  float poolSize_ = 1.0f;
  bool underwater_ = false;
};

}  // namespace sumyeon
