// The playground's one-off actions with optional overrides (fire a shot, make the fish jump,
// drop a sphere), validated like parameters: a message naming the key and its range, or "".
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/bodies.h"
#include "core/params.h"

namespace sumyeon {

using Overrides = std::vector<std::pair<std::string, double>>;

// Keys: elevation, azimuth, force, radius, density (the parameters of the same names).
std::string shotWith(const Params& params, const Overrides& overrides, ShotSpec& out);
// Keys: x, z (metres, on the water), heading (degrees from +z toward +x), speed, angle.
std::string fishWith(const Params& params, const Overrides& overrides, FishSpec& out);
// Keys: x, z (metres, on the water), radius (m), height (m above rest), density.
std::string dropWith(const Params& params, const Overrides& overrides, SphereDropSpec& out);

// A floating body of kind `kind` (a placeable kind's name: buoy|boat|duck|mesh). Keys: x, z
// (metres, on the water; default 0), heading (degrees), height (the centre of mass above the
// rest level; default: at its draft), vx, vy, vz (m/s, a throw).
std::string floatWith(const Params& params, const std::string& kind, const Overrides& overrides, FloatSpec& out);

// A smooth cosine dent started from rest (the CLI's --drop): keys x, z (m, on the water),
// depth and radius (m; the ranges of water-sim's --drop, from the core's action table).
// Unset keys take their spec's default (depth 0.2 m, radius 0.5 m).
struct DentSpec {
  float x = 0.0f, z = 0.0f, depth = 0.0f, radius = 0.0f;
};
std::string dentWith(const Params& params, const Overrides& overrides, DentSpec& out);

}  // namespace sumyeon
