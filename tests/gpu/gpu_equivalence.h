// The equivalence check of issue 4 for the native GPU tests (test-only: not in the shipped
// libraries): the same Params and bodies on a CpuWater scene and a GpuWater scene, h[t]
// compared. The browser suite checks the same cases through the JavaScript API.
#pragma once

#include <string>

#include "core/params.h"
#include "core/scene.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

struct EquivalenceResult {
  double maxAbsDiff = 0.0;  // largest |h_cpu - h_gpu| over the sampled steps, metres
  double peak = 0.0;        // largest |h_cpu| over the sampled steps, metres
  double relative = 0.0;    // largest per-sample maxAbsDiff / peak of that sample
  int impactStep = -1;      // the body's first contact (Table 1, step 1); -1: none
  std::string error;        // "" or why the GPU side could not run
};

// Needs a current GL ES 3.0 / WebGL2 context. Runs `steps` fixed steps of the scenario's
// body (Cannon: the configured shot; Fish: a leap at the centre; None: a cosine dent),
// sampling every `every` steps. The pass criterion of issue 4: relative <= 1e-5.
EquivalenceResult compareBackends(const Params& params, Scenario scenario, int steps,
                                  int every = 20, GpuPrecision precision = GpuPrecision::Float32);
std::string toJson(const EquivalenceResult& result);

}  // namespace sumyeon
