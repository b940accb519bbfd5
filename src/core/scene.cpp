// The scene's fixed step (see scene.h).
#include "core/scene.h"

#include <algorithm>
#include <cmath>

#include "core/det_math.h"

namespace sumyeon {

ImprintOptions imprintOptionsFrom(const Params& p) {
  ImprintOptions o;
  o.form = p.afForm();
  o.kernel = p.kernel();
  o.softness = p.softness();
  o.keepVolume = p.keepVolume();
  return o;
}

void applyScenarioPreset(Params& p, Scenario s) {
  switch (s) {
    case Scenario::None:
    case Scenario::Drop: break;
    case Scenario::Cannon:
      p.set(ParamId::AccelFactor, 0.0);
      p.set(ParamId::Damping, 0.95);
      break;
    case Scenario::Fish:
      p.set(ParamId::AccelFactor, -0.3);
      p.set(ParamId::Damping, 0.90);
      break;
  }
}

const char* scenarioName(Scenario s) {
  switch (s) {
    case Scenario::Drop: return "drop";
    case Scenario::Cannon: return "cannon";
    case Scenario::Fish: return "fish";
    case Scenario::None: return "none";
  }
  return "none";
}

Scene::Scene(const Params& params, std::unique_ptr<WaterBackend> backend)
    : params_(params),
      water_(backend ? std::move(backend) : std::make_unique<CpuWater>(params.grid(), params.size())),
      clock_(params.dt(), params.stepsPerFrame()) {
  water_->reset(params_.grid(), params_.size());
}

void Scene::step() {
  StepPlan plan;
  float spacing = params_.size() / static_cast<float>(params_.grid() - 1);
  // Bodies record impacts by the number this step will have once done (CSV rows, --png-step).
  for (Body& b : bodies_) advanceBody(b, params_.dt(), params_, spacing, steps_ + 1, plan);
  limitImprints(plan.imprints);
  water_->capture(plan.captures);   // Table 1, step 1
  water_->imprint(plan.imprints, imprintOptionsFrom(params_));   // steps 3-6
  water_->convolve(stepOptionsFrom(params_));  // step 8
  for (const Body& b : bodies_) history_[static_cast<size_t>(b.id)] = b;
  bodies_.erase(std::remove_if(bodies_.begin(), bodies_.end(), [](const Body& b) { return !b.alive; }),
                bodies_.end());
  ++steps_;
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
  if (reclock) clock_ = FixedClock(params_.dt(), params_.stepsPerFrame());
  if (resize) reset();
}

void Scene::reset() {
  water_->reset(params_.grid(), params_.size());
  bodies_.clear();
  history_.clear();
  clock_.reset();
  steps_ = 0;
  nextId_ = 0;
}

int Scene::addBody(Body body) {
  body.id = nextId_++;
  bodies_.push_back(body);
  history_.push_back(body);
  return body.id;
}

int Scene::fire(const ShotSpec& shot) { return addBody(makeShell(shot, params_.size())); }
int Scene::jumpFish(const FishSpec& fish) { return addBody(makeFish(fish)); }
int Scene::dropSphere(const SphereDropSpec& drop) { return addBody(makeSphereDrop(drop)); }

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
  return -0.5f * params_.size() + static_cast<float>(index) * params_.size() /
                                      static_cast<float>(params_.grid() - 1);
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
