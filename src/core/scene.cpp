// The scene's fixed step (see scene.h).
#include "core/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/det_math.h"
#include "core/grid_coords.h"

namespace sumyeon {

ImprintOptions imprintOptionsFrom(const Params& p) {
  ImprintOptions o;
  o.form = p.afForm();
  o.kernel = p.kernel();
  o.weights = p.filterWeights();
  o.softness = p.softness();
  o.keepVolume = p.keepVolume();
  return o;
}

const std::vector<PresetValue>& scenarioPreset(Scenario s) {
  static const std::vector<PresetValue> kNone;
  static const std::vector<PresetValue> kCannon = {
      {ParamId::AccelFactor, "0"}, {ParamId::Damping, "0.95"}, {ParamId::AfMode, "fixed"}};
  static const std::vector<PresetValue> kFish = {
      {ParamId::AccelFactor, "-0.3"}, {ParamId::Damping, "0.90"}, {ParamId::AfMode, "fixed"}};
  switch (s) {
    case Scenario::Cannon: return kCannon;
    case Scenario::Fish: return kFish;
    case Scenario::None:
    case Scenario::Drop:
    case Scenario::Float: break;
  }
  return kNone;
}

void applyScenarioPreset(Params& p, Scenario s) {
  // NOTE: every text is in its range (test ScenarioPresets.*), so no set can fail.
  for (const PresetValue& v : scenarioPreset(s)) p.setText(v.id, v.text);
}

const char* scenarioName(Scenario s) {
  switch (s) {
    case Scenario::Drop: return "drop";
    case Scenario::Cannon: return "cannon";
    case Scenario::Fish: return "fish";
    case Scenario::Float: return "float";
    case Scenario::None: return "none";
  }
  return "none";
}

Scene::Scene(const Params& params, std::unique_ptr<WaterBackend> backend)
    : params_(params),
      water_(backend ? std::move(backend) : std::make_unique<CpuWater>(params.grid(), params.size())),
      clock_(params.dt(), params.stepsPerFrame()) {
  water_->reset(params_.grid(), params_.size());
  probes_.replan(params_.grid(), params_.size());
  watchFilter();
}

void Scene::watchFilter() {
  report_ = params_.filterReport();
  watch_ = !report_.stable;
}

void Scene::checkBlowUp() {
  water_->readHeights(scratch_);
  float peak = 0.0f;
  bool finite = true;
  for (float v : scratch_) {
    if (!std::isfinite(v)) finite = false;
    peak = std::max(peak, std::fabs(v));
  }
  peaks_.push_back(peak);
  if (finite && peak <= kBlowUpLimit) return;
  // The measured growth per step over the last ten steps (or as many as there were).
  size_t m = std::min<size_t>(10, peaks_.size() - 1);
  double measured = 0.0;
  if (m > 0 && peaks_[peaks_.size() - 1 - m] > 0.0f)
    measured = std::pow(static_cast<double>(peak) / peaks_[peaks_.size() - 1 - m], 1.0 / static_cast<double>(m));
  char buf[160];
  std::snprintf(buf, sizeof buf, "stopped at step %d: the peak |h| reached %.3g m; it grew by %.4f per step over the last %d steps (predicted %.4f): ",
                steps_, static_cast<double>(peak), measured, static_cast<int>(m), report_.growth);
  stopped_ = buf + report_.problem;
}

void Scene::checkRunaway(const std::vector<float>& h) {
  if (!stopped_.empty()) return;
  float peak = 0.0f;
  bool finite = true;
  for (float v : h) {
    if (!std::isfinite(v)) finite = false;
    else peak = std::max(peak, std::fabs(v));
  }
  if (finite && peak <= kBlowUpLimit) return;
  stopRunaway(peak, finite);
}

void Scene::stopRunaway(float peak, bool finite) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "stopped at step %d: the water ran away (peak |h| %.3g m%s); reset() to go on "
                "(afForm %s at AF %.2f, Dp %.3f)", steps_, static_cast<double>(peak), finite ? "" : ", values not finite",
                params_.text(ParamId::AfForm).c_str(), static_cast<double>(params_.accelFactor()),
                static_cast<double>(params_.damping()));
  stopped_ = buf;
}

void Scene::requestFloaterSamples() {
  sampleIds_.clear();
  samplePoints_.clear();
  for (const Body& b : bodies_)
    if (b.motion == Motion::Float) {
      sampleIds_.push_back(b.id);
      ringPoints(b, params_, samplePoints_);
    }
  if (!sampleIds_.empty()) water_->requestSamples(samplePoints_);
  sampleStep_ = steps_;
}

