// What every draw of a frame shares: the camera's matrices, the eye, the sun and the viewport.
#pragma once

#include <glm/glm.hpp>

namespace sumyeon {

struct FrameView {
  glm::mat4 view{1.0f}, projection{1.0f}, viewProj{1.0f};
  glm::vec3 eye{0.0f};
  // Low in the north, ahead of the default camera, so its glint lies on the water.
  glm::vec3 sun = glm::normalize(glm::vec3(0.28f, 0.48f, 0.83f));
  int width = 1, height = 1;  // pixels
};

}  // namespace sumyeon
