// Action overrides (see actions.h).
#include "app/actions.h"

#include <cmath>
#include <cstdio>

namespace sumyeon {
namespace {

// A key that is not a parameter: checked against its spec by the one range check.
std::string inRange(const std::string& key, double v, const ParamSpec& spec) {
  return checkRange(key, v, spec);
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
  // Where the page's fish leaps unless told: the core's action table.
  auto def = [](ActionValue v) { return static_cast<float>(actionSpec(v).def); };
  out = fishFrom(params, def(ActionValue::PageFishX) * params.size(), def(ActionValue::PageFishZ) * params.size(),
                 def(ActionValue::PageFishHeading));
  for (const auto& [key, v] : overrides) {
    std::string e;
    if (key == "x" || key == "z") e = inRange(key, v, worldSpec(key.c_str(), params.size()));
    else if (key == "heading") e = inRange(key, v, actionSpec(ActionValue::FishHeading));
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
  out = DentSpec{};
  double spacing = params.size() / (params.grid() - 1.0);
  out.depth = static_cast<float>(actionSpec(ActionValue::DentDepth).def);
  out.radius = static_cast<float>(dentRadiusSpec("radius", spacing, params.size()).def);
  for (const auto& [key, v] : overrides) {
    std::string e;
    if (key == "x" || key == "z") e = inRange(key, v, worldSpec(key.c_str(), params.size()));
    else if (key == "depth") e = inRange(key, v, actionSpec(ActionValue::DentDepth));
    else if (key == "radius") e = inRange(key, v, dentRadiusSpec("radius", spacing, params.size()));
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
  out = defaultSphereDrop(params);
  for (const auto& [key, v] : overrides) {
    std::optional<ParamSpec> spec = sphereDropSpec(key, params);
    if (!spec) return unknown(key, "x, z, radius, height, density");
    if (std::string e = checkRange(key, v, *spec); !e.empty()) return e;
    float f = static_cast<float>(v);
    if (key == "x") out.x = f;
    if (key == "z") out.z = f;
    if (key == "radius") out.radius = f;
    if (key == "height") out.height = f;
    if (key == "density") out.density = f;
  }
  return checkSphereDrop(out, params);
}

std::string floatWith(const Params& params, const std::string& kind, const Overrides& overrides, FloatSpec& out) {
  out = FloatSpec{};
  const BodyKindDef* def = kindByName(kind);
  if (!def || !def->placeable)
    return "kind: '" + printable(kind) + "' is not a kind that floats; valid kinds: " + placeableKindNames();
  out.kind = def->kind;
  for (const auto& [key, v] : overrides) {
    float f = static_cast<float>(v);
    if (key == "x") out.x = f;
    else if (key == "z") out.z = f;
    else if (key == "heading") out.headingDeg = f;
    else if (key == "height") out.height = f;
    else if (key == "vx") out.velocity.x = f;
    else if (key == "vy") out.velocity.y = f;
    else if (key == "vz") out.velocity.z = f;
    else return unknown(key, "kind, x, z, heading, height, vx, vy, vz");
  }
  return checkFloat(out, params);
}

}  // namespace sumyeon
