// The water on the GPU: equations (1)-(2) and Table 1's sphere imprint as fragment-shader
// passes over float render targets, ping-ponged each fixed step (OpenGL ES 3.0 / WebGL2).
// Implements the core's WaterBackend, so the Scene drives it exactly like CpuWater.
//
// Texture layout (see src/gpu/README.md):
//   state  RG32F (RG16F fallback): r = h[t], g = h[t-1]; two of them, ping-ponged
//   fix    R32F  (R16F fallback):  fixHeight; two of them, ping-ponged by the capture pass
//   lab    RG32F (sampled only):   the wave lab's s^2 and wall flag, with a lab only
// Why RG: the convolution reads h[t] at nine texels and h[t-1] at one, and writes (h[t+1],
// h[t]): one target per step carries both time levels, so the swap is one index flip. The
// capture pass (Table 1, step 1) writes fixHeight; the imprint pass (steps 4, 6) rewrites
// both levels under the spheres. Texel (col, row) is vertex (col, row), row along world z.
// Exactness: every pass fetches with texelFetch and keeps the core's operation order, with
// the sponge's friction taken from spongeProfile() itself, so on Mesa llvmpipe and Chromium's
// SwiftShader h[t] is bit-identical to CpuWater's (measured; tests/gpu).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/water_backend.h"
#include "gpu/gl.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

class GpuWater final : public WaterBackend {
 public:
  // Needs a current GL ES 3.0 / WebGL2 context. Check ok() / error() after construction.
  GpuWater(int n, float size, GpuPrecision precision);
  ~GpuWater() override;
  // It owns GL objects: one owner, never copied (a copy would delete them twice).
  GpuWater(const GpuWater&) = delete;
  GpuWater& operator=(const GpuWater&) = delete;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  const char* name() const override { return "gpu"; }
  void reset(int n, float size) override;
  // GPU memory of the water's targets and the lab's field texture, bytes (texel size x
  // count, as allocated).
  size_t targetBytes() const;
  void capture(const std::vector<CaptureDisk>& disks) override;
  void imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options = {}) override;
  void displace(const std::vector<Displacement>& list, float sign, float softness) override;
  // With a wave lab (options.lab, options.drives) a second build of convolve.glsl runs it,
  // to the CPU's bits; the lab's field is uploaded when its version changes.
  void convolve(const StepOptions& options) override;
  bool supportsLab() const override { return true; }
  // How many times the lab's field went to the GPU (once per rasterizeLab() result it stepped
  // with, and again after a lost context or a reset).
  int labUploads() const;
  void readHeights(std::vector<float>& out) override;
  void requestSamples(const std::vector<glm::vec2>& points) override;
  bool takeSamples(std::vector<float>& out, bool wait) override;
  bool samplesInFlight() const override;
  // The probes (core/probes.h): gathered every step into a ring target, read back behind a
  // fence once a frame (gpu_probes.h); takeCorners() gives the rows whose copy is done.
  void recordCorners(const std::vector<GridCell>& cells, long long tag) override;
  void takeCorners(std::vector<CornerRow>& out, bool wait) override;
  void newFrame();  // the frame loop's tick (GpuGather::newFrame)
  void endFrame();  // after the frame's last draw: fences a snapshot band asked for this frame
  FieldState readState() override;
  // readState() into `s`, reusing its storage, a band of rows at a time (no field-sized temporary).
  void readStateInto(FieldState& s);
  // The line read: a gather pass into a 1 x N (wrapped) target, N texels read back now.
  void readCorners(const std::vector<GridCell>& cells, std::vector<float>& out) override;
  // The same, asynchronously: the texels go into a pixel-pack buffer behind a fence;
  // pollCorners() gives them once the GPU is done (1), 0 while pending, -1 with nothing asked.
  // One request at a time (requestCorners() returns false while one is pending).
  bool requestCorners(const std::vector<GridCell>& cells);
  int pollCorners(std::vector<float>& out);

  // The chunked snapshot (issue 11): startSnapshot() packs h[t], h[t-1] and fixHeight into
  // the imprint's working target (one full-grid pass, no readback); each pumpSnapshot() then
  // copies the band read behind the last fence into `into` and asks for the next band of
  // `rows` rows (a pixel-pack buffer, fenced anew after each frame by endFrame(): a band is
  // read once a frame has ended with the GPU idle, or after 120 frames, or at once with `now`).
  // Call it at the start of a frame, before the frame's passes, so the read-back finds little
  // or nothing to wait for.
  // Returns 1 when every row is in `into`, 0 while going on, -1 when an imprint overwrote the
  // packed copy before its last band was asked for (start again).
  void startSnapshot(FieldState& into);
  int pumpSnapshot(FieldState& into, int rows, bool now = false);
  std::string writeState(const FieldState& state) override;

  // For the renderer: the current state texture (r = h[t]); the water shader takes its
  // normals from the heights itself.
  GLuint stateTexture() const;

  // A lost context took every GL object: forget them without deleting, then rebuild.
  // rebuild() makes programs and targets anew with the water at rest (false + error() on
  // failure); the caller then writeState()s its last snapshot to continue.
  void abandonGlObjects();
  bool rebuild();

  // The benchmark: runs `iterations` convolution passes (copy = false; 8-neighbour, absorb)
  // or pass-through copy passes (copy = true) over the state targets, synchronised by a
  // one-pixel readback; returns milliseconds per pass. Leaves the field changed.
  double benchmarkPass(bool copy, int iterations);
  GpuPrecision precision() const { return precision_; }

  int n() const { return n_; }
  float size() const { return size_; }

  struct Impl;  // the GL objects (gpu_water_impl.h)

 private:
  std::unique_ptr<Impl> impl_;
  int n_;
  float size_;
  GpuPrecision precision_;
  std::string error_;
};

}  // namespace sumyeon
