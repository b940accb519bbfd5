// water-sim's arguments: the input is argv, split at NUL bytes (at most 32 arguments).
// A parse either fails with one line, or gives a valid, consistent parameter set and
// options inside their ranges.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_common.h"
#include "tools/sim_cli.h"

using namespace sumyeon;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::vector<std::string> args = {"water-sim"};
  std::string current;
  for (size_t i = 0; i < size && args.size() < 33; ++i) {
    if (data[i] == 0) { args.push_back(current); current.clear(); }
    else current.push_back(static_cast<char>(data[i]));
  }
  if (!current.empty() && args.size() < 33) args.push_back(current);
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  SimOptions o;
  std::string error;
  bool ok = parseSimArgs(static_cast<int>(argv.size()), argv.data(), o, error);
  if (!ok) {
    fuzz::require(!error.empty() && error.find('\n') == std::string::npos, "one-line error", error);
    return 0;
  }
  if (o.help) return 0;
  fuzz::requireValid(o.params);
  float half = 0.5f * o.params.size();
  fuzz::require(o.steps >= 0, "steps >= 0", std::to_string(o.steps));
  for (int k : o.pngSteps) fuzz::require(k >= 0 && k <= o.steps, "png-step in [0, steps]", std::to_string(k));
  for (const Dent& d : o.dents)
    fuzz::require(std::fabs(d.x) <= half && std::fabs(d.z) <= half && d.depth >= 0 && d.radius > 0,
                  "dent on the water", std::to_string(d.x));
  for (const Probe& p : o.probes)
    fuzz::require(std::fabs(p.x) <= half && std::fabs(p.z) <= half, "probe on the water", std::to_string(p.x));
  if (o.sphereDrop) fuzz::require(checkSphereDrop(*o.sphereDrop, o.params).empty(), "drop valid",
                                  checkSphereDrop(*o.sphereDrop, o.params));
  fuzz::require(std::fabs(o.fishX) <= half && std::fabs(o.fishZ) <= half, "fish on the water", "");
  // A valid run starts: a few steps of the scene these options describe.
  if (o.params.grid() <= 64 && o.steps > 0) {
    Scene scene(o.params);
    if (o.scenario == Scenario::Cannon) scene.fire();
    if (o.scenario == Scenario::Fish) scene.jumpFish(fishFrom(o.params, o.fishX, o.fishZ, o.fishHeading));
    if (o.sphereDrop) scene.dropSphere(*o.sphereDrop);
    for (const Dent& d : o.dents) scene.addDent(d.x, d.z, d.depth, d.radius);
    for (int i = 0; i < std::min(o.steps, 3); ++i) scene.step();
    std::vector<float> h;
    scene.heights(h);
    for (float v : h) fuzz::require(std::isfinite(v), "finite heights", std::to_string(v));
  }
  return 0;
}
