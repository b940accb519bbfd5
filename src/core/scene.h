// The simulated world: the water (on some backend), the bodies, the parameters, and the
// fixed step that runs Table 1 of the paper. Every front end (water-sim, the native window,
// the web page) drives the water through this one class.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/bodies.h"
#include "core/fixed_clock.h"
#include "core/params.h"
#include "core/probes.h"
#include "core/water_backend.h"
#include "core/wave_lab.h"

namespace sumyeon {

enum class Scenario { None, Drop, Cannon, Fish, Float };
// Every scenario, in the order the tools list them (scenarioName gives each one's name).
constexpr Scenario kScenarios[] = {Scenario::None, Scenario::Drop, Scenario::Cannon, Scenario::Fish, Scenario::Float};

// At most this many bodies live at once: a new one retires the oldest (200,000 fire() calls
// must not make one step take seconds); and at most this many capture discs act a step.
constexpr int kMaxBodies = 48;
constexpr int kMaxCaptures = 64;
// The paper's presets (section V): cannon AF 0, Dp 0.95; fish AF -0.3, Dp 0.90; both with
// AF fixed (the paper's AF is a given number). scenarioPreset() lists every value a preset
// names (none for None, Drop and Float), whatever the defaults are, so a preset applied after
// another (or after any values) leaves exactly the paper's values; applyScenarioPreset() sets
// them, and the web API's presets() hands the same list out.
struct PresetValue {
  ParamId id;
  const char* text;  // as Params::setText takes it: a decimal, or a choice's label
};
const std::vector<PresetValue>& scenarioPreset(Scenario scenario);
void applyScenarioPreset(Params& params, Scenario scenario);
const char* scenarioName(Scenario scenario);
// The imprint's choices (equation (3)'s form, the soft edge, the rim) from the parameters.
ImprintOptions imprintOptionsFrom(const Params& params);

class Scene {
 public:
  explicit Scene(const Params& params, std::unique_ptr<WaterBackend> backend = nullptr);

  // Table 1, one fixed step: bodies (steps 1-7), then the convolution (step 8).
  void step();
  // Feeds a display frame's duration to the fixed-step clock; returns the steps taken.
  int advanceFrame(double seconds);

  // Replaces the parameters (they must be valid). A new grid or size resets the water.
  void setParams(const Params& params);
  void reset();  // water to rest, bodies gone, clock at zero

  int fire(const ShotSpec& shot);
  int fire() { return fire(shotFrom(params_)); }
  int jumpFish(const FishSpec& fish);
  int dropSphere(const SphereDropSpec& drop);
  // A floating body (checkFloat() first). BodyKind::Mesh takes the imported object's sphere
  // set and mass (setCustomObject); -1 when there is none.
  int addFloater(const FloatSpec& spec);
  // "Your own object": its drawn mesh (body frame, centre of mass at the origin), its sphere
  // set and its mass; customVersion() changes with each one, for renderers' caches.
  void setCustomObject(Mesh mesh, std::vector<BoundingSphere> spheres, float mass);
  bool hasCustomObject() const { return !customSpheres_.empty(); }
  const Mesh& customMesh() const { return customMesh_; }
  int customVersion() const { return customVersion_; }
  // Whether a step waits for the floaters' water samples (default) or, not ready, uses the
  // last ones (the page's frame loop on the GPU: never stall; see WaterBackend).
  void setSampleWait(bool wait) { sampleWait_ = wait; }
  // Steps whose floaters went on with older samples (their answer was not ready).
  int lateSamples() const { return lateSamples_; }
  // Any body (tests, tools); returns its id. removeBody() takes it out before the next step.
  int addBody(Body body);
  void removeBody(int id);
  // A smooth cosine dent of depth `depth` and radius `radius` (metres) at (x, z), in both
  // time levels so it starts from rest.
  void addDent(float x, float z, float depth, float radius);

  // The wave lab (wave_lab.h): walls, media and sources, kept through reset() and a new grid
  // (they are in metres). addLabItem() checks the item (checkLabItem) and returns its id, or
  // -1 with the message in *error; removeLabItem() and moveLabItem() say whether the id was
  // there; a move shifts every point of the item by (dx, dz) metres and is checked again.
  int addLabItem(LabItem item, std::string* error = nullptr);
  bool removeLabItem(int id);
  std::string moveLabItem(int id, double dx, double dz);
  void clearLab();
  // Another scene's lab and probes, ids and all, the probes' recording emptied (a new backend
  // keeps them: App::newScene).
  void copyLabFrom(const Scene& other);
  const std::vector<LabItem>& lab() const { return lab_; }
  const LabField& labField() const { return labField_; }
  // Changes whenever an item is added, moved or removed (for renderers' caches).
  int labVersion() const { return labVersion_; }

