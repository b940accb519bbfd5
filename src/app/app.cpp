// The playground's frame, parameters, backend fall-back, line reads and context-loss recovery
// (see app.h); the snapshot a lost context restores from is snapshot_policy.cpp's.
#include "app/app.h"

#include <chrono>
#include <cmath>

#ifdef SUMYEON_HAVE_GPU
#include "gpu/gpu_water.h"
#endif
#ifdef __EMSCRIPTEN__
#include <emscripten/html5_webgl.h>
#endif

namespace sumyeon {
namespace {

using Clock = std::chrono::steady_clock;

#ifdef SUMYEON_HAVE_GPU
constexpr bool kGpuBuilt = true;
#else
constexpr bool kGpuBuilt = false;
#endif
// Waits until the GPU has done everything asked so far. NOTE: not glFinish(), which WebGL
// implementations may return from at once; a one-pixel readback cannot.
void waitForGpu() {
  GLint framebuffer = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  unsigned char pixel[4];
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer));
}

// Whether the current WebGL context is lost now. NOTE: WEBGL_lose_context (or a GPU reset)
// loses it at once, but the page hears of it (contextLost()) only in a later task: a frame
// or a snapshot in between would read zeros from the GPU water and keep them as its state.
bool contextGone() {
#ifdef __EMSCRIPTEN__
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx = emscripten_webgl_get_current_context();
  return ctx > 0 && emscripten_is_webgl_context_lost(ctx);
#else
  return false;
#endif
}

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

void smooth(double& average, double sample) {
  average = average == 0.0 ? sample : 0.9 * average + 0.1 * sample;
}

}  // namespace

App::App(const Params& params, const GlCaps& caps) : caps_(caps) {
  makeScene(params);
  if (caps_.webgl2) error_ = renderer_.build();
  resetView();
  camera_.allowUnderwater(params.value(ParamId::Underwater) == 1);
}

App::~App() = default;

void App::resetView() { camera_.frame(params().size(), predictedShot().landing); }

void App::makeScene(const Params& params) {
  choice_ = chooseBackend(params.backend(), caps_, kGpuBuilt);
  gpu_ = nullptr;
  mirror_ = nullptr;
  fellBack_ = false;
  std::unique_ptr<WaterBackend> water;
#ifdef SUMYEON_HAVE_GPU
  if (choice_.backend == Backend::Gpu) {
    auto precision = choice_.halfFloat ? GpuPrecision::Float16 : GpuPrecision::Float32;
    auto gpu = std::make_unique<GpuWater>(params.grid(), params.size(), precision);
    if (gpu->ok()) {
      gpu_ = gpu.get();
      water = std::move(gpu);
      if (mirrorSnapshot(params.snapshotSource(), caps_.renderer, params.grid())) {
        auto mirrored = std::make_unique<MirroredWater>(std::move(water), params.grid(), params.size());
        mirror_ = mirrored.get();
        water = std::move(mirrored);
      }
    } else {
      choice_ = {Backend::Cpu, false, "cpu: the GPU path failed to start: " + gpu->error()};
      fellBack_ = params.backend() != Backend::Cpu;
    }
  }
#endif
  newScene(params, std::move(water));
  snap_.rest();
}

void App::newScene(const Params& params, std::unique_ptr<WaterBackend> water) {
  std::unique_ptr<Scene> old = std::move(scene_);
  scene_ = std::make_unique<Scene>(params, std::move(water));
  if (old) scene_->copyLabFrom(*old);  // the lab is the scene's setting, as its parameters are
  // NOTE: a frame loop never stalls on the floaters' samples: on the GPU they come a frame late.
  scene_->setSampleWait(false);
  snap_.bind(*scene_, gpu_, mirror_);
  if (!customSpheres_.empty()) scene_->setCustomObject(customMesh_, customSpheres_, customMass_);
}

void App::setCustomObject(Mesh mesh, std::vector<BoundingSphere> spheres, float mass) {
  // NOTE: a copy moved in, not copy-assigned: a vector's copy-assignment keeps the old buffer
  // when the new mesh fits in it, so a large mesh replaced by a small one was never given back.
  Mesh copy = mesh;
  customMesh_ = std::move(copy);
  customSpheres_ = spheres;
  customMass_ = mass;
  scene_->setCustomObject(std::move(mesh), std::move(spheres), mass);
}

