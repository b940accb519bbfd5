// JavaScript values <-> core data (see web_values.h).
#include "app/web_values.h"

#include <cstdlib>

using emscripten::val;

namespace sumyeon {
namespace {

val keysOf(const val& object) { return val::global("Object").call<val>("keys", object); }

std::string knownNames() {
  std::string all;
  for (const ParamSpec& s : allParamSpecs()) all += (all.empty() ? "" : ", ") + std::string(s.name);
  return all;
}

std::string applyOne(Params& params, const std::string& key, const val& value) {
  auto id = findParam(key);
  if (!id || key != paramSpec(*id).name) return "'" + key + "' is not a parameter; parameters: " + knownNames();
  std::string type = value.typeOf().as<std::string>();
  if (type == "number") return params.set(*id, value.as<double>());
  if (type == "string") return params.setText(*id, value.as<std::string>());
  std::string text = val::global("String")(value).as<std::string>();
  return paramError(paramSpec(*id), text, false);
}

// A choice label that reads as a number (the kernel's "4" and "8") goes out as a number.
val labelValue(const std::string& label) {
  char* end = nullptr;
  double v = std::strtod(label.c_str(), &end);
  if (!label.empty() && *end == '\0') return val(v);
  return val(label);
}

}  // namespace

std::string applyValues(Params& params, const val& values) {
  if (values.isUndefined() || values.isNull()) return "";
  Params next = params;
  val keys = keysOf(values);
  int count = keys["length"].as<int>();
  for (int i = 0; i < count; ++i) {
    std::string key = keys[i].as<std::string>();
    if (std::string e = applyOne(next, key, values[key]); !e.empty()) return e;
  }
  if (std::string e = next.checkConsistency(); !e.empty()) return e;
  params = next;
  return "";
}

std::string checkValue(std::string key, val value) {
  Params params;
  return applyOne(params, key, value);
}

std::string checkValues(val values) {
  Params params;
  return applyValues(params, values);
}

val valuesOf(const Params& params) {
  val out = val::object();
  for (const ParamSpec& s : allParamSpecs())
    out.set(s.name, s.choices ? labelValue(params.text(s.id)) : val(params.value(s.id)));
  return out;
}

std::string overridesOf(const val& values, Overrides& out) {
  out.clear();
  if (values.isUndefined() || values.isNull()) return "";
  if (values.typeOf().as<std::string>() != "object") return "options must be an object";
  val keys = keysOf(values);
  int count = keys["length"].as<int>();
  for (int i = 0; i < count; ++i) {
    std::string key = keys[i].as<std::string>();
    val v = values[key];
    if (v.typeOf().as<std::string>() != "number")
      return key + ": '" + val::global("String")(v).as<std::string>() + "' is not a number";
    out.emplace_back(key, v.as<double>());
  }
  return "";
}

val statsOf(const AppStats& s) {
  val out = val::object();
  out.set("backend", s.backend);
  out.set("reason", s.reason);
  out.set("renderer", s.renderer);
  out.set("grid", s.grid);
  out.set("steps", s.steps);
  out.set("bodies", s.bodies);
  out.set("stepMs", s.stepMs);
  out.set("simMs", s.simMs);
  out.set("drawMs", s.drawMs);
  out.set("frameMs", s.frameMs);
  out.set("fps", s.fps);
  out.set("paused", s.paused);
  out.set("impacts", s.impacts);
  if (s.impacts > 0) {
    val impact = val::object();
    impact.set("x", s.impactX);
    impact.set("z", s.impactZ);
    impact.set("step", s.impactStep);
    out.set("lastImpact", impact);
  } else {
    out.set("lastImpact", val::null());
  }
  return out;
}

val cameraOf(const OrbitCamera& c) {
  val out = val::object();
  out.set("yaw", c.yaw);
  out.set("pitch", c.pitch);
  out.set("distance", c.distance);
  return out;
}

val shotLineOf(const Trajectory& shot, const Params& params) {
  val out = val::object();
  glm::vec3 pivot = cannonPivot(params.size());
  out.set("start", val::array(std::vector<float>{pivot.x, pivot.y, pivot.z}));
  if (shot.landing) {
    val landing = val::object();
    landing.set("x", shot.landing->x);
    landing.set("z", shot.landing->z);
    out.set("landing", landing);
  } else {
    out.set("landing", val::null());
  }
  return out;
}

val bodiesOf(const std::vector<Body>& bodies) {
  val list = val::array();
  for (const Body& b : bodies) {
    val o = val::object();
    o.set("id", b.id);
    const char* kind = "sphere";
    switch (b.kind) {
      case BodyKind::Shell: kind = "shell"; break;
      case BodyKind::Fish: kind = "fish"; break;
      case BodyKind::Sphere: kind = "sphere"; break;
    }
    o.set("kind", std::string(kind));
    o.set("x", b.position.x); o.set("y", b.position.y); o.set("z", b.position.z);
    o.set("vx", b.velocity.x); o.set("vy", b.velocity.y); o.set("vz", b.velocity.z);
    o.set("touching", b.touching);
    o.set("contacts", b.contacts);
    o.set("spheres", static_cast<int>(b.spheres.size()));
    o.set("accelFactor", b.accelFactor);
    list.call<void>("push", o);
  }
  return list;
}

val presetsValue() {
  val list = val::array();
  const Params defaults;
  for (Scenario sc : {Scenario::Cannon, Scenario::Fish}) {
    Params p;
    applyScenarioPreset(p, sc);
    val values = val::object();
    for (const ParamSpec& s : allParamSpecs())
      if (p.value(s.id) != defaults.value(s.id)) values.set(s.name, s.choices ? labelValue(p.text(s.id)) : val(p.value(s.id)));
    values.set("afMode", val(std::string("fixed")));  // the paper's values are fixed AF
    val preset = val::object();
    preset.set("name", std::string(scenarioName(sc)));
    preset.set("values", values);
    list.call<void>("push", preset);
  }
  return list;
}

val paramSpecsValue() {
  val list = val::array();
  for (const ParamSpec& s : allParamSpecs()) {
    val spec = val::object();
    spec.set("name", s.name);
    spec.set("unit", s.unit);
    spec.set("min", s.min);
    spec.set("max", s.max);
    spec.set("integer", s.integer);
    spec.set("help", s.help);
    Params defaults;
    spec.set("default", s.choices ? labelValue(defaults.text(s.id)) : val(s.def));
    spec.set("choices", s.choices ? val::global("String")(val(s.choices)).call<val>("split", std::string("|"))
                                  : val::null());
    spec.set("range", rangeText(s));
    list.call<void>("push", spec);
  }
  return list;
}

}  // namespace sumyeon
