// Heights at a few world points without stalling: a fragment pass gathers them from the state
// texture into a tiny target, glReadPixels copies that into a pixel-pack buffer, and a fence
// says when the copy is done; take() maps the buffer only then (WebGL2: getBufferSubData).
// The floating bodies' water samples on the GPU backend (WaterBackend::requestSamples).
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gl.h"
#include "gpu/gl_program.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

class GpuGather {
 public:
  static constexpr int kWidth = 64;  // points per row of the target

  GpuGather() = default;
  ~GpuGather() { release(); }
  GpuGather(const GpuGather&) = delete;
  GpuGather& operator=(const GpuGather&) = delete;

  // Needs the current context; "" or why not.
  std::string build();
  // Starts a gather of h[t] (r channel of `state`, an n x n target over a square of `size`).
  void request(GLuint state, int n, float size, const std::vector<glm::vec2>& points,
               GLuint vertexArray);
  // The latest request's heights once its copy is done (wait: block until then).
  bool take(std::vector<float>& out, bool wait);
  bool pending() const { return fence_ != nullptr; }
  // The frame loop's tick. WebGL: Chrome copies a fenced pack buffer aside for a fast read
  // only after the task that saw the fence signalled, and warns when the buffer is written
  // again first; so in the browser take() reads a frame after the fence was first seen done.
  void newFrame() { ++frame_; }

  void release();
  void abandon();  // a lost context took the objects

 private:
  // The target, the points texture and the two pack buffers made for `rows` rows; false if
  // the target could not be made.
  bool grow(int rows);
  GlProgram program_;
  RenderTarget target_;
  GLuint points_ = 0;
  GLuint buffers_[2] = {0, 0};  // pack buffers, used in turn (a read one is not written next)
  int next_ = 0, reading_ = 0;
  int rows_ = 0, count_ = 0;
  GLsync fence_ = nullptr;
  long long frame_ = 0, seenAt_ = -1;
  std::vector<float> rgba_;
};

}  // namespace sumyeon