void App::setParams(const Params& next) {
  bool newBackend = next.backend() != params().backend();
  bool newGrid = next.grid() != params().grid() || next.size() != params().size();
  bool newSize = next.size() != params().size();
  // NOTE: a new snapshot source (asked for, or auto's across kMirrorMaxGrid) makes the water
  // anew, like a new backend: the copy must follow it from a known state.
  bool newSnapshot = gpu_ && mirrorSnapshot(next.snapshotSource(), caps_.renderer, next.grid()) != (mirror_ != nullptr);
  if (lost_) {
    // NOTE: no GPU object can be made while the context is lost: the water goes on (or waits)
    // on what it has, at the new grid, and the backend is chosen again once it is back.
    scene_->setParams(next);
    if (newBackend || newSnapshot || (gpu_ && newGrid)) rechoose_ = true;
    if (gpu_ && newGrid) snap_.state() = FieldState::atRest(next.grid());
  } else if (newBackend || newSnapshot || (fellBack_ && newGrid)) {
    makeScene(next);  // a new backend, or the GPU tried again after it failed at another grid
  } else {
    scene_->setParams(next);
    fallBackIfGpuFailed("at grid " + std::to_string(next.grid()));
  }
  if (newSize) resetView();
  camera_.allowUnderwater(next.value(ParamId::Underwater) == 1);
}

void App::fallBackIfGpuFailed(const std::string& when) {
#ifdef SUMYEON_HAVE_GPU
  if (!gpu_ || gpu_->ok()) return;
  // A failed allocation or pass: the water continues on the CPU, with the reason shown, and
  // the GPU is tried again at the next change of grid or backend.
  std::string why = gpu_->error();
  Params p = params();
  if (mirror_) mirror_->copyMirror(snap_.state());  // the CPU copy is the freshest state there is
  gpu_ = nullptr;
  mirror_ = nullptr;
  newScene(p, nullptr);
  choice_ = {Backend::Cpu, false, "cpu: the GPU water failed " + when + " (" + why + "); it is tried again at the next grid"};
  fellBack_ = true;
  snap_.forgetStep();
  // NOTE: the CPU water starts from the last snapshot the GPU gave, when it fits.
  if (snap_.state().n == p.grid()) scene_->water().writeState(snap_.state());
#else
  (void)when;
#endif
}

void App::simulate(double seconds) {
  auto t0 = Clock::now();
  int steps = paused_ ? 0 : scene_->advanceFrame(seconds);
  renderer_.splash().update(scene_->bodies(), paused_ ? 0.0f : static_cast<float>(seconds));
  if (syncTiming_) waitForGpu();
  double elapsed = ms(t0, Clock::now());
  smooth(stats_.simMs, elapsed);
  if (steps > 0) smooth(stats_.stepMs, elapsed / steps);
  if (steps > 0) fallBackIfGpuFailed("during a step");
  snap_.afterFrame(steps);
}

void App::noteLost() {
  if (lost_) return;
  lost_ = true;
  // NOTE: the copy never saw the context go: it holds the water as of the last step.
  if (mirror_) snap_.take();
}

