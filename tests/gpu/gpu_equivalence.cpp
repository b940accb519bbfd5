// CPU against GPU on one scenario (see gpu_equivalence.h).
#include "gpu_equivalence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "gpu/gpu_water.h"

namespace sumyeon {
namespace {

void startBodies(Scene& scene, Scenario s) {
  if (s == Scenario::Cannon) scene.fire();
  else if (s == Scenario::Fish) scene.jumpFish(fishFrom(scene.params(), 0.0f, 0.0f, 0.0f));
  else scene.addDent(0.0f, 0.0f, 0.2f, 1.0f);
}

void sample(Scene& cpu, Scene& gpu, EquivalenceResult& r) {
  std::vector<float> hc, hg;
  cpu.heights(hc);
  gpu.heights(hg);
  double peak = 0.0, diff = 0.0;
  for (size_t i = 0; i < hc.size() && i < hg.size(); ++i) {
    peak = std::max(peak, static_cast<double>(std::fabs(hc[i])));
    diff = std::max(diff, std::fabs(static_cast<double>(hc[i]) - hg[i]));
  }
  r.peak = std::max(r.peak, peak);
  r.maxAbsDiff = std::max(r.maxAbsDiff, diff);
  if (peak > 0.0) r.relative = std::max(r.relative, diff / peak);
}

}  // namespace

EquivalenceResult compareBackends(const Params& params, Scenario scenario, int steps, int every,
                                  GpuPrecision precision) {
  EquivalenceResult r;
  auto water = std::make_unique<GpuWater>(params.grid(), params.size(), precision);
  if (!water->ok()) { r.error = water->error(); return r; }
  Scene cpu(params, std::make_unique<CpuWater>(params.grid(), params.size()));
  Scene gpu(params, std::move(water));
  startBodies(cpu, scenario);
  startBodies(gpu, scenario);
  every = std::max(every, 1);
  for (int k = 1; k <= steps; ++k) {
    cpu.step();
    gpu.step();
    if (k % every == 0 || k == steps) sample(cpu, gpu, r);
  }
  if (!cpu.history().empty() && cpu.history()[0].firstImpact)
    r.impactStep = cpu.history()[0].firstImpact->step;
  return r;
}

std::string toJson(const EquivalenceResult& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "{\"maxAbsDiff\":%.9g,\"peak\":%.9g,\"relative\":%.9g,\"impactStep\":%d,\"error\":\"",
                r.maxAbsDiff, r.peak, r.relative, r.impactStep);
  std::string out = buf;
  for (char c : r.error)  // keep the JSON valid: no quotes, backslashes or control characters
    out += (c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20) ? ' ' : c;
  return out + "\"}";
}

}  // namespace sumyeon