  // Probes (probes.h): points whose height every step records, the last kProbeWindow steps.
  // Kept through reset() (its recording emptied: time starts again) and clearLab(); a new
  // grid or size plans them again. addProbe() returns the id, or -1 with *error set.
  int addProbe(double x, double z, std::string* error = nullptr);
  bool removeProbe(int id);
  void clearProbes() { probes_.clear(); }
  const std::vector<ProbePoint>& probes() const { return probes_.probes(); }
  // The recording as it is now (wait: the GPU's rows still in flight read first, blocking).
  const ProbeRecorder& probeLog(bool wait = false);
  const ProbeRecorder& probeRecorder() const { return probes_; }  // as it is, nothing taken
  // The time-averaged intensity (core/intensity.h): the mean of h[t]^2 per cell over the
  // steps after step `from` (-1: now; else now or a later step; an earlier one is refused:
  // "" or the message). Starting again restarts the mean; reset() and a new grid start it
  // again from step 0. intensity() gives the n * n mean (zeros before a step was counted,
  // empty when not started) and how many steps it holds.
  std::string startIntensity(int from = -1);
  bool intensityOn() const { return intensityOn_; }
  int intensityFrom() const { return intensityFrom_; }
  int intensitySteps() const { return intensityOn_ ? water_->squareSteps() : 0; }
  int intensity(std::vector<float>& mean);

  const Params& params() const { return params_; }
  const std::vector<Body>& bodies() const { return bodies_; }  // alive ones, by id order
  const Body* body(int id) const;
  int steps() const { return steps_; }
  // An unstable filter run on purpose (allowUnstable) is stopped once the water's peak passes
  // kBlowUpLimit, before any value overflows: then step() does nothing until reset(), and
  // this says when, how high, and the growth measured against the predicted one ("" if not).
  const std::string& stopped() const { return stopped_; }
  // Any run (a stable filter too) is watched for a runaway: on the CPU backend the field is
  // scanned in place after every step in which a body imprints (only an imprint adds energy to
  // a stable filter) and every kGuardSteps steps; a peak past kBlowUpLimit or a value that is
  // not finite stops it the same way (equation (3)'s rejected forms push, share and offset at
  // AF near +-1 with Dp 1 feed energy in faster than it leaves). Front ends on the GPU backend
  // pass their own snapshots to checkRunaway().
  static constexpr int kGuardSteps = 64;
  void checkRunaway(const std::vector<float>& heights);
  void stopRunaway(float peak, bool finite);
  static constexpr float kBlowUpLimit = 1e4f;  // metres (a half-float target holds 65504)
  double time() const { return steps_ * params_.dt(); }
  WaterBackend& water() { return *water_; }
  void heights(std::vector<float>& out) { water_->readHeights(out); }
  // World position of vertex (col, row) and back.
  float worldOf(int index) const;
  // Bodies ever created (gone ones included), for reports.
  const std::vector<Body>& history() const { return history_; }
  // Bodies that have touched the water so far, and the latest first touch (step 0: none).
  int impacts() const { return impacts_; }
  const Impact& lastImpact() const { return lastImpact_; }

 private:

  Params params_;
  std::unique_ptr<WaterBackend> water_;
  FixedClock clock_;
  std::vector<Body> bodies_;
  std::vector<Body> history_;
  int steps_ = 0;
  int nextId_ = 0;
  int impacts_ = 0;
  Impact lastImpact_{0.0f, 0.0f, 0};
  // The blow-up watch (only for a filter the stability check finds growing).
  void watchFilter();
  void checkBlowUp();
  FilterReport report_;
  bool watch_ = false;
  std::vector<float> peaks_;  // |h| peak after each watched step
  std::vector<float> scratch_;
  std::string stopped_;
  // The floaters' water samples: the ids of the request in flight (empty: none), in order.
  void takeFloaterSamples();
  void requestFloaterSamples();
  std::vector<int> sampleIds_;
  std::vector<glm::vec2> samplePoints_;
  std::vector<float> sampleValues_;
  bool sampleWait_ = true;
  int lateSamples_ = 0;
  int sampleStep_ = 0;  // steps_ when the request in flight read the water
  ProbeRecorder probes_;
  std::vector<LabItem> lab_;
  LabField labField_;
  std::vector<SourceDrive> drives_;
  int nextLabId_ = 0;
  int labVersion_ = 0;
  void rasterize();
  // The lab's stone (wave_lab.h kWallTop): a floater that would enter it is put back where
  // it was, its horizontal velocity reversed at half speed; any other body that comes down on
  // it stops there, resting on its top; and no imprint is made over a wall (no crater on stone).
  // Whether it put a floater back.
  bool meetWalls(Body& body, const glm::vec3& before);
  void dropImprintsOnWalls(StepPlan& plan) const;
  bool intensityOn_ = false;
  int intensityFrom_ = 0;
  std::vector<double> squares_;
  Mesh customMesh_;
  std::vector<BoundingSphere> customSpheres_;
  float customMass_ = 0.0f;
  int customVersion_ = 0;
};

}  // namespace sumyeon
