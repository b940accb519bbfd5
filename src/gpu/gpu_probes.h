// The probes' corners on the GPU (core/probes.h, WaterBackend::recordCorners) without a
// stall: after every step the gather pass (shaders/gather.glsl) writes the probes' corners
// into the next row of a ring target (a texel a probe); once a frame (GpuWater::endFrame) the
// rows written since the last read are copied into a pixel-pack buffer behind a fence, and
// take() maps each buffer once its fence has passed. A ring that fills within a frame (many
// steps at once, p.step(n)) is copied at once and written on from its first row (GL keeps
// the order of commands), so every step is kept, whatever the frame rate.
#pragma once

#include <vector>

#include "core/water_backend.h"
#include "gpu/gl.h"
#include "gpu/gl_program.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

class GpuProbeRing {
 public:
  static constexpr int kRows = 128;  // steps the ring holds before it is copied
  GpuProbeRing() = default;
  ~GpuProbeRing() { release(); }
  GpuProbeRing(const GpuProbeRing&) = delete;
  GpuProbeRing& operator=(const GpuProbeRing&) = delete;

  // The corners of `cells` of h[t] (r of `state`, n x n) into the ring's next row, tagged.
  void record(GlProgram& gather, GLuint state, int n, const std::vector<GridCell>& cells, long long tag,
              GpuPrecision precision, GLuint vertexArray);
  void endFrame();  // the rows written this frame go to a pack buffer, fenced
  // Appends the rows whose copy is done, oldest first (wait: all of them, blocking).
  void take(std::vector<WaterBackend::CornerRow>& out, bool wait);
  void release();  // deletes the objects (context current)
  void abandon();  // a lost context took them: forget, and the rows in flight

 private:
  struct Copy {  // one copy of rows [0, tags.size()) of the ring, in flight
    GLuint buffer = 0;
    GLsync fence = nullptr;
    std::vector<long long> tags;
    int cells = 0, width = 0;
  };
  void copyRows();
  RenderTarget target_;
  GLuint cellsTexture_ = 0;
  std::vector<GridCell> cells_;   // what the cells texture holds
  std::vector<long long> rowTags_;  // rows written since the last copy, from row 0
  std::vector<Copy> inFlight_;
  std::vector<GLuint> freeBuffers_;
};

}  // namespace sumyeon
