// Draws the water: the grid displaced by a height texture (r = h[t]) and shaded by
// render_water_*.glsl. The texture comes from the GPU backend, or from uploadHeights() for
// the CPU backend.
#pragma once

#include <string>
#include <vector>

#include "gpu/field_uploader.h"
#include "gpu/gl_program.h"
#include "render/frame_view.h"
#include "render/gpu_mesh.h"

namespace sumyeon {

// How the surface is lit and from which side (scene_renderer.cpp fills it each frame).
struct WaterLook {
  GLuint caustics = 0;        // the floor's brightness (render/caustics.h), 0: none
  float causticDecode = 1.0f; // 1 / Caustics::encode()
  glm::vec2 causticShift{0.0f};  // Caustics::flatShift
  bool underwater = false;    // the eye is below the surface
  float exaggeration = 1.0f;  // the drawn heights and slopes times this (DrawOptions)
  // The bodies' shadows on the floor, at most kShadowSpheres (shadowDiscs() in
  // render/scene_renderer.h, floorShadow() in shaders/prelude.glsl): (x, z, radius, soft
  // edge), each `shadowLong` times longer along `shadowAxis`.
  std::vector<glm::vec4> shadows;
  std::vector<float> shadowLong;
  glm::vec2 shadowAxis{1.0f, 0.0f};
  // The intensity view (DrawOptions::intensity): r = the sum of h^2 a texel, times
  // intensityScale the mean over the reference (intensityReference); 0: the plain water.
  GLuint intensity = 0;
  float intensityScale = 0.0f;
};
// As shaders/prelude.glsl SHADOW_MAX.
constexpr int kShadowSpheres = 16;

// Binds the caustics texture on texture unit `unit` and sets the caustic uniforms (u_caustics,
// u_causticsOn, u_causticDecode, u_causticShift) of `program`, in use: the water and the
// pool's inside read the floor's light alike.
void bindCaustics(const GlProgram& program, const WaterLook& look, int unit);
// Sets the shadow uniforms (u_shadowDiscs, u_shadowLong, u_shadowAxis, u_shadowCount) of
// `program`, in use.
void bindShadows(const GlProgram& program, const WaterLook& look);

class WaterRenderer {
 public:
  WaterRenderer() = default;
  ~WaterRenderer() { release(); }

  std::string build();
  // The mesh follows the field up to kMaxMeshCells; a finer field is sampled bilinearly.
  // `level` coarsens it (the adaptive frame budget, web/README.md, Adaptive resolution): each level
  // halves the cells a side, down to kMinMeshCells; level 0 is the full mesh.
  void setField(int n, float size, int level = 0);
  static int meshCellsFor(int n, int level);
  // The level drawn when `wanted` is asked for: the frame budget may coarsen the mesh, but
  // never to fewer than half the field's vertices a side, nor to cells wider than half the
  // shell's radius (the crater it digs must stay visible); `size` the square's side (metres).
  static int levelFor(int n, float size, float shellRadius, int wanted);
  int meshCells() const { return meshCells_; }
  static constexpr int kMaxMeshLevel = 3;
  // The CPU backend's h[t] (n * n, row-major) into this renderer's own R32F texture.
  void uploadHeights(const std::vector<float>& heights, int n) { uploader_.upload(heights, n); }
  void uploadHeights(const float* heights, size_t count, int n) { uploader_.upload(heights, count, n); }
  GLuint uploadedTexture() const { return uploader_.texture(); }
  // The CPU backend's intensity sums (n * n) into a texture of their own (the view's colour).
  GLuint uploadIntensity(const std::vector<float>& sums, int n) {
    intensityUploader_.upload(sums, n);
    return intensityUploader_.texture();
  }
  void draw(const FrameView& view, GLuint heightTexture, GLuint skyMap, const WaterLook& look) const;

  void release();
  void abandon();

 private:
  static constexpr int kMaxMeshCells = 511;
  static constexpr int kMinMeshCells = 32;
  GlProgram program_;
  mutable GlProgram intensityProgram_;  // render_water_fs with SUMYEON_INTENSITY, built at first use
  GpuMesh grid_;
  FieldUploader uploader_, intensityUploader_;
  int meshCells_ = 0;
  float normalDu_ = 1.0f;  // the normals' central differences span 2 normalDu_ of uv
  float size_ = 1.0f;
};

}  // namespace sumyeon