void Scene::takeFloaterSamples() {
  bool floaters = false;
  for (const Body& b : bodies_) floaters = floaters || b.motion == Motion::Float;
  if (!floaters) { sampleIds_.clear(); return; }
  if (sampleIds_.empty()) requestFloaterSamples();  // the first step of the first floater
  if (!water_->takeSamples(sampleValues_, sampleWait_) ||
      sampleValues_.size() != sampleIds_.size() * kRingSamples) {
    ++lateSamples_;  // not ready: the floaters go on with their last plane
    // A request that is gone (a lost and restored context dropped it) is asked anew; one on
    // its way is waited for (asking again would throw away its copy).
    if (!water_->samplesInFlight()) sampleIds_.clear();
    return;
  }
  size_t k = 0;
  for (Body& b : bodies_) {
    while (k < sampleIds_.size() && sampleIds_[k] < b.id) ++k;
    if (k < sampleIds_.size() && sampleIds_[k] == b.id)
      setWaterSamples(b, &sampleValues_[k * kRingSamples], params_, steps_ - sampleStep_);
  }
  sampleIds_.clear();
}

void Scene::step() {
  if (!stopped_.empty()) return;
  takeFloaterSamples();  // the water around each floater, as the last step left it
  StepPlan plan;
  float spacing = gridSpacing(params_.size(), params_.grid());
  // Bodies record impacts by the number this step will have once done (CSV rows, --png-step).
  for (Body& b : bodies_) {
    bool before = b.firstImpact.has_value();
    glm::vec3 was = b.position;
    size_t pressed = plan.displacements.size();
    advanceBody(b, params_.dt(), params_, spacing, steps_ + 1, plan);
    if (!labField_.wall.empty() && meetWalls(b, was) && plan.displacements.size() > pressed) {
      plan.displacements.resize(pressed);  // it presses where it was put back, not in the stone
      appendDisplacements(b, plan.displacements);
    }
    if (!before && b.firstImpact) { ++impacts_; lastImpact_ = *b.firstImpact; }
  }
  if (!labField_.wall.empty()) dropImprintsOnWalls(plan);
  limitImprints(plan.imprints);
  if (plan.captures.size() > static_cast<size_t>(kMaxCaptures)) plan.captures.resize(kMaxCaptures);
  water_->capture(plan.captures);   // Table 1, step 1
  water_->imprint(plan.imprints, imprintOptionsFrom(params_));   // steps 3-6
  StepOptions options = stepOptionsFrom(params_);
  if (!lab_.empty()) {  // the wave lab: its field, and its sources at the new level's time
    drives_ = sourceDrives(lab_, (steps_ + 1) * static_cast<double>(params_.dt()), params_.grid(), params_.size());
    options.lab = &labField_;
    options.drives = &drives_;
  }
  // The floaters' pressure (float_pressure.h): equation (2) runs on the departure h - D.
  const float softness = params_.softness();
  if (!plan.displacements.empty()) water_->displace(plan.displacements, -1.0f, softness);
  water_->convolve(options);  // step 8
  if (!plan.displacements.empty()) water_->displace(plan.displacements, 1.0f, softness);
  if (intensityOn_ && steps_ + 1 > intensityFrom_) water_->addSquares();  // the intensity's h^2
  for (const Body& b : bodies_) history_[static_cast<size_t>(b.id)] = b;
  bodies_.erase(std::remove_if(bodies_.begin(), bodies_.end(), [](const Body& b) { return !b.alive; }),
                bodies_.end());
  ++steps_;
  probes_.record(*water_, steps_);
  if (sampleIds_.empty()) requestFloaterSamples();  // for the next step, of this step's water
  if (watch_) checkBlowUp();
  else if (!plan.imprints.empty() || steps_ % kGuardSteps == 0) {
    float peak = water_->peakAbs();  // -1 on the GPU: its front end checks its snapshots
    if (peak > kBlowUpLimit || std::isinf(peak)) stopRunaway(std::isinf(peak) ? 0.0f : peak, !std::isinf(peak));
  }
}

int Scene::advanceFrame(double seconds) {
  int n = clock_.advance(seconds);
  for (int i = 0; i < n; ++i) step();
  return n;
}

