// JavaScript values <-> core data (see web_values.h).
#include "app/web_values.h"

#include "core/setup.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

using emscripten::val;

namespace sumyeon {
namespace {

val keysOf(const val& object) { return val::global("Object").call<val>("keys", object); }
// The value as text, through web_post.js's sumyeonText (which never throws).
std::string textOf(const val& v) { return val::module_property("sumyeonText")(v).as<std::string>(); }

// weights: [9 numbers], the custom filter's C(i,j) row-major (w00..w22).
std::string applyWeights(Params& params, const val& given) {
  val value = given;
  // From a URL: "c00,c01,...,c22", read as water-sim --weights reads it.
  if (value.typeOf().as<std::string>() == "string") return params.setWeightsText(value.as<std::string>());
  if (!val::global("Array").call<bool>("isArray", value)) {
    std::string type = value.isNull() ? "null" : value.typeOf().as<std::string>();
    std::string what = type == "null" || type == "undefined" ? type
                       : type == "object"                    ? "an object ('" + printable(textOf(value)) + "')"
                                                             : "a " + type + " ('" + printable(textOf(value)) + "')";
    return "weights: " + what + " is not a list of 9 numbers (row-major C(-1,-1) .. C(1,1))";
  }
  int count = value["length"].as<int>();
  std::vector<double> w;
  for (int i = 0; i < count; ++i) {
    val v = value[i];
    if (v.typeOf().as<std::string>() != "number" || std::isnan(v.as<double>()))
      return "weights: weight " + std::to_string(i) + " (" +
             paramSpec(static_cast<ParamId>(static_cast<int>(ParamId::W00) + std::min(i, 8))).name + ") '" +
             printable(textOf(v)) + "' is not a number in [-4, 4]";
    w.push_back(v.as<double>());
  }
  return params.setWeights(w.data(), w.size());
}

std::string applyOne(Params& params, const std::string& key, const val& value) {
  if (key == "weights") return applyWeights(params, value);
  std::string type = value.typeOf().as<std::string>();
  // A no|yes choice (allowUnstable) also takes true and false.
  if (auto id = findParam(key); id && type == "boolean" && paramSpec(*id).choices &&
                                std::string(paramSpec(*id).choices) == "no|yes")
    return params.setText(*id, value.as<bool>() ? "yes" : "no");
  ApiValue v;
  v.type = type;
  if (v.type == "number") v.number = value.as<double>();
  else v.text = textOf(value);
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
  std::vector<double> w;  // the values as set (the filter uses them as floats)
  for (int i = 0; i < 9; ++i) w.push_back(params.value(static_cast<ParamId>(static_cast<int>(ParamId::W00) + i)));
  out.set("weights", val::array(w));
  return out;
}

std::string actionInputOf(const ActionDef& def, const Params& params, const val& values, ActionInput& out) {
  out = ActionInput{};
  if (values.isUndefined() || values.isNull()) return "";
  if (values.typeOf().as<std::string>() != "object") return "options must be an object";
  val keys = keysOf(values);
  int count = keys["length"].as<int>();
  for (int i = 0; i < count; ++i) {
    std::string key = keys[i].as<std::string>();
    val v = values[key];
    std::string type = v.typeOf().as<std::string>();
    if (type == "object" && val::global("Array").call<bool>("isArray", v)) type = "array";
    ApiValue given{type, 0.0, textOf(v)};
    if (def.textArg && key == def.textArg) {
      if (type != "string") return key + ": " + printable(describeApiValue(given)) + " is not a string";
      out.text = v.as<std::string>();
      continue;
    }
    const ActionArg* arg = findArg(def, key);
    if (!arg) return unknownKey(def, key);
    // Not a number: the one formatter's message, with the argument's range.
    if (type != "number") return valueError(arg->spec(params).name, describeApiValue(given), arg->spec(params), Problem::Type);
    out.values.emplace_back(key, v.as<double>());
  }
  return "";
}

val meshReport(const CustomObject& obj) {
  val info = val::object();
  info.set("format", obj.format);
  info.set("triangles", static_cast<double>(obj.triangles));
  info.set("closed", obj.closed);
  info.set("volume", obj.volume);
  info.set("mass", obj.mass);
  info.set("spheres", static_cast<int>(obj.spheres.size()));
  info.set("coverage", obj.quality.coverage);
  info.set("excess", obj.quality.excess);
  val warnings = val::array();
  for (const std::string& w : obj.warnings) warnings.call<void>("push", w);
  info.set("warnings", warnings);
  return info;
}

val specValue(const ParamSpec& s) {
  val spec = val::object();
  spec.set("name", s.name);
  spec.set("unit", s.unit);
  spec.set("min", s.min);
  spec.set("max", s.max);
  spec.set("integer", s.integer);
  spec.set("default", s.def);
  spec.set("range", rangeText(s));
  return spec;
}

val actionSpecsValue(const val& current) {
  Params params;
  if (!current.isUndefined() && !current.isNull()) applyValues(params, current);
  val list = val::array();
  for (const ActionDef& d : allActions()) {
    val row = val::object();
    row.set("name", d.name);
    row.set("help", d.help);
    row.set("helpKo", d.helpKo);
    row.set("text", d.textArg ? val(std::string(d.textArg)) : val::null());
    row.set("flag", d.flag ? val(std::string("--") + d.flag) : val::null());
    row.set("key", d.key ? val(d.key == ' ' ? std::string("Space") : std::string("Key") + char(d.key)) : val::null());
    row.set("button", d.button ? val(std::string(d.button)) : val::null());
    val args = val::array();
    for (const ActionArg& a : d.args) {
      val arg = specValue(a.spec(params));
      arg.set("key", a.name);
      arg.set("help", a.help);
      arg.set("helpKo", a.helpKo);
      args.call<void>("push", arg);
    }
    row.set("args", args);
    list.call<void>("push", row);
  }
  return list;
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
  out.set("stopped", s.stopped);
  out.set("meshLevel", s.meshLevel);
  out.set("meshCells", s.meshCells);
  out.set("floaterLag", s.floaterLag);
  return out;
}

val filterOf(const Params& params) {
  FilterReport r = params.filterReport();
  val out = val::object();
  out.set("kernel", labelValue(params.text(ParamId::Kernel)));
  out.set("dp", r.damping);
  out.set("weights", val::array(std::vector<double>(r.weights.begin(), r.weights.end())));
  out.set("sum", r.sum);
  out.set("symbolMin", r.symbolMin);
  out.set("symbolMax", r.symbolMax);
  out.set("imagMax", r.imagMax);
  out.set("growth", r.growth);
  out.set("growthMode", val::array(std::vector<double>{r.growthKx, r.growthKy}));
  out.set("stable", r.stable);
  out.set("marginal", r.marginal);
  out.set("problem", r.problem);
  out.set("speedAxis", r.speedAxis);
  out.set("speedDiagonal", r.speedDiagonal);
  // Phase and group speeds at a few wavelengths (cells), along the axis and the diagonal.
  val speeds = val::array();
  for (double length : {2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 32.0}) {
    WaveSpeed a = waveSpeed(r.weights, r.damping, length, 0.0);
    WaveSpeed d = waveSpeed(r.weights, r.damping, length, 0.7853981633974483);
    val row = val::object();
    row.set("wavelength", length);
    row.set("axis", a.phase);
    row.set("diagonal", d.phase);
    row.set("groupAxis", a.group);
    row.set("groupDiagonal", d.group);
    speeds.call<void>("push", row);
  }
  out.set("speeds", speeds);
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

val labItemsOf(const std::vector<LabItem>& items, const Params& params) {
  val list = val::array();
  for (const LabItem& it : items) {
    val o = val::object();
    o.set("id", it.id);
    o.set("kind", std::string(labKindName(it.kind)));
    if (it.kind == LabKind::Medium) o.set("shape", std::string(mediumShapeName(it.shape)));
    if (it.kind == LabKind::Source || it.kind == LabKind::LineSource) o.set("wave", std::string(waveformName(it.wave)));
    for (const auto& [key, v] : labItemValues(it)) o.set(key, v);
    if (it.kind == LabKind::Source || it.kind == LabKind::LineSource) o.set("wavelength", sourceWavelength(it.f, params));
    list.call<void>("push", o);
  }
  return list;
}

val setupsValue() {
  val list = val::array();
  for (const GallerySetup& g : setupGallery()) {
    Setup s;
    parseSetup(g.text, s);  // the gallery reads (tests/test_wave_lab.cpp)
    val o = val::object();
    o.set("name", std::string(g.name));
    o.set("title", s.title);
    o.set("titleKo", s.titleKo);
    o.set("about", s.about);
    o.set("aboutKo", s.aboutKo);
    o.set("text", std::string(g.text));
    list.call<void>("push", o);
  }
  return list;
}

val bodiesOf(const std::vector<Body>& bodies) {
  val list = val::array();
  for (const Body& b : bodies) {
    val o = val::object();
    o.set("id", b.id);
    o.set("kind", std::string(kindDef(b.kind).name));
    o.set("x", b.position.x); o.set("y", b.position.y); o.set("z", b.position.z);
    o.set("vx", b.velocity.x); o.set("vy", b.velocity.y); o.set("vz", b.velocity.z);
    o.set("touching", b.touching);
    o.set("contacts", b.contacts);
    o.set("spheres", static_cast<int>(b.spheres.size()));
    o.set("accelFactor", b.accelFactor);
    o.set("motion", std::string(motionName(b.motion)));
    o.set("mass", b.mass);
    if (b.motion == Motion::Float) {
      // Tilt from upright and the heading, in degrees; the quaternion for exact poses.
      glm::mat3 r = b.orientation();
      o.set("tilt", static_cast<float>(std::acos(std::clamp(r[1][1], -1.0f, 1.0f)) * 57.29577951308232));
      o.set("heading", static_cast<float>(std::atan2(r[0][0], r[0][2]) * 57.29577951308232));
      val q = val::array();
      for (float c : {b.attitude.x, b.attitude.y, b.attitude.z, b.attitude.w}) q.call<void>("push", c);
      o.set("attitude", q);
      o.set("waterLevel", b.waterLevel);
      o.set("waterSlopeX", b.waterSlope.x);
      o.set("waterSlopeZ", b.waterSlope.y);
    }
    list.call<void>("push", o);
  }
  return list;
}

val kindsValue() {
  val list = val::array();
  for (const BodyKindDef& d : bodyKinds()) {
    val o = val::object();
    o.set("name", std::string(d.name));
    o.set("label", std::string(d.label));
    o.set("labelKo", std::string(d.labelKo));
    o.set("motion", std::string(motionName(d.motion)));
    o.set("placeable", d.placeable);
    o.set("spheres", static_cast<int>(d.spheres.size()));
    o.set("mass", d.mass);
    o.set("help", std::string(d.help));
    list.call<void>("push", o);
  }
  return list;
}

val presetsValue() {
  val list = val::array();
  for (Scenario sc : {Scenario::Cannon, Scenario::Fish}) {
    Params p;
    applyScenarioPreset(p, sc);
    val values = val::object();
    // Every value the preset names (scenario.h), set or not on the defaults.
    for (const PresetValue& v : scenarioPreset(sc)) {
      const ParamSpec& s = paramSpec(v.id);
      values.set(s.name, s.choices ? labelValue(p.text(v.id)) : val(p.value(v.id)));
    }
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