void App::frame(double seconds, int width, int height) {
  if (!lost_ && contextGone()) noteLost();  // before its event: nothing is read from it
  // NOTE: with the context lost the GPU water is frozen at its snapshot; CPU water runs on.
  if (lost_ && gpu_) return;
  auto t0 = Clock::now();
#ifdef SUMYEON_HAVE_GPU
  if (gpu_) gpu_->newFrame();
#endif
  // First, before this frame's passes, the reads that wait for an idle GPU.
  snap_.readBand();
  collectLine();
  simulate(seconds);
  if (!caps_.webgl2 || lost_) return;  // nothing to draw with: the water runs, unseen
  auto t1 = Clock::now();
  width_ = std::max(width, 1);
  height_ = std::max(height, 1);
  FrameView view;
  float aspect = static_cast<float>(width_) / static_cast<float>(height_);
  view.view = camera_.view();
  view.projection = camera_.projection(aspect);
  view.viewProj = view.projection * view.view;
  view.eye = camera_.eye();
  view.width = width_;
  view.height = height_;
  draw_.caustics = params().value(ParamId::Caustics) == 1;
  draw_.underwater = params().value(ParamId::Underwater) == 1;
  renderer_.draw(view, *scene_, heightTexture(), predictedShot(), draw_);
#ifdef SUMYEON_HAVE_GPU
  if (gpu_) gpu_->endFrame();
#endif
  if (syncTiming_) waitForGpu();
  auto t2 = Clock::now();
  smooth(stats_.drawMs, ms(t1, t2));
  smooth(stats_.frameMs, ms(t0, t2));
  if (seconds > 0.0) smooth(stats_.fps, 1.0 / seconds);
}

GLuint App::heightTexture() {
#ifdef SUMYEON_HAVE_GPU
  if (gpu_) return gpu_->stateTexture();  // r = h[t], never read back for drawing
#endif
  // NOTE: issue 11: the CPU field is uploaded in place, no copy (4 B a cell less at any grid).
  const float* h = scene_->water().currentData();
  size_t cells = static_cast<size_t>(params().grid()) * params().grid();
  if (h) {
    renderer_.water().uploadHeights(h, cells, params().grid());
  } else {
    scene_->heights(upload_);
    renderer_.water().uploadHeights(upload_, params().grid());
  }
  return renderer_.water().uploadedTexture();
}

void App::step(int n) {
  if (!lost_ && gpu_ && contextGone()) noteLost();
  if (lost_ && gpu_) return;  // the GPU water waits for its context to come back
  for (int i = 0; i < n; ++i) scene_->step();
  snap_.countMirror();
  if (gpu_ && n > 0) snap_.take();
}

void App::heights(std::vector<float>& out) {
  if (lost_ && gpu_) out = snap_.state().current;
  else scene_->heights(out);
}

std::vector<double> App::line(const LineSpec& spec) {
  return lineNow(planLine(spec, params().grid(), params().size()), false);
}

std::vector<double> App::lineNow(const LinePlan& plan, bool fromCopy) {
  std::vector<float> corners;
  if (lost_ && gpu_) {
    cornersFromField(snap_.state().current.data(), snap_.state().n, plan.cells, corners);
  } else if (fromCopy && mirror_) {
    // NOTE: the snapshot's CPU copy answers in place, at once: on a software rasteriser (where
    // the copy runs) every read-back waits for the frames in flight, and the copy holds the
    // GPU's water to float32 rounding.
    cornersFromField(mirror_->mirror().currentData(), params().grid(), plan.cells, corners);
  } else {
    scene_->water().readCorners(plan.cells, corners);
  }
  return finishLine(plan, corners);
}

bool App::requestLine(const LineSpec& spec) {
  if (lineState_ == 0) return false;
  linePlan_ = planLine(spec, params().grid(), params().size());
#ifdef SUMYEON_HAVE_GPU
  if (gpu_ && !lost_ && !mirror_) {
    if (!gpu_->requestCorners(linePlan_.cells)) return false;
    lineState_ = 0;
    return true;
  }
#endif
  lineReady_ = lineNow(linePlan_, true);  // the async line from the copy; line() reads the GPU
  lineState_ = 1;
  return true;
}

void App::collectLine() {
#ifdef SUMYEON_HAVE_GPU
  if (lineState_ == 0) {
    std::vector<float> corners;
    int r = gpu_ && !lost_ ? gpu_->pollCorners(corners) : -1;
    if (r == 0) return;
    if (r < 0) { lineState_ = -1; return; }  // the backend changed or the context went
    lineReady_ = finishLine(linePlan_, corners);
    lineState_ = 1;
  }
#endif
}

int App::pollLine(std::vector<double>& out) {
  // NOTE: App::frame() collects a pending line at its start, when the GPU has nothing queued;
  // here (after a frame, in the same task) a fence cannot have passed since, so this reads only
  // where no frame runs (tests driving the backend directly).
  collectLine();
  if (lineState_ == 0) return 0;
  if (lineState_ != 1) return -1;
  out.swap(lineReady_);
  lineState_ = -1;
  return 1;
}

