// The action table and its checks (see action_table.h).
#include "core/action_table.h"

#include <cmath>

namespace sumyeon {
namespace {

using P = ParamId;
using A = ActionValue;

ParamSpec renamed(ParamSpec spec, const char* name) {
  spec.name = name;
  return spec;
}
double spacingOf(const Params& p) { return p.size() / (p.grid() - 1.0); }
ParamSpec integerSpec(const char* name, double def, double lo, double hi) {
  return ParamSpec{P::Count, name, name, "", def, lo, hi, true, nullptr, ""};
}

// ---- the scene functions, one an action ----
ActionResult runFire(ActionHost& host, const Params& params, const ActionInput& in) {
  ShotSpec shot;
  ActionResult r{shotWith(params, in.values, shot)};
  if (r.error.empty()) r.id = host.fire(shot);
  return r;
}
ActionResult runFish(ActionHost& host, const Params& params, const ActionInput& in) {
  FishSpec fish;
  ActionResult r{fishWith(params, in.values, fish)};
  if (r.error.empty()) r.id = host.jumpFish(fish);
  return r;
}
ActionResult runDrop(ActionHost& host, const Params& params, const ActionInput& in) {
  SphereDropSpec drop;
  ActionResult r{dropWith(params, in.values, drop)};
  if (r.error.empty()) r.id = host.dropSphere(drop);
  return r;
}
ActionResult runDent(ActionHost& host, const Params& params, const ActionInput& in) {
  DentSpec dent;
  ActionResult r{dentWith(params, in.values, dent)};
  if (r.error.empty()) host.addDent(dent);
  return r;
}
ActionResult runAdd(ActionHost& host, const Params& params, const ActionInput& in) {
  FloatSpec spec;
  ActionResult r{floatWith(params, in.text.empty() ? "buoy" : in.text, in.values, spec)};
  if (!r.error.empty()) return r;
  r.id = host.addFloater(spec);
  if (r.id < 0) r.error = "kind: 'mesh' needs an object: load a mesh file first (loadMesh)";
  return r;
}
ActionResult runStep(ActionHost& host, const Params& params, const ActionInput& in) {
  const ActionDef& def = *findAction("step");
  ActionResult r{checkActionValues(def, params, in.values)};
  if (r.error.empty()) host.step(static_cast<int>(actionValue(def, params, in.values, "n")));
  return r;
}
ActionResult runLine(ActionHost& host, const Params& params, const ActionInput& in) {
  LineSpec spec;
  ActionResult r{lineWith(params, in.values, spec)};
  if (r.error.empty()) r.samples = host.line(spec);
  return r;
}
ActionResult runLoadMesh(ActionHost& host, const Params& params, const ActionInput& in) {
  const ActionDef& def = *findAction("loadMesh");
  ActionResult r{checkActionValues(def, params, in.values)};
  if (!r.error.empty()) return r;
  CustomObjectOptions o;
  o.size = actionValue(def, params, in.values, "size");
  o.density = actionValue(def, params, in.values, "density");
  o.spheres = static_cast<int>(actionValue(def, params, in.values, "spheres"));
  r.error = host.loadMesh(in.bytes, in.text.empty() ? "mesh" : in.text, o);
  return r;
}

// ---- the arguments' specs ----
ParamSpec worldX(const Params& p) { return worldSpec("x", p.size()); }
ParamSpec worldZ(const Params& p) { return worldSpec("z", p.size()); }
ParamSpec fishX(const Params& p) {
  ParamSpec s = worldSpec("x", p.size());
  s.def = actionSpec(A::PageFishX).def * p.size();
  return s;
}
ParamSpec fishZ(const Params& p) {
  ParamSpec s = worldSpec("z", p.size());
  s.def = actionSpec(A::PageFishZ).def * p.size();
  return s;
}
ParamSpec param(const Params& p, P id) {
  ParamSpec s = paramSpec(id);
  s.def = p.value(id);  // the current value is what an unset key gives
  return s;
}
ParamSpec velocity(const char* axis) { return renamed(actionSpec(A::FloatVelocity), axis); }
ParamSpec lineIndex(const char* name, const Params& p) { return integerSpec(name, 0, 0, p.grid() - 1); }
ParamSpec lineEnd(const char* name, const Params& p) {
  ParamSpec s = worldSpec(name, p.size());
  s.min = -1e300;  // a segment may leave the square: its points there read NaN
  s.max = 1e300;
  return s;
}

const char* const kXHelp = "metres east of the centre, on the water";
const char* const kXHelpKo = "수면 위, 중심에서 동쪽으로 (m)";
const char* const kZHelp = "metres south of the centre, on the water";
const char* const kZHelpKo = "수면 위, 중심에서 남쪽으로 (m)";

}  // namespace

// name, help, helpKo, args {name, spec, help, helpKo}, text argument, water-sim flag, the
// flag's values, their names in its messages, its form, the arguments with flags of their own,
// window key, panel button, scene function.
// room-check: table
const std::vector<ActionDef>& allActions() {
  static const std::vector<ActionDef> table = {
      {"fire", "fires a shell from the cannon (the launch parameters, or those given)",
       "대포에서 포탄을 쏩니다 (발사 매개변수 또는 주어진 값)",
       {{"elevation", [](const Params& p) { return param(p, P::Elevation); }, "launch angle above the horizon", "수평선 위 발사각"},
        {"azimuth", [](const Params& p) { return param(p, P::Azimuth); }, "steering angle from +z toward +x", "+z에서 +x 쪽 방위각"},
        {"force", [](const Params& p) { return param(p, P::Force); }, "launch impulse (v0 = force / mass)", "발사 충격량"},
        {"radius", [](const Params& p) { return param(p, P::Radius); }, "the shell's radius", "포탄 반지름"},
        {"density", [](const Params& p) { return param(p, P::Density); }, "the shell's density", "포탄 밀도"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, ' ', "fire", runFire},
      {"jumpFish", "the fish leaps out of the water and dives back", "물고기가 물 밖으로 뛰어올랐다가 다시 들어갑니다",
       {{"x", fishX, kXHelp, kXHelpKo},
        {"z", fishZ, kZHelp, kZHelpKo},
        {"heading", [](const Params&) { return actionSpec(A::PageFishHeading); }, "leap direction from +z toward +x", "+z에서 +x 쪽 도약 방향"},
        {"speed", [](const Params& p) { return renamed(param(p, P::FishSpeed), "speed"); }, "leap speed", "도약 속력"},
        {"angle", [](const Params& p) { return renamed(param(p, P::FishAngle), "angle"); }, "leap angle above the horizon", "수평선 위 도약각"}},
       nullptr, "fish", "x,z", "x,z", "X,Z (metres)", "heading", 'F', "fish", runFish},
      {"drop", "drops a sphere onto the water", "물 위로 구를 떨어뜨립니다",
       {{"x", worldX, kXHelp, kXHelpKo},
        {"z", worldZ, kZHelp, kZHelpKo},
        {"radius", [](const Params& p) { return *sphereDropSpec("radius", p); }, "the sphere's radius", "구의 반지름"},
        {"height", [](const Params& p) { return *sphereDropSpec("height", p); }, "its centre's start above the rest level", "정지 수면 위 시작 높이"},
        {"density", [](const Params& p) { ParamSpec s = *sphereDropSpec("density", p); s.def = p.shellDensity(); return s; },
         "its density", "구의 밀도"}},
       nullptr, "drop-sphere", "x,z,radius,height", "x,z,radius,height", "X,Z,R,H (metres)", nullptr, 0, nullptr, runDrop},
      {"dent", "a smooth cosine dent in the water, started from rest", "정지 상태에서 시작하는 매끄러운 코사인 움푹 팬 곳",
       {{"x", worldX, kXHelp, kXHelpKo},
        {"z", worldZ, kZHelp, kZHelpKo},
        {"depth", [](const Params&) { return renamed(actionSpec(A::DentDepth), "depth"); }, "the dent's depth", "움푹 팬 깊이"},
        {"radius", [](const Params& p) { return dentRadiusSpec("radius", spacingOf(p), p.size()); },
         "the dent's radius (at least one cell)", "반지름 (최소 한 칸)"}},
       nullptr, "drop", "x,z,depth,radius", "x,z,depth A,radius R", "X,Z,A,R (metres)", nullptr, 0, nullptr, runDent},
      {"add", "places a floating body (kind buoy, boat, duck or mesh)", "떠 있는 물체를 놓습니다 (부표, 배, 오리, 메시)",
       {{"x", worldX, kXHelp, kXHelpKo},
        {"z", worldZ, kZHelp, kZHelpKo},
        {"heading", [](const Params&) { return actionSpec(A::FloatHeading); }, "heading from +z toward +x", "+z에서 +x 쪽 방향"},
        {"height", [](const Params&) { return actionSpec(A::FloatHeight); },
         "centre of mass above the rest level (default: at its draft)", "정지 수면 위 질량 중심 높이 (기본: 흘수)"},
        {"vx", [](const Params&) { return velocity("vx"); }, "a throw's velocity, x", "던지는 속도 x"},
        {"vy", [](const Params&) { return velocity("vy"); }, "a throw's velocity, y", "던지는 속도 y"},
        {"vz", [](const Params&) { return velocity("vz"); }, "a throw's velocity, z", "던지는 속도 z"}},
       "kind", "float", "x,z,heading", "x,z,heading", "KIND,X,Z[,HEADING] (metres, degrees)", nullptr, 'O', "place", runAdd},
      {"loadMesh", "your own object from a mesh file (OBJ, STL, glTF, GLB)", "메시 파일로 만든 나만의 물체 (OBJ, STL, glTF, GLB)",
       {{"size", [](const Params&) { return meshSizeSpec(); }, "largest extent", "가장 긴 길이"},
        {"density", [](const Params&) { return meshDensitySpec(); }, "density (below 1000 it floats)", "밀도 (1000 미만이면 뜸)"},
        {"spheres", [](const Params&) { return sphereCountSpec(); }, "its fitted bounding spheres", "맞춘 경계 구의 수"}},
       "name", "mesh", nullptr, nullptr, "FILE", "size,density,spheres", 0, nullptr, runLoadMesh},
      {"step", "runs fixed steps now, paused or not", "일시정지 여부와 관계없이 고정 스텝을 실행합니다",
       {{"n", [](const Params&) { return integerSpec("step", 1, 0, 100000); }, "how many steps", "스텝 수"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 'N', "step", runStep},
      {"line", "one line of the water's heights: {row}, {column} or {x0, z0, x1, z1, samples}",
       "수면 높이의 한 줄: {row}, {column} 또는 {x0, z0, x1, z1, samples}",
       {{"row", [](const Params& p) { return lineIndex("row", p); }, "a row (z index)", "행 (z 번호)"},
        {"column", [](const Params& p) { return lineIndex("column", p); }, "a column (x index)", "열 (x 번호)"},
        {"x0", [](const Params& p) { return lineEnd("x0", p); }, "segment start x", "선분 시작 x"},
        {"z0", [](const Params& p) { return lineEnd("z0", p); }, "segment start z", "선분 시작 z"},
        {"x1", [](const Params& p) { return lineEnd("x1", p); }, "segment end x", "선분 끝 x"},
        {"z1", [](const Params& p) { return lineEnd("z1", p); }, "segment end z", "선분 끝 z"},
        {"samples", [](const Params&) { return integerSpec("samples", 2, 1, kMaxLineSamples); },
         "points on the segment, both ends included", "선분 위 점의 수 (양 끝 포함)"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runLine},
  };
  return table;
}

const ActionDef* findAction(std::string_view name) {
  for (const ActionDef& d : allActions())
    if (name == d.name) return &d;
  return nullptr;
}

const ActionArg* findArg(const ActionDef& def, std::string_view key) {
  for (const ActionArg& a : def.args)
    if (key == a.name) return &a;
  return nullptr;
}

std::string unknownKey(const ActionDef& def, std::string_view key) {
  std::string known;
  if (def.textArg) known = def.textArg;
  for (const ActionArg& a : def.args) known += (known.empty() ? "" : ", ") + std::string(a.name);
  return "'" + printable(key) + "' is not a known key; known: " + known;
}

std::string checkActionValue(const ActionDef& def, const Params& params, std::string_view key, double v,
                             std::string_view who) {
  const ActionArg* arg = findArg(def, key);
  ParamSpec spec = arg->spec(params);
  return checkRange(who.empty() ? std::string_view(spec.name) : who, v, spec);
}

std::string checkActionValues(const ActionDef& def, const Params& params, const ActionValues& values) {
  for (const auto& [key, v] : values) {
    if (!findArg(def, key)) return unknownKey(def, key);
    if (std::string e = checkActionValue(def, params, key, v, ""); !e.empty()) return e;
  }
  return "";
}

double actionValue(const ActionDef& def, const Params& params, const ActionValues& values, std::string_view key) {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return findArg(def, key)->spec(params).def;
}

ActionResult runAction(std::string_view name, ActionHost& host, const Params& params, const ActionInput& input) {
  const ActionDef* def = findAction(name);
  if (!def) {
    std::string all;
    for (const ActionDef& d : allActions()) all += (all.empty() ? "" : ", ") + std::string(d.name);
    return ActionResult{"'" + printable(name) + "' is not an action; actions: " + all};
  }
  if (!def->textArg && !input.text.empty())
    return ActionResult{std::string(def->name) + ": takes no text argument"};
  return def->run(host, params, input);
}

}  // namespace sumyeon

// ---- the typed specs, from checked values ----
namespace sumyeon {
namespace {

float valueOf(const char* action, const Params& p, const ActionValues& v, std::string_view key) {
  return static_cast<float>(actionValue(*findAction(action), p, v, key));
}
bool given(const ActionValues& values, std::string_view key) {
  for (const auto& kv : values)
    if (kv.first == key) return true;
  return false;
}

}  // namespace

std::string shotWith(const Params& params, const ActionValues& values, ShotSpec& out) {
  if (std::string e = checkActionValues(*findAction("fire"), params, values); !e.empty()) return e;
  Params copy = params;
  for (const auto& [key, v] : values) copy.set(*findParam(key), v);  // in range: checked above
  out = shotFrom(copy);
  return "";
}

std::string fishWith(const Params& params, const ActionValues& values, FishSpec& out) {
  if (std::string e = checkActionValues(*findAction("jumpFish"), params, values); !e.empty()) return e;
  Params copy = params;
  auto v = [&](const char* key) { return valueOf("jumpFish", params, values, key); };
  copy.set(ParamId::FishSpeed, v("speed"));
  copy.set(ParamId::FishAngle, v("angle"));
  out = fishFrom(copy, v("x"), v("z"), v("heading"));
  return "";
}

std::string dropWith(const Params& params, const ActionValues& values, SphereDropSpec& out) {
  if (std::string e = checkActionValues(*findAction("drop"), params, values); !e.empty()) return e;
  out = defaultSphereDrop(params);
  auto v = [&](const char* key) { return valueOf("drop", params, values, key); };
  out.x = v("x");
  out.z = v("z");
  out.radius = v("radius");
  out.height = v("height");
  out.density = v("density");
  return checkSphereDrop(out, params);
}

std::string dentWith(const Params& params, const ActionValues& values, DentSpec& out) {
  if (std::string e = checkActionValues(*findAction("dent"), params, values); !e.empty()) return e;
  auto v = [&](const char* key) { return valueOf("dent", params, values, key); };
  out = DentSpec{v("x"), v("z"), v("depth"), v("radius")};
  return "";
}

std::string floatWith(const Params& params, const std::string& kind, const ActionValues& values, FloatSpec& out) {
  out = FloatSpec{};
  const BodyKindDef* def = kindByName(kind);
  if (!def || !def->placeable)
    return "kind: '" + printable(kind) + "' is not a kind that floats; valid kinds: " + placeableKindNames();
  if (std::string e = checkActionValues(*findAction("add"), params, values); !e.empty()) return e;
  auto v = [&](const char* key) { return valueOf("add", params, values, key); };
  out.kind = def->kind;
  out.x = v("x");
  out.z = v("z");
  out.headingDeg = v("heading");
  if (given(values, "height")) out.height = v("height");  // unset: at its draft
  out.velocity = glm::vec3(v("vx"), v("vy"), v("vz"));
  return checkFloat(out, params);
}

std::string lineWith(const Params& params, const ActionValues& values, LineSpec& out) {
  const ActionDef& def = *findAction("line");
  for (const auto& kv : values)
    if (!findArg(def, kv.first)) return unknownKey(def, kv.first);
  bool row = given(values, "row"), column = given(values, "column");
  auto integer = [&](const char* key, int& to) {
    double d = actionValue(def, params, values, key);
    if (d != std::floor(d) || !(std::fabs(d) < 1e9))
      return std::string("line: ") + key + " " + formatNumber(d) + " is not an integer";
    to = static_cast<int>(d);
    return std::string();
  };
  out = LineSpec{};
  if ((row || column) && values.size() == 1) {
    out.kind = row ? LineSpec::Kind::Row : LineSpec::Kind::Column;
    if (std::string e = integer(row ? "row" : "column", out.index); !e.empty()) return e;
    return checkLine(out, params.grid(), "line");
  }
  for (const char* key : {"x0", "z0", "x1", "z1", "samples"})
    if (!given(values, key))
      return std::string("line: ") + key + " is missing (give {row}, {column} or {x0, z0, x1, z1, samples})";
  out.kind = LineSpec::Kind::Segment;
  out.x0 = actionValue(def, params, values, "x0");
  out.z0 = actionValue(def, params, values, "z0");
  out.x1 = actionValue(def, params, values, "x1");
  out.z1 = actionValue(def, params, values, "z1");
  for (const char* key : {"x0", "z0", "x1", "z1"})
    if (double d = actionValue(def, params, values, key); !std::isfinite(d))
      return std::string("line: ") + key + (std::isnan(d) ? " NaN" : d > 0 ? " Infinity" : " -Infinity") +
             " is not a finite number (metres on the water)";
  if (std::string e = integer("samples", out.samples); !e.empty()) return e;
  return checkLine(out, params.grid(), "line");
}

}  // namespace sumyeon
