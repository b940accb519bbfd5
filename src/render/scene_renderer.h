// The whole frame: deck and pool, cannon, bodies, the wave lab's solids, water, the sky behind
// them, then the spray and the lines. Reads the core's plain data (the scene's parameters,
// bodies and lab, the predicted shot) and a height texture; owns every GL object it draws with.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "core/intensity.h"
#include "core/scene.h"
#include "gpu/gpu_targets.h"
#include "render/caustics.h"
#include "render/line_renderer.h"
#include "render/splash.h"
#include "render/water_renderer.h"

namespace sumyeon {

struct DrawOptions {
  bool showSpheres = false;     // the bounding-sphere wireframes (Figure 9)
  bool showTrajectory = true;   // the predicted shot and its landing ring
  bool caustics = true;         // the sun's caustics on the pool floor (render/caustics.h)
  bool underwater = true;       // an eye below the surface sees the pool from inside
  // The adaptive frame budget's mesh level (web/README.md, Adaptive resolution): 0 the full water
  // and caustics meshes, each level halves their cells a side (WaterRenderer::setField).
  int meshLevel = 0;
  // The drawn water's heights and slopes times this, 1 to 10 (the view option `exaggeration`):
  // the crater and the rings made visible. The bodies are drawn where they are, and the
  // caustics keep the true heights: the light on the floor is the real water's.
  float exaggeration = 1.0f;
  // The intensity view (core/intensity.h): the water's colour by the mean of h^2 (the sums'
  // texture and the scale of WaterLook) and the d sin(theta) = m lambda lines.
  bool intensity = false;
  GLuint intensityTexture = 0;
  float intensityScale = 0.0f;
};

// The bodies' shadows on the pool floor into `look` (WaterLook::shadows, floorShadow() in
// shaders/prelude.glsl): one ellipse per sphere, every body's spheres (its six largest where
// it has more, at most kShadowSpheres in all), each (x, z, radius, soft edge's width): its
// centre carried down the sun's ray and refracted by flat water to the floor `depth` below,
// longer along the light's way by the slant of the rays that meet the floor.
void shadowDiscs(const std::vector<Body>& bodies, const glm::vec3& sun, float depth, WaterLook& look);

class SceneRenderer {
 public:
  SceneRenderer() = default;
  ~SceneRenderer() { release(); }

  // Builds every program and mesh; "" or the first error.
  std::string build();
  WaterRenderer& water() { return water_; }
  Splash& splash() { return splash_; }
  Caustics& caustics() { return caustics_; }
  // Whether an eye at `eye` sees the pool from under the water: inside the pool's walls,
  // between its floor and the rest level.
  static bool eyeUnderwater(const glm::vec3& eye, float size);
  void draw(const FrameView& view, const Scene& scene, GLuint heightTexture,
            const Trajectory& shot, const DrawOptions& options);

  void release();
  // A lost context took every GL object: forget them, then build() again.
  void abandon();

 private:
  std::string buildSkyMap(const FrameView& view);
  void drawSky(const FrameView& view) const;
  void drawSolid(const GpuMesh& mesh, const glm::mat4& model, const glm::vec3& color,
                 int pattern, float shine) const;
  void drawCannon(const Params& params) const;
  void drawBodies(const Scene& scene);
  // The wave lab (render/lab_shapes.h): its obstacles, and each source's rod where it is.
  void drawLab(const Scene& scene);
  void drawProbes(const Scene& scene, float rodRadius);
  // After the water and the sky: the splash, the shot's path, the lines drawn through the water.
  void drawOverlays(const FrameView& view, const Scene& scene, const Trajectory& shot, const DrawOptions& options);
  void drawPoolInterior(const FrameView& view, float size, const WaterLook& look) const;
  // Each kind's parts (body_kinds.h) in GL buffers, built on first use; the imported
  // object's when its version changes.
  struct KindMeshes {
    std::vector<MeshPart> parts;  // colours and surfaces (the meshes are in `gpu`)
    std::vector<std::unique_ptr<GpuMesh>> gpu;
    int version = -1;
  };
  KindMeshes& meshesOf(const Scene& scene, BodyKind kind);
  std::vector<KindMeshes> kindMeshes_;

  GlProgram sky_, skyMapper_, solid_, poolInside_;
  RenderTarget skyMap_;  // RGBA8 latitude-longitude sky, rendered once by build()
  GpuMesh pool_, poolInterior_, barrel_, base_, cheek_;
  GpuMesh labSolids_, labLines_, labRod_, theoryLines_, probeHead_;
  // Every GpuMesh member above, for release() and abandon() (a mesh left out of it outlives its
  // context: the lecture page's figures, which give contexts back, then draw with a dead one).
  std::array<GpuMesh*, 10> fixedMeshes() {
    return {&pool_, &poolInterior_, &barrel_, &base_, &cheek_, &labSolids_, &labLines_, &labRod_, &theoryLines_, &probeHead_};
  }
  std::vector<TheoryLine> theory_;  // what theoryLines_ holds
  int labVersion_ = -1;
  Caustics caustics_;
  GLuint emptyVao_ = 0;
  WaterRenderer water_;
  LineRenderer lines_;
  Splash splash_;
  float poolSize_ = 0.0f;
  FrameView frame_;
};

}  // namespace sumyeon
