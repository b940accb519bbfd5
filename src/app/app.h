// The playground: a Scene on the chosen backend, its renderer, the orbit camera and the
// pointer input, and the snapshot that survives a lost GL context. The native window and the
// web page both drive it through frame().
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "app/backend_choice.h"
#include "app/snapshot_policy.h"
#include "core/line_read.h"
#include "core/mirrored_water.h"
#include "core/scene.h"
#include "render/camera.h"
#include "render/scene_renderer.h"

namespace sumyeon {

class GpuWater;

struct AppStats {
  std::string backend, reason, renderer;
  int grid = 0, steps = 0, bodies = 0, impacts = 0;
  float impactX = 0, impactZ = 0;
  int impactStep = 0;
  double stepMs = 0, simMs = 0, drawMs = 0, frameMs = 0, fps = 0;  // moving averages
  bool paused = false;
  // The water mesh drawn: the level the frame budget asked for (DrawOptions::meshLevel) as
  // WaterRenderer::levelFor allows it, and the cells a side it gives at this grid.
  int meshLevel = 0, meshCells = 0;
  // The floaters' water: the age in steps of the oldest samples a floater moves by (1 on the
  // CPU, the water the last step left; on the GPU they come back through a fence a frame or
  // more late), 0 with no floater.
  int floaterLag = 0;
  std::string stopped;  // Scene::stopped(): an allowed unstable filter's blow-up, "" if none
};

class App {
 public:
  // Needs a current GL ES 3.0 / WebGL2 context; check error() after construction.
  App(const Params& params, const GlCaps& caps);
  ~App();

  const std::string& error() const { return error_; }
  // One displayed frame: `seconds` since the last one goes to the fixed-step clock, then the
  // scene is drawn into a width x height pixel viewport.
  void frame(double seconds, int width, int height);

  const Params& params() const { return scene_->params(); }
  // `next` must be valid (Params::set and checkConsistency); a new backend restarts the water.
  void setParams(const Params& next);
  void fire(const ShotSpec& shot) { scene_->fire(shot); }
  void jumpFish(const FishSpec& fish) { scene_->jumpFish(fish); }
  void drop(const SphereDropSpec& drop) { scene_->dropSphere(drop); }
  // A floater (floatWith() first); its id, or -1 (a mesh floater with no object loaded).
  int addFloater(const FloatSpec& spec) { return scene_->addFloater(spec); }
  Scene& scene() { return *scene_; }
  // "Your own object" (Scene::setCustomObject), kept across the scenes a new backend makes.
  void setCustomObject(Mesh mesh, std::vector<BoundingSphere> spheres, float mass);
  void dent(float x, float z, float depth, float radius);
  // The wave energy that (1)-(2) conserve at Dp = 1 (src/core/README.md, Energy), of the current state.
  double energy();
  void step(int n);
  void setPaused(bool paused) { paused_ = paused; }
  void reset();
  // h[t]; while a lost context holds the GPU water, its last snapshot.
  void heights(std::vector<float>& out);
  // The line read (issue 11, core/line_read.h): a row, a column or a segment's samples of
  // h[t], reading only those vertices (a small gather pass and readback on the GPU). The
  // caller checks the spec (checkLine). While a lost context holds the GPU water: its snapshot.
  std::vector<double> line(const LineSpec& spec);
  // The same without waiting for the GPU: requestLine() asks (false while one is pending),
  // pollLine() gives the samples once they are there (1), 0 while pending, -1 if none asked.
  // On the CPU backend, or with the context lost, the answer is there at once.
  bool requestLine(const LineSpec& spec);
  int pollLine(std::vector<double>& out);
  // Memory the water holds, bytes: the snapshot and its band copy (CPU), the GPU targets.
  // snapshotMs: the time spent taking snapshots (passes, reads, copies) since the playground
  // was made, over `seconds` of it; snapshots: how many completed.
  // snapshotStep: the step the last complete snapshot holds.
  // snapshotSource: "read" (read-backs), "mirror" (a CPU copy that follows every step: its
  // fields count in snapshotBytes, its steps in snapshotMs) or "" (the CPU water needs none).
  struct Memory { double snapshotBytes = 0, gpuBytes = 0, snapshotSeconds = 0, snapshotMs = 0, seconds = 0; int snapshots = 0, snapshotStep = -1;
                  double snapshotWorstMs = 0;  // the most one frame spent on it
                  std::string snapshotSource; };
  Memory memory() const;
  AppStats stats() const;
  const std::vector<Body>& bodies() const { return scene_->bodies(); }
  Trajectory predictedShot() const;
  DrawOptions& drawOptions() { return draw_; }
  // The spray's droplets (a test places one: Splash::addDroplet).
  Splash& splash() { return renderer_.splash(); }
  const OrbitCamera& camera() const { return camera_; }
  void setCamera(double yaw, double pitch, double distance) {
    camera_.place(static_cast<float>(yaw), static_cast<float>(pitch), static_cast<float>(distance));
  }
  // The default view (OrbitCamera::frame): the current shot's landing area, the cannon in view.
  void resetView();
  // Reads the GPU water's state now (a suspended playground gives its context back after).
  void snapshotNow() { snap_.take(); }
  // NOTE: for benchmarks: waits for the GPU (a one-pixel readback) after simulating and
  // after drawing, so the timings split the frame truthfully; it stalls the pipeline.
  void setSyncTiming(bool on) { syncTiming_ = on; }
  // NOTE: for tests: the chunked snapshot's band, in cells (rounded to whole rows; 0: the default).
  void setSnapshotBand(int cells) { snap_.setBand(cells); }
  // The GPU backend's convolution (copy = false) or pass-through copy pass, in ms per pass;
  // -1 on the CPU backend. Leaves the field changed: reset() after.
  double benchmarkPass(bool copy, int iterations);
  double benchmarkMediumPass(int iterations);  // the wave lab's pass, s = 0.5 over half (GpuWater)