void Scene::setParams(const Params& next) {
  bool resize = next.grid() != params_.grid() || next.size() != params_.size();
  bool reclock = next.dt() != params_.dt() || next.stepsPerFrame() != params_.stepsPerFrame();
  params_ = next;
  watchFilter();
  if (reclock) clock_ = FixedClock(params_.dt(), params_.stepsPerFrame());
  if (resize) reset();
  if (resize && !lab_.empty()) rasterize();
}

void Scene::reset() {
  water_->reset(params_.grid(), params_.size());
  bodies_.clear();
  history_.clear();
  clock_.reset();
  steps_ = 0;
  nextId_ = 0;
  impacts_ = 0;
  lastImpact_ = Impact{0.0f, 0.0f, 0};
  peaks_.clear();
  stopped_.clear();
  sampleIds_.clear();
  lateSamples_ = 0;
  probes_.replan(params_.grid(), params_.size());
  probes_.forget();
  water_->clearSquares();
  intensityFrom_ = 0;
}

int Scene::addProbe(double x, double z, std::string* error) {
  std::string e;
  int id = probes_.add(x, z, e);
  if (error) *error = e;
  return id;
}

bool Scene::removeProbe(int id) { return probes_.remove(id); }

const ProbeRecorder& Scene::probeLog(bool wait) {
  probes_.collect(*water_, wait);
  return probes_;
}

std::string Scene::startIntensity(int from) {
  if (from >= 0 && from < steps_)
    return "from: step " + std::to_string(from) + " has passed (the water is at step " + std::to_string(steps_) +
           "); give -1 (now) or a step from " + std::to_string(steps_);
  intensityOn_ = true;
  intensityFrom_ = from < 0 ? steps_ : from;
  water_->clearSquares();
  return "";
}

int Scene::intensity(std::vector<float>& mean) {
  mean.clear();
  if (!intensityOn_) return 0;
  int count = water_->squareSteps();
  size_t cells = static_cast<size_t>(params_.grid()) * params_.grid();
  mean.assign(cells, 0.0f);
  if (count <= 0) return 0;
  water_->readSquares(squares_);
  for (size_t i = 0; i < cells && i < squares_.size(); ++i) mean[i] = static_cast<float>(squares_[i] / count);
  return count;
}

void Scene::rasterize() {
  labField_ = rasterizeLab(lab_, params_.grid(), params_.size());
  ++labVersion_;
}

bool Scene::meetWalls(Body& b, const glm::vec3& before) {
  const float size = params_.size();
  bool floats = b.motion == Motion::Float;
  for (size_t i = 0; i < b.spheres.size() && b.alive; ++i) {
    glm::vec3 c = b.sphereCentre(i);
    float r = b.spheres[i].radius;
    if (!floats && c.y - r > kWallTop) continue;  // still above the stone
    bool hit = wallAt(labField_, size, c.x, c.z);
    for (int k = 0; k < 8 && !hit; ++k) {
      double a = det::kPi * k / 4.0;
      hit = wallAt(labField_, size, c.x + r * static_cast<float>(det::cos(a)), c.z + r * static_cast<float>(det::sin(a)));
    }
    if (!hit) continue;
    if (floats) {
      b.position.x = before.x;
      b.position.z = before.z;
      b.velocity.x *= -0.5f;
      b.velocity.z *= -0.5f;
      return true;
    }
    // It lands on the stone and stays there, resting on its top.
    b.position.y += kWallTop - (c.y - r);
    b.velocity = glm::vec3(0.0f);
    b.spin = glm::vec3(0.0f);
    return false;
  }
  return false;
}

void Scene::dropImprintsOnWalls(StepPlan& plan) const {
  auto onWall = [&](const Imprint& m) { return wallAt(labField_, params_.size(), m.x, m.z); };
  plan.imprints.erase(std::remove_if(plan.imprints.begin(), plan.imprints.end(), onWall), plan.imprints.end());
}

void Scene::copyLabFrom(const Scene& other) {
  lab_ = other.lab_;
  nextLabId_ = other.nextLabId_;
  rasterize();
  probes_ = other.probes_;
  probes_.forget();  // a new water starts again at step 0
  probes_.replan(params_.grid(), params_.size());
}

