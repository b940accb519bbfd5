// The action table and its checks (see action_table.h).
#include "core/action_table.h"
#include "core/lab_actions.h"

#include <cmath>

#include "core/grid_coords.h"

namespace sumyeon {
namespace {

using P = ParamId;
using A = ActionValue;

ParamSpec renamed(ParamSpec spec, const char* name) {
  spec.name = name;
  return spec;
}
double spacingOf(const Params& p) { return gridSpacing<double>(p.size(), p.grid()); }
const char* const kXHelp0 = "metres east of the centre, on the water";
const char* const kXHelpKo0 = "수면 위, 중심에서 동쪽으로 (m)";
const char* const kZHelp0 = "metres south of the centre, on the water";
const char* const kZHelpKo0 = "수면 위, 중심에서 남쪽으로 (m)";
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
  CustomObjectOptions o;
  ActionResult r{meshOptionsWith(params, in.values, o)};
  if (r.error.empty()) r.error = host.loadMesh(in.bytes, in.text.empty() ? "mesh" : in.text, o);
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

// The wave lab's arguments (wave_lab.h). Lengths default to fractions of the square.
ParamSpec metres(const char* name, double def, double lo, double hi) {
  return ParamSpec{P::Count, name, name, "m", def, lo, hi, false, nullptr, ""};
}
ParamSpec labCoord(const char* name, const Params& p) { return worldSpec(name, p.size()); }
ParamSpec number(const char* name, const char* unit, double def, double lo, double hi) {
  return ParamSpec{P::Count, name, name, unit, def, lo, hi, false, nullptr, ""};
}
ActionArg coordArg(const char* name, const char* help, const char* helpKo) {
  // NOTE: one spec function a key: the table holds plain function pointers.
  static const struct { const char* name; ParamSpec (*spec)(const Params&); } kCoords[] = {
      {"x0", [](const Params& p) { return labCoord("x0", p); }}, {"z0", [](const Params& p) { return labCoord("z0", p); }},
      {"x1", [](const Params& p) { return labCoord("x1", p); }}, {"z1", [](const Params& p) { return labCoord("z1", p); }},
      {"x2", [](const Params& p) { return labCoord("x2", p); }}, {"z2", [](const Params& p) { return labCoord("z2", p); }},
      {"x", [](const Params& p) { return labCoord("x", p); }}, {"z", [](const Params& p) { return labCoord("z", p); }}};
  for (const auto& c : kCoords)
    if (std::string_view(c.name) == name) return ActionArg{c.name, c.spec, help, helpKo};
  return ActionArg{name, nullptr, help, helpKo};
}
const ActionArg kSegment[] = {
    coordArg("x0", "start x (m)", "시작 x (m)"), coordArg("z0", "start z (m)", "시작 z (m)"),
    coordArg("x1", "end x (m)", "끝 x (m)"), coordArg("z1", "end z (m)", "끝 z (m)")};
const ActionArg kThickness{"t", [](const Params& p) { return metres("t", 0, 0, 0.5 * p.size()); },
                           "thickness (0: the thinnest that blocks, 1.5 cells)", "두께 (0: 막는 가장 얇은 벽, 1.5칸)"};
const ActionArg kRadius{"r", [](const Params& p) { return metres("r", p.size() / 20, 0, p.size()); }, "radius", "반지름"};
const ActionArg kSpeed{"s", [](const Params&) { return number("s", "", 0.5, 1e-3, 1); },
                       "speed factor in the region (a ramp's at its end), (0, 1]", "영역의 속도 배율 (램프는 끝에서), (0, 1]"};
std::vector<ActionArg> sourceArgs(bool line) {
  std::vector<ActionArg> args;
  if (line) args.assign(std::begin(kSegment), std::end(kSegment));
  else args = {coordArg("x", kXHelp0, kXHelpKo0), coordArg("z", kZHelp0, kZHelpKo0)};
  args.push_back({"f", [](const Params&) { return number("f", "Hz", 2, 1e-3, 1000); }, "frequency", "진동수"});
  args.push_back({"a", [](const Params&) { return number("a", "m", 0.01, -1, 1); }, "amplitude", "진폭"});
  args.push_back({"phase", [](const Params&) { return number("phase", "degrees", 0, -360, 360); }, "phase", "위상"});
  if (!line) {
    args.push_back({"vx", [](const Params&) { return number("vx", "m/s", 0, -1e3, 1e3); }, "velocity x (it moves)", "속도 x (움직이는 파원)"});
    args.push_back({"vz", [](const Params&) { return number("vz", "m/s", 0, -1e3, 1e3); }, "velocity z", "속도 z"});
  }
  args.push_back({"start", [](const Params&) { return number("start", "s", 0, 0, 1e9); }, "on from this time", "시작 시각"});
  args.push_back({"stop", [](const Params&) { return number("stop", "s", 1e9, 0, 1e9); }, "off from this time", "멈춤 시각"});
  return args;
}

// line's arguments, and intensityLine's: {row}, {column} or {x0, z0, x1, z1, samples}.
std::vector<ActionArg> lineArgs() {
  return {{"row", [](const Params& p) { return lineIndex("row", p); }, "a row (z index)", "행 (z 번호)"},
          {"column", [](const Params& p) { return lineIndex("column", p); }, "a column (x index)", "열 (x 번호)"},
          {"x0", [](const Params& p) { return lineEnd("x0", p); }, "segment start x", "선분 시작 x"},
          {"z0", [](const Params& p) { return lineEnd("z0", p); }, "segment start z", "선분 시작 z"},
          {"x1", [](const Params& p) { return lineEnd("x1", p); }, "segment end x", "선분 끝 x"},
          {"z1", [](const Params& p) { return lineEnd("z1", p); }, "segment end z", "선분 끝 z"},
          {"samples", [](const Params&) { return integerSpec("samples", 2, 1, kMaxLineSamples); },
           "points on the segment, both ends included", "선분 위 점의 수 (양 끝 포함)"}};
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
       lineArgs(),
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runLine},
      // The wave lab (wave_lab.h): each returns the item's id.
      {"wall", "a wall in the water from (x0, z0) to (x1, z1): it holds the water at rest and reflects waves",
       "(x0, z0)에서 (x1, z1)까지의 벽: 물을 정지시켜 파동을 반사합니다",
       {kSegment[0], kSegment[1], kSegment[2], kSegment[3], kThickness},
       nullptr, "wall", nullptr, nullptr, "x0=,z0=,x1=,z1=[,t=] (metres)", nullptr, 0, nullptr, runWall, true},
      {"slits", "a barrier from (x0, z0) to (x1, z1) with n slits of width w, centres d apart",
       "(x0, z0)에서 (x1, z1)까지, 폭 w의 틈 n개가 d 간격으로 난 장벽",
       {kSegment[0], kSegment[1], kSegment[2], kSegment[3],
        {"n", [](const Params&) { return integerSpec("n", 2, 1, 16); }, "how many slits", "틈의 수"},
        {"w", [](const Params& p) { return metres("w", p.size() / 40, 0, p.size()); }, "each slit's width", "틈의 폭"},
        {"d", [](const Params& p) { return metres("d", p.size() / 10, 0, p.size()); }, "centre-to-centre separation", "틈 중심 사이 간격"},
        kThickness},
       nullptr, "slits", nullptr, nullptr, "x0=,z0=,x1=,z1=,n=,w=,d=[,t=] (metres)", nullptr, 0, nullptr, runSlits, true},
      {"block", "a solid box from corner (x0, z0) to corner (x1, z1)", "모서리 (x0, z0)에서 (x1, z1)까지의 상자 장애물",
       {kSegment[0], kSegment[1], kSegment[2], kSegment[3]},
       nullptr, "block", nullptr, nullptr, "x0=,z0=,x1=,z1= (metres)", nullptr, 0, nullptr, runBlock, true},
      {"disc", "a solid disc of radius r at (x, z)", "(x, z)에 반지름 r인 원판 장애물",
       {coordArg("x", kXHelp0, kXHelpKo0), coordArg("z", kZHelp0, kZHelpKo0), kRadius},
       nullptr, "disc", nullptr, nullptr, "x=,z=,r= (metres)", nullptr, 0, nullptr, runDisc, true},
      {"medium", "a region of slower waves (shallow water), shape box, disc, lens, prism or ramp, speed factor s",
       "느린 파동의 영역 (얕은 물): 모양 box, disc, lens, prism, ramp, 속도 배율 s",
       {kSegment[0], kSegment[1], kSegment[2], kSegment[3],
        coordArg("x2", "a prism's third corner x (m)", "프리즘 세 번째 꼭짓점 x (m)"),
        coordArg("z2", "a prism's third corner z (m)", "프리즘 세 번째 꼭짓점 z (m)"),
        coordArg("x", "a disc's or lens's centre x (m)", "원판/렌즈 중심 x (m)"),
        coordArg("z", "a disc's or lens's centre z (m)", "원판/렌즈 중심 z (m)"),
        kRadius,
        {"w", [](const Params& p) { return metres("w", p.size() / 20, 0, p.size()); }, "a lens's thickness on its axis (x)", "렌즈 축(x) 방향 두께"},
        kSpeed},
       "shape", "medium", nullptr, nullptr, "shape=box|disc|lens|prism|ramp,...,s= (metres)", nullptr, 0, nullptr, runMedium, true},
      {"source", "a point source at (x, z): wave sine, pulse or packet, frequency f, amplitude a; it may move (vx, vz)",
       "(x, z)의 점 파원: 파형 sine, pulse, packet, 진동수 f, 진폭 a; 움직일 수 있음 (vx, vz)",
       sourceArgs(false), "wave", "source", nullptr, nullptr,
       "x=,z=,f=,a=[,phase=][,wave=][,vx=,vz=][,start=,stop=]", nullptr, 0, nullptr, runSource, true},
      {"lineSource", "a line source from (x0, z0) to (x1, z1): a plane wave", "(x0, z0)에서 (x1, z1)까지의 선 파원: 평면파",
       sourceArgs(true), "wave", "line-source", nullptr, nullptr,
       "x0=,z0=,x1=,z1=,f=,a=[,phase=][,wave=]", nullptr, 0, nullptr, runLineSource, true},
      {"moveLab", "moves a lab item by (dx, dz) metres", "실험 항목을 (dx, dz) m 옮깁니다",
       {{"id", [](const Params&) { return integerSpec("id", 0, 0, 1e9); }, "the item's id", "항목 번호"},
        {"dx", [](const Params& p) { return metres("dx", 0, -p.size(), p.size()); }, "east (m)", "동쪽 (m)"},
        {"dz", [](const Params& p) { return metres("dz", 0, -p.size(), p.size()); }, "south (m)", "남쪽 (m)"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runMoveLab},
      {"removeLab", "removes a lab item", "실험 항목을 지웁니다",
       {{"id", [](const Params&) { return integerSpec("id", 0, 0, 1e9); }, "the item's id", "항목 번호"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runRemoveLab},
      {"clearLab", "removes every wall, medium and source", "모든 벽, 매질, 파원을 지웁니다",
       {}, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runClearLab},
      {"probe", "a probe at (x, z): its height is recorded every step (at most 8 probes)",
       "(x, z)의 탐침: 매 스텝 높이를 기록합니다 (최대 8개)",
       {coordArg("x", kXHelp0, kXHelpKo0), coordArg("z", kZHelp0, kZHelpKo0)},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runProbe},
      {"removeProbe", "removes a probe", "탐침을 지웁니다",
       {{"id", [](const Params&) { return integerSpec("id", 0, 0, 1e9); }, "the probe's id", "탐침 번호"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runRemoveProbe},
      {"clearProbes", "removes every probe", "모든 탐침을 지웁니다",
       {}, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runClearProbes},
      // The time-averaged intensity (intensity.h); water-sim's --intensity-from runs it.
      {"startIntensity", "starts (again) the time-averaged intensity, the mean of h^2, over the steps after `from`",
       "시간 평균 세기(h^2의 평균)를 from 스텝 다음부터 (다시) 잽니다",
       {{"from", [](const Params&) { return integerSpec("from", -1, -1, 1e9); },
         "the step after which steps count (-1: now)", "이 스텝 다음부터 셈 (-1: 지금)"}},
       nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runStartIntensity},
      {"intensityLine", "the mean of h^2 along a line: {row}, {column} or {x0, z0, x1, z1, samples}",
       "한 줄을 따라 h^2의 평균: {row}, {column} 또는 {x0, z0, x1, z1, samples}",
       lineArgs(), nullptr, nullptr, nullptr, nullptr, nullptr, nullptr, 0, nullptr, runIntensityLine},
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

std::string meshOptionsWith(const Params& params, const ActionValues& values, CustomObjectOptions& out) {
  const ActionDef& def = *findAction("loadMesh");
  if (std::string e = checkActionValues(def, params, values); !e.empty()) return e;
  out.size = actionValue(def, params, values, "size");
  out.density = actionValue(def, params, values, "density");
  out.spheres = static_cast<int>(actionValue(def, params, values, "spheres"));
  return "";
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
  return lineWith(params, values, out, "line");
}

std::string lineWith(const Params& params, const ActionValues& values, LineSpec& out, const char* who) {
  const ActionDef& def = *findAction(who);
  const std::string w = who;
  for (const auto& kv : values)
    if (!findArg(def, kv.first)) return unknownKey(def, kv.first);
  bool row = given(values, "row"), column = given(values, "column");
  auto integer = [&](const char* key, int& to) {
    double d = actionValue(def, params, values, key);
    if (d != std::floor(d) || !(std::fabs(d) < 1e9))
      return w + ": " + key + " " + formatNumber(d) + " is not an integer";
    to = static_cast<int>(d);
    return std::string();
  };
  out = LineSpec{};
  if ((row || column) && values.size() == 1) {
    out.kind = row ? LineSpec::Kind::Row : LineSpec::Kind::Column;
    if (std::string e = integer(row ? "row" : "column", out.index); !e.empty()) return e;
    return checkLine(out, params.grid(), who);
  }
  for (const char* key : {"x0", "z0", "x1", "z1", "samples"})
    if (!given(values, key))
      return w + ": " + key + " is missing (give {row}, {column} or {x0, z0, x1, z1, samples})";
  out.kind = LineSpec::Kind::Segment;
  out.x0 = actionValue(def, params, values, "x0");
  out.z0 = actionValue(def, params, values, "z0");
  out.x1 = actionValue(def, params, values, "x1");
  out.z1 = actionValue(def, params, values, "z1");
  for (const char* key : {"x0", "z0", "x1", "z1"})
    if (double d = actionValue(def, params, values, key); !std::isfinite(d))
      return w + ": " + key + (std::isnan(d) ? " NaN" : d > 0 ? " Infinity" : " -Infinity") +
             " is not a finite number (metres on the water)";
  if (std::string e = integer("samples", out.samples); !e.empty()) return e;
  return checkLine(out, params.grid(), who);
}

}  // namespace sumyeon
