// The caustics on the pool floor (after Evan Wallace's webgl-water): sunlight refracted by
// the height field down to the floor, its brightness the ratio of a grid triangle's area at
// the surface to its area on the floor (flat water: 1), summed into a small texture that the
// floor's shading samples (render_caustics_*.glsl, causticAt() in shaders/prelude.glsl).
#pragma once

#include <string>

#include "gpu/gpu_targets.h"
#include "gpu/gl_program.h"
#include "render/frame_view.h"
#include "render/gpu_mesh.h"

namespace sumyeon {

class Caustics {
 public:
  Caustics() = default;
  ~Caustics() { release(); }

  std::string build();
  // The pass's sizes for a field of n vertices a side seen in a viewport of w x h pixels:
  // the grid follows the field up to kMaxCells cells (one vertex per texel; a finer field is
  // sampled bilinearly); the texture has four texels per cell (the focused light's filaments
  // are thinner than a cell), a power of two from 64 up to the viewport's larger side (a
  // small view needs no finer floor), at most 1024.
  // `level` (the water mesh's, WaterRenderer::setField, the adaptive frame budget) halves the
  // cells a side per level, down to kMinCells (64: at 32 the rings a shell makes no longer
  // focus), and halves the texture's largest side per level (1024, 512, 256, 128): on a
  // software rasteriser the texels are the pass's cost.
  static int meshCellsFor(int n, int level = 0);
  static int textureSideFor(int n, int width, int height, int level = 0);
  // Where sunlight through flat water meets a floor `depth` below, relative to where it
  // entered (x, z metres): the texture's square is the floor shifted by it.
  static glm::vec2 flatShift(const glm::vec3& sun, float depth);
  // Water's refractive index (air 1), as shaders/prelude.glsl WATER_IOR.
  static constexpr float kWaterIor = 1.333f;
  // Draws the caustics of `heightTexture` into the texture (restores the default framebuffer;
  // the caller sets its viewport again).
  void update(const FrameView& view, GLuint heightTexture, int n, float size, float depth, int level = 0);

  GLuint texture() const { return target_.texture; }
  int side() const { return target_.width; }
  // What the texture holds per unit brightness: 1 (half float) or 1/4 (RGBA8, when float
  // targets are not renderable: brightness up to 4).
  float encode() const { return encode_; }
  // The texture read back as brightness (side x side, row = floor z, column = floor x, the
  // floor shifted by causticShift); for tests.
  void readBrightness(std::vector<float>& out) const;

  void release();
  void abandon();

 private:
  static constexpr int kMaxCells = 256;
  static constexpr int kMinCells = 64;
  static constexpr int kMinSide = 64, kMaxSide = 1024;
  static constexpr int kSlack = 2;  // the grid's cells past the square on each side
  std::string makeTarget(int side);

  GlProgram program_;
  GpuMesh grid_;
  RenderTarget target_;
  int cells_ = 0;
  float encode_ = 1.0f;
};

}  // namespace sumyeon