  // Pointers in viewport fractions (0..1 from the top-left). A press and release that barely
  // moved is a click: it drops a sphere where it meets the water (returns true).
  void pointerDown(int id, float u, float v);
  void pointerMove(int id, float u, float v);
  bool pointerUp(int id, float u, float v);
  void wheel(float delta);
  bool waterPoint(float u, float v, float& x, float& z) const;

  void contextLost();
  std::string contextRestored();

 private:
  void newScene(const Params& params, std::unique_ptr<WaterBackend> water);
  Mesh customMesh_;
  std::vector<BoundingSphere> customSpheres_;
  float customMass_ = 0.0f;
  void makeScene(const Params& params);
  void fallBackIfGpuFailed(const std::string& when);
  void simulate(double seconds);
  void noteLost();          // the context is gone: with a mirror, the snapshot is its state now
  void collectLine();       // a pending line read's texels, once the GPU has them
  // The line from the snapshot while the context is lost, from the CPU copy where `fromCopy`
  // and there is one, else from the water: no wait.
  std::vector<double> lineNow(const LinePlan& plan, bool fromCopy);
  GLuint heightTexture();
  GLuint intensityTexture();  // the intensity view's sums (0: none yet), and its scale in draw_
  std::vector<double> squares_;
  std::vector<float> squareFloats_;

  GlCaps caps_;
  BackendChoice choice_;
  std::unique_ptr<Scene> scene_;
  GpuWater* gpu_ = nullptr;  // the scene's water when it runs on the GPU
  MirroredWater* mirror_ = nullptr;  // the scene's water when a CPU copy follows the GPU's
  SceneRenderer renderer_;
  OrbitCamera camera_;
  DrawOptions draw_;
  std::string error_;
  SnapshotPolicy snap_;      // the snapshot a lost context restores from (snapshot_policy.h)
  LinePlan linePlan_;
  std::vector<double> lineReady_;
  int lineState_ = -1;      // -1 nothing asked, 0 pending on the GPU, 1 ready in lineReady_
  std::vector<float> upload_;
  struct Pointer { float u, v, startU, startV; };
  std::map<int, Pointer> pointers_;
  bool dragged_ = false, paused_ = false, lost_ = false, syncTiming_ = false;
  bool fellBack_ = false;   // the GPU was asked for but failed: try it again at the next grid
  bool rechoose_ = false;   // a change made while the context was lost: choose the backend again
  int width_ = 1, height_ = 1;
  AppStats stats_;
};

}  // namespace sumyeon
