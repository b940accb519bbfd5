// What every draw of a frame shares: the camera's matrices, the eye, the sun and the viewport.
#pragma once

#include <glm/glm.hpp>

namespace sumyeon {

struct FrameView {
  glm::mat4 view{1.0f}, projection{1.0f}, viewProj{1.0f};
  glm::vec3 eye{0.0f};
  // Behind the default camera (render/camera.cpp frame(): the eye across the pool from the
  // cannon, turned 30 degrees west), 40 degrees up. What the eye sees of the floor through a
  // point of the surface lies beyond it by the view's refraction (2.7 m at the default
  // shot's landing, 3 m deep), and the light a point of the surface focuses lands beyond it
  // by the light's (Caustics::flatShift: 2.1 m here): from where the sun is, the two cancel,
  // so the caustics show under the waves that make them (0.6 m nearer; 2.3 m with the sun 62
  // degrees up in the north-north-east, 5 m with the 29 degrees ahead of the first camera).
  glm::vec3 sun = glm::normalize(glm::vec3(-0.383f, 0.643f, 0.663f));
  int width = 1, height = 1;  // pixels
};

}  // namespace sumyeon
