// Spray where a body breaks the surface: droplets thrown up and out at each first contact
// (Table 1, step 1), falling back under gravity. Purely visual: the water's own crater and
// column come from the height field; this adds the droplets a height field cannot hold.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/bodies.h"
#include "gpu/gl_program.h"
#include "render/frame_view.h"

namespace sumyeon {

class Splash {
 public:
  Splash() = default;
  ~Splash() { release(); }

  std::string build();
  // Spawns spray for bodies whose contact count grew, then moves every droplet by dt.
  void update(const std::vector<Body>& bodies, float dt);
  void draw(const FrameView& view) const;
  void clear() { drops_.clear(); seen_.clear(); }
  // One droplet of `radius` metres at rest at `at` for `life` seconds (for tests: the look of
  // a single droplet; it falls like the others while the water runs).
  void addDroplet(const glm::vec3& at, float radius, float life) { drops_.push_back({at, glm::vec3(0.0f), life, radius}); }

  void release();
  void abandon();

 private:
  struct Drop {
    glm::vec3 position, velocity;
    float life, size;
  };
  void spawn(const Body& body);
  float random();  // [0, 1), a small LCG: the same spray every run

  GlProgram program_;
  GLuint vao_ = 0, vbo_ = 0;
  std::vector<Drop> drops_;
  std::map<int, int> seen_;  // body id -> contacts already splashed
  uint32_t seed_ = 12345u;
};

}  // namespace sumyeon