int Scene::addLabItem(LabItem item, std::string* error) {
  std::string e = checkLabItem(item, params_);
  // NOTE: the cpu and gpu backends (and the mirror of the gpu) run the lab, to the same bits;
  // only a backend without it (a test's stand-in) is refused.
  if (e.empty() && !water_->supportsLab())
    e = std::string("the wave lab runs on the cpu and gpu backends; this water is on ") + water_->name();
  if (e.empty() && lab_.size() >= static_cast<size_t>(kMaxLabItems))
    e = "the lab holds at most " + std::to_string(kMaxLabItems) + " items; remove one first";
  bool source = item.kind == LabKind::Source || item.kind == LabKind::LineSource;
  if (e.empty() && source) {
    int sources = 0;
    for (const LabItem& it : lab_) sources += it.kind == LabKind::Source || it.kind == LabKind::LineSource;
    if (sources >= kMaxSources) e = "at most " + std::to_string(kMaxSources) + " sources at once; remove one first";
  }
  if (!e.empty()) {
    if (error) *error = std::string(labKindName(item.kind)) + " " + e;
    return -1;
  }
  item.id = nextLabId_++;
  lab_.push_back(item);
  if (!source) rasterize();
  else ++labVersion_;
  return item.id;
}

bool Scene::removeLabItem(int id) {
  auto it = std::find_if(lab_.begin(), lab_.end(), [id](const LabItem& i) { return i.id == id; });
  if (it == lab_.end()) return false;
  lab_.erase(it);
  rasterize();
  return true;
}

std::string Scene::moveLabItem(int id, double dx, double dz) {
  auto it = std::find_if(lab_.begin(), lab_.end(), [id](const LabItem& i) { return i.id == id; });
  if (it == lab_.end()) return "id: " + std::to_string(id) + " is not an item of the lab";
  LabItem moved = *it;
  moved.x0 += dx, moved.x1 += dx, moved.x2 += dx;
  moved.z0 += dz, moved.z1 += dz, moved.z2 += dz;
  if (std::string e = checkLabItem(moved, params_); !e.empty()) return std::string(labKindName(moved.kind)) + " " + e;
  *it = moved;
  rasterize();
  return "";
}

void Scene::clearLab() {
  lab_.clear();
  labField_ = LabField{};
  drives_.clear();
  ++labVersion_;
}

int Scene::addBody(Body body) {
  body.id = nextId_++;
  if (bodies_.size() >= static_cast<size_t>(kMaxBodies)) {
    // The oldest retires (it stays in history() as it was).
    history_[static_cast<size_t>(bodies_.front().id)].alive = false;
    bodies_.erase(bodies_.begin());
  }
  bodies_.push_back(body);
  history_.push_back(body);
  return body.id;
}

int Scene::fire(const ShotSpec& shot) { return addBody(makeShell(shot, params_.size())); }
int Scene::jumpFish(const FishSpec& fish) { return addBody(makeFish(fish)); }
int Scene::dropSphere(const SphereDropSpec& drop) { return addBody(makeSphereDrop(drop)); }

int Scene::addFloater(const FloatSpec& spec) {
  if (spec.kind != BodyKind::Mesh) return addBody(makeFloater(spec));
  if (customSpheres_.empty()) return -1;
  Body b = makeFloater(spec, customSpheres_, customMass_);
  return addBody(b);
}

void Scene::setCustomObject(Mesh mesh, std::vector<BoundingSphere> spheres, float mass) {
  customMesh_ = std::move(mesh);
  customSpheres_ = std::move(spheres);
  customMass_ = mass;
  ++customVersion_;
}

void Scene::removeBody(int id) {
  bodies_.erase(std::remove_if(bodies_.begin(), bodies_.end(), [id](const Body& b) { return b.id == id; }),
                bodies_.end());
}

const Body* Scene::body(int id) const {
  for (const Body& b : bodies_)
    if (b.id == id) return &b;
  return nullptr;
}

float Scene::worldOf(int index) const {
  return vertexAt(index, params_.size(), gridSpacing(params_.size(), params_.grid()));
}

void Scene::addDent(float x, float z, float depth, float radius) {
  FieldState s = water_->readState();
  int n = s.n;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      float dx = worldOf(col) - x, dz = worldOf(row) - z;
      float d2 = dx * dx + dz * dz;
      if (!(d2 < radius * radius)) continue;
      float d = std::sqrt(d2);
      float shape = 0.5f * (1.0f + static_cast<float>(det::cos(det::kPi * d / radius)));
      size_t i = static_cast<size_t>(row) * n + col;
      s.current[i] -= depth * shape;
      s.previous[i] -= depth * shape;
    }
  water_->writeState(s);
}

}  // namespace sumyeon
