// The water on the GPU: equations (1)-(2) and Table 1's sphere imprint as fragment-shader
// passes over float render targets, ping-ponged each fixed step (OpenGL ES 3.0 / WebGL2).
// Implements the core's WaterBackend, so the Scene drives it exactly like CpuWater.
//
// Texture layout (see README "GPU path"):
//   state  RG32F (RG16F fallback): r = h[t], g = h[t-1]; two of them, ping-ponged
//   fix    R32F  (R16F fallback):  fixHeight; two of them, ping-ponged by the capture pass
//   normal RGBA8 (or RGBA16F): xyz = surface normal * 0.5 + 0.5, written by the normals pass
#pragma once

#include <string>
#include <vector>

#include "core/water_backend.h"
#include "gpu/gl.h"

namespace sumyeon {

enum class GpuPrecision { Float32, Float16 };

class GpuWater final : public WaterBackend {
 public:
  // Needs a current GL ES 3.0 / WebGL2 context. Check ok() / error() after construction.
  GpuWater(int n, float size, GpuPrecision precision);
  ~GpuWater() override;

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

  const char* name() const override { return "gpu"; }
  void reset(int n, float size) override;
  void capture(const std::vector<CaptureDisk>& disks) override;
  void imprint(const std::vector<Imprint>& imprints) override;
  void convolve(const StepOptions& options) override;
  void readHeights(std::vector<float>& out) override;
  FieldState readState() override;
  void writeState(const FieldState& state) override;

  // For the renderer: the current state texture (r = h[t]) and the normals, refreshed by
  // updateNormals() once per drawn frame.
  GLuint stateTexture() const;
  GLuint normalTexture() const;
  void updateNormals();

  // A lost context took every GL object: forget them without deleting, then rebuild.
  void abandonGlObjects();
  bool rebuild();

  int n() const { return n_; }
  float size() const { return size_; }

 private:
  struct Impl;
  Impl* impl_ = nullptr;
  int n_;
  float size_;
  std::string error_;
};

}  // namespace sumyeon
