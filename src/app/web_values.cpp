// JavaScript values <-> core data (see web_values.h).
#include "app/web_values.h"

#include <cstdlib>

using emscripten::val;

namespace sumyeon {
namespace {

val keysOf(const val& object) { return val::global("Object").call<val>("keys", object); }

std::string applyOne(Params& params, const std::string& key, const val& value) {
  ApiValue v;
  v.type = value.typeOf().as<std::string>();
  if (v.type == "number") v.number = value.as<double>();
  else v.text = val::global("String")(value).as<std::string>();
  if (v.type == "object" && val::global("Array").call<bool>("isArray", value)) v.type = "array";
  return setFromApi(params, key, v);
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
    std::string type = v.typeOf().as<std::string>();
    if (type != "number") {
      if (type == "object" && val::global("Array").call<bool>("isArray", v)) type = "array";
      ApiValue given{type, 0.0, val::global("String")(v).as<std::string>()};
      return printable(key) + ": " + printable(describeApiValue(given)) + " is not a number";
    }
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