App::Memory App::memory() const {
  Memory m;
  m.snapshotBytes = snap_.bytes();
  if (mirror_) m.snapshotBytes += static_cast<double>(mirror_->mirror().heapBytes());
  m.snapshotSource = !gpu_ ? "" : mirror_ ? "mirror" : "read";
#ifdef SUMYEON_HAVE_GPU
  if (gpu_) m.gpuBytes = static_cast<double>(gpu_->targetBytes());
#endif
  m.snapshotSeconds = snap_.interval();
  m.snapshotMs = snap_.spentMs();
  m.snapshots = snap_.count();
  m.snapshotStep = snap_.step();
  m.snapshotWorstMs = snap_.worstMs();
  m.seconds = snap_.seconds();
  return m;
}

void App::dent(float x, float z, float depth, float radius) {
  if (!lost_ && gpu_ && contextGone()) noteLost();
  if (lost_ && gpu_) return;
  scene_->addDent(x, z, depth, radius);
  if (gpu_) snap_.take();
}

double App::energy() {
  FieldState s = (lost_ && gpu_) ? snap_.state() : scene_->water().readState();
  if (s.n < 2) return 0.0;
  return waveEnergy(s.current, s.previous, s.n, params().kernel());
}

void App::reset() {
  scene_->reset();
  renderer_.splash().clear();
  snap_.rest();
}

AppStats App::stats() const {
  AppStats s = stats_;
  s.backend = choice_.backend == Backend::Gpu ? (choice_.halfFloat ? "gpu-half" : "gpu") : "cpu";
  s.reason = choice_.reason;
  s.renderer = caps_.renderer;
  s.grid = params().grid();
  s.steps = scene_->steps();
  s.bodies = static_cast<int>(scene_->bodies().size());
  s.impacts = scene_->impacts();
  s.impactX = scene_->lastImpact().x;
  s.impactZ = scene_->lastImpact().z;
  s.impactStep = scene_->lastImpact().step;
  s.paused = paused_;
  s.stopped = scene_->stopped();
  s.meshLevel = WaterRenderer::levelFor(params().grid(), params().size(),
                                        static_cast<float>(params().value(ParamId::Radius)), draw_.meshLevel);
  s.meshCells = WaterRenderer::meshCellsFor(params().grid(), s.meshLevel);
  for (const Body& b : scene_->bodies())
    if (b.motion == Motion::Float) s.floaterLag = std::max(s.floaterLag, b.sampleAge);
  return s;
}

Trajectory App::predictedShot() const {
  return predictShot(shotFrom(params()), params().size(), params().dt());
}

double App::benchmarkPass(bool copy, int iterations) {
#ifdef SUMYEON_HAVE_GPU
  if (gpu_ && !lost_) return gpu_->benchmarkPass(copy, iterations);
#endif
  (void)copy;
  (void)iterations;
  return -1.0;
}

void App::contextLost() { noteLost(); }

std::string App::contextRestored() {
  renderer_.abandon();
#ifdef SUMYEON_HAVE_GPU
  if (gpu_) {
    gpu_->abandonGlObjects();
    // The water goes on from the last snapshot; the bodies never left the core. A rebuild
    // that fails leaves gpu_ not ok(): the fall-back below takes the water to the CPU.
    // NOTE: a chunked snapshot cut short by the loss (grids above kSeparateSnapshotGrid in
    // snapshot_policy.cpp) holds rows of two times: the water restarts at rest instead.
    snap_.cancel();
    if (gpu_->rebuild() && snap_.restorable(params().grid())) gpu_->writeState(snap_.state());
  }
#endif
  lost_ = false;
  if (rechoose_) {
    // A backend or grid change made while the context was lost: choose again now.
    rechoose_ = false;
    makeScene(params());
  }
  std::string e = renderer_.build();
  fallBackIfGpuFailed("after the context came back");
  return e;
}

}  // namespace sumyeon
