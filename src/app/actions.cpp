// Action overrides (see actions.h).
#include "app/actions.h"

#include <cmath>
#include <cstdio>

namespace sumyeon {
namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A key that is not a parameter: checked against [lo, hi] here.
std::string inRange(const std::string& key, double v, double lo, double hi, const char* unit) {
  if (v >= lo && v <= hi) return "";  // NOTE: false for NaN, so NaN is refused
  return key + ": '" + number(v) + "' is out of range [" + number(lo) + ", " + number(hi) + "] " + unit;
}

std::string unknown(const std::string& key, const char* known) {
  return "'" + key + "' is not a known key; known: " + known;
}

// Applies `key` as the parameter `name` on a copy, so the range check is the parameter's own.
std::string asParam(Params& copy, const char* name, double v) {
  return copy.set(*findParam(name), v);
}

}  // namespace

std::string shotWith(const Params& params, const Overrides& overrides, ShotSpec& out) {
  Params copy = params;
  for (const auto& [key, v] : overrides) {
    bool known = key == "elevation" || key == "azimuth" || key == "force" || key == "radius" ||
                 key == "density";
    if (!known) return unknown(key, "elevation, azimuth, force, radius, density");
    if (std::string e = asParam(copy, key.c_str(), v); !e.empty()) return e;
  }
  out = shotFrom(copy);
  return "";
}

std::string fishWith(const Params& params, const Overrides& overrides, FishSpec& out) {
  Params copy = params;
  float half = 0.5f * params.size();
  out = fishFrom(params, kFishDefaultX * params.size(), kFishDefaultZ * params.size(), kFishDefaultHeading);
  for (const auto& [key, v] : overrides) {
    std::string e;
    if (key == "x" || key == "z") e = inRange(key, v, -half, half, "m");
    else if (key == "heading") e = inRange(key, v, -360, 360, "deg");
    else if (key == "speed") e = asParam(copy, "fishSpeed", v);
    else if (key == "angle") e = asParam(copy, "fishAngle", v);
    else return unknown(key, "x, z, heading, speed, angle");
    if (!e.empty()) return key == "speed" || key == "angle" ? key + " (" + e + ")" : e;
    float f = static_cast<float>(v);
    if (key == "x") out.x = f;
    if (key == "z") out.z = f;
    if (key == "heading") out.headingDeg = f;
  }
  FishSpec tuned = fishFrom(copy, out.x, out.z, out.headingDeg);
  out = tuned;
  return "";
}

std::string dentWith(const Params& params, const Overrides& overrides, DentSpec& out) {
  float half = 0.5f * params.size();
  out = DentSpec{};
  for (const auto& [key, v] : overrides) {
    std::string e;
    if (key == "x" || key == "z") e = inRange(key, v, -half, half, "m");
    else if (key == "depth") e = inRange(key, v, -2.0, 2.0, "m");
    else if (key == "radius") e = inRange(key, v, 0.02, 5.0, "m");
    else return unknown(key, "x, z, depth, radius");
    if (!e.empty()) return e;
    float f = static_cast<float>(v);
    if (key == "x") out.x = f;
    if (key == "z") out.z = f;
    if (key == "depth") out.depth = f;
    if (key == "radius") out.radius = f;
  }
  return "";
}

std::string dropWith(const Params& params, const Overrides& overrides, SphereDropSpec& out) {
  float half = 0.5f * params.size();
  out = {0.0f, 0.0f, kDropDefaultRadius, kDropDefaultHeight,
         static_cast<float>(params.shellDensity())};
  for (const auto& [key, v] : overrides) {
    std::string e;
    if (key == "x" || key == "z") e = inRange(key, v, -half, half, "m");
    else if (key == "radius") e = inRange(key, v, 0.05, 1.0, "m");
    else if (key == "height") e = inRange(key, v, 0.0, 50.0, "m");
    else if (key == "density") e = inRange(key, v, 100, 20000, "kg/m^3");
    else return unknown(key, "x, z, radius, height, density");
    if (!e.empty()) return e;
    float f = static_cast<float>(v);
    if (key == "x") out.x = f;
    if (key == "z") out.z = f;
    if (key == "radius") out.radius = f;
    if (key == "height") out.height = f;
    if (key == "density") out.density = f;
  }
  return "";
}

}  // namespace sumyeon
