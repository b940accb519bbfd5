// water-sim's command line: every flag, its parsing and its range checks.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/bodies.h"
#include "core/custom_object.h"
#include "core/params.h"
#include "core/scene.h"
#include "core/setup.h"

namespace sumyeon {

struct Dent {
  float x, z, depth, radius;
};
struct Probe {
  float x, z;
};

struct SimOptions {
  Params params;
  Scenario scenario = Scenario::None;
  int steps = 0;
  std::vector<Dent> dents;         // --drop
  std::vector<Probe> probes;       // --probe
  std::optional<SphereDropSpec> sphereDrop;  // --drop-sphere
  std::vector<FloatSpec> floats;   // --float KIND,X,Z[,HEADING] (repeatable)
  std::string mesh;                // --mesh FILE: "your own object" (kind mesh)
  // --mesh-size M: its largest extent, metres; --mesh-density D: kg/m^3 (below 1000 floats);
  // --mesh-spheres N: its fitted sphere set. Defaults and ranges: CustomObjectOptions' specs.
  float meshSize = static_cast<float>(CustomObjectOptions{}.size);
  float meshDensity = static_cast<float>(CustomObjectOptions{}.density);
  int meshSpheres = CustomObjectOptions{}.spheres;
  float fishX = 0.0f, fishZ = 0.0f, fishHeading = 0.0f;
  std::string csv, out, png;
  std::vector<int> pngSteps;
  bool hash = false, json = false, help = false, version = false;
  bool filterReport = false;  // --filter-report
  // The wave lab: --wall, --slits, --block, --disc, --medium, --source, --line-source
  // (key=value, repeatable), checked, in the order given.
  std::vector<LabItem> labItems;
  std::optional<Setup> setup;  // --setup NAME|FILE: its parameters are the base, its actions run first
  std::string intensity;      // --intensity FILE: the mean of h^2, raw float32 like --out
  int intensityFrom = 0;      // --intensity-from STEP: from the step after this one
};

// Parses argv into options. On a bad argument returns false with a one-line message that
// names the flag and its valid range.
bool parseSimArgs(int argc, const char* const* argv, SimOptions& options, std::string& error);
std::string simUsage();
// Where --png writes the image of step k ("fig.png" -> "fig-step40.png" when --png-step).
std::string pngPathFor(const std::string& base, int step, bool perStep);

}  // namespace sumyeon
