// Lines over the scene: the predicted trajectory and its landing ring, the bodies' bounding
// spheres as wireframes (the paper's Figure 9 view), and any line mesh (drawLines: the wave
// lab's outlines, the intensity view's lines).
#pragma once

#include <string>
#include <vector>


#include "core/bodies.h"
#include "gpu/gl_program.h"
#include "render/frame_view.h"
#include "render/gpu_mesh.h"

namespace sumyeon {

class LineRenderer {
 public:
  LineRenderer() = default;
  ~LineRenderer() { release(); }

  std::string build();
  void drawTrajectory(const FrameView& view, const Trajectory& path, float shellRadius);
  void drawSpheres(const FrameView& view, const std::vector<Body>& bodies) const;
  // Any GL_LINES mesh in world coordinates, in one colour.
  void drawLines(const FrameView& view, const GpuMesh& mesh, const glm::vec4& color) const;

  void release();
  void abandon();

 private:
  void setStyle(const glm::mat4& mvp, const glm::vec4& color) const;

  GlProgram program_;
  GpuMesh wireSphere_, ring_;
  GLuint stripVao_ = 0, stripVbo_ = 0;
};

}  // namespace sumyeon
