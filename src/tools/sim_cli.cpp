// water-sim argument parsing (see sim_cli.h).
#include "tools/sim_cli.h"

#include "core/custom_object.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <map>
#include <sstream>

namespace sumyeon {
namespace {

constexpr int kMaxSteps = 10000000;

bool parseNumber(const std::string& text, double& out) { return parseDecimal(text, out); }

// "none|drop|...": the scenarios' names, for the flag's check and for --help.
const std::string& scenarioChoices() {
  static const std::string choices = [] {
    std::string out;
    for (Scenario s : kScenarios) out += (out.empty() ? "" : "|") + std::string(scenarioName(s));
    return out;
  }();
  return choices;
}

// "a,b,c" into exactly `count` numbers.
bool parseList(const std::string& text, size_t count, std::vector<double>& out) {
  out.clear();
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v;
    if (!parseNumber(item, v)) return false;
    out.push_back(v);
  }
  return out.size() == count && text.back() != ',';
}

struct Parser {
  SimOptions& o;
  std::string& error;
  double size = 0.0;     // L, known once the params are final
  float spacing = 0.0f;  // L/(N-1)

  bool fail(const std::string& message) {
    error = message;
    return false;
  }
  // Each value of a list flag through the one range check: "--drop radius R: '3' is out of ...".
  bool check(const std::string& flag, const char* what, double v, const ParamSpec& spec) {
    std::string e = checkRange("--" + flag + " " + what, v, spec);
    return e.empty() || fail(e);
  }
  bool point(const std::string& flag, const std::string& v, const char* form, size_t count,
             std::vector<double>& out) {
    if (!parseList(v, count, out))
      return fail("--" + flag + ": expected " + form + " as decimal numbers, got '" + printable(v) + "'");
    return check(flag, "x", out[0], worldSpec("x", size)) &&
           check(flag, "z", out[1], worldSpec("z", size));
  }
  bool integer(const std::string& flag, const std::string& v, int lo, int hi, int& out) {
    ParamSpec spec{ParamId::Count, flag.c_str(), flag.c_str(), "", 0, double(lo), double(hi),
                   true, nullptr, ""};
    double d;
    if (!parseNumber(v, d)) return fail(valueError("--" + flag, v, spec, Problem::NotNumber));
    if (d != std::floor(d) || d < lo || d > hi) return fail(valueError("--" + flag, v, spec));
    out = static_cast<int>(d);
    return true;
  }
  bool scenario(const std::string& v) {
    for (Scenario s : kScenarios)
      if (v == scenarioName(s)) {
        o.scenario = s;
        return true;
      }
    ParamSpec spec{ParamId::Count, "scenario", "scenario", "", 0, 0, std::size(kScenarios) - 1.0, true,
                   scenarioChoices().c_str(), ""};
    return fail(valueError("--scenario", v, spec));
  }
  // Flags whose ranges depend on the final size are checked after the parameters.
  bool late(const std::string& flag, const std::string& v) {
    std::vector<double> d;
    if (flag == "drop") {
      if (!point(flag, v, "X,Z,A,R (metres)", 4, d)) return false;
      std::vector<float> f(d.begin(), d.end());
      ParamSpec radius = dentRadiusSpec("radius R", spacing, size);
      if (!check(flag, "depth A", d[2], actionSpec(ActionValue::DentDepth)) ||
          !check(flag, "radius R", d[3], radius))
        return false;
      o.dents.push_back({f[0], f[1], f[2], f[3]});
    } else if (flag == "probe") {
      if (!point(flag, v, "X,Z (metres)", 2, d)) return false;
      std::vector<float> f(d.begin(), d.end());
      o.probes.push_back({f[0], f[1]});
    } else if (flag == "drop-sphere") {
      if (!point(flag, v, "X,Z,R,H (metres)", 4, d)) return false;
      if (!check(flag, "radius", d[2], *sphereDropSpec("radius", o.params)) ||
          !check(flag, "height", d[3], *sphereDropSpec("height", o.params)))
        return false;
      std::vector<float> f(d.begin(), d.end());
      SphereDropSpec drop{f[0], f[1], f[2], f[3], static_cast<float>(o.params.shellDensity())};
      std::string e = checkSphereDrop(drop, o.params);
      if (!e.empty()) return fail("--drop-sphere " + e);
      o.sphereDrop = drop;
    } else if (flag == "float") {
      // KIND,X,Z[,HEADING]: the kind by name, then numbers.
      size_t comma = v.find(',');
      std::string kind = v.substr(0, comma);
      std::string rest = comma == std::string::npos ? "" : v.substr(comma + 1);
      const BodyKindDef* def = kindByName(kind);
      if (!def || !def->placeable)
        return fail("--float: kind '" + printable(kind) + "' is not a kind that floats; valid kinds: " + placeableKindNames());
      if (def->kind == BodyKind::Mesh && o.mesh.empty()) return fail("--float mesh: needs --mesh FILE");
      size_t parts = rest.empty() ? 0 : 1 + static_cast<size_t>(std::count(rest.begin(), rest.end(), ','));
      if (!point(flag, rest, parts == 3 ? "KIND,X,Z,HEADING (metres, degrees)" : "KIND,X,Z (metres)", parts == 3 ? 3 : 2, d))
        return false;
      FloatSpec f;
      f.kind = def->kind;
      f.x = static_cast<float>(d[0]);
      f.z = static_cast<float>(d[1]);
      if (d.size() > 2) f.headingDeg = static_cast<float>(d[2]);
      if (std::string e = checkFloat(f, o.params); !e.empty()) return fail("--float " + e);
      o.floats.push_back(f);
    } else if (flag == "fish") {
      if (!point(flag, v, "X,Z (metres)", 2, d)) return false;
      std::vector<float> f(d.begin(), d.end());
      o.fishX = f[0];
      o.fishZ = f[1];
    }
    return true;
  }
};

// Flags that may be given more than once; any other flag given twice is an error.
bool repeatable(const std::string& flag) {
  return flag == "drop" || flag == "probe" || flag == "png-step" || flag == "float";
}

const char* kLateFlags[] = {"drop", "probe", "drop-sphere", "fish", "float"};

// The options of --mesh, with the core's ranges (custom_object.h, mesh_import.h, sphere_fit.h).
ParamSpec meshOptionSpec(const std::string& flag) {
  if (flag == "mesh-size") return meshSizeSpec();
  if (flag == "mesh-density") return meshDensitySpec();
  return sphereCountSpec();
}

bool isLate(const std::string& flag) {
  for (const char* f : kLateFlags)
    if (flag == f) return true;
  return false;
}

}  // namespace

bool parseSimArgs(int argc, const char* const* argv, SimOptions& o, std::string& error) {
  Parser p{o, error};
  std::vector<std::pair<ParamId, std::string>> paramFlags;
  std::vector<std::pair<std::string, std::string>> late;
  std::optional<std::string> weights;
  std::map<std::string, std::string> seen;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) return p.fail("unexpected argument '" + printable(arg) + "' (see --help)");
    std::string flag = arg.substr(2);
    if (flag == "help") { o.help = true; return true; }
    if (flag == "version") { o.version = true; return true; }
    std::string given = i + 1 < argc && flag != "hash" && flag != "json" ? argv[i + 1] : "";
    if (!repeatable(flag) && seen.count(flag))
      return p.fail(printable(arg) + ": given twice ('" + printable(seen[flag]) + "', then '" +
                    printable(given) + "'); give it once");
    seen[flag] = given;
    if (flag == "hash") { o.hash = true; continue; }
    if (flag == "json") { o.json = true; continue; }
    if (flag == "filter-report") { o.filterReport = true; continue; }
    auto param = findParam(flag);
    bool known = param || isLate(flag) || flag == "steps" || flag == "csv" || flag == "out" ||
                 flag == "png" || flag == "png-step" || flag == "scenario" || flag == "fish-heading" ||
                 flag == "weights" || flag == "mesh" || flag == "mesh-size" || flag == "mesh-density" ||
                 flag == "mesh-spheres";
    if (!known || (param && flag != paramSpec(*param).flag))
      return p.fail("unknown flag '" + printable(arg) + "' (see --help)");
    if (i + 1 >= argc) return p.fail(arg + ": missing value");
    std::string v = argv[++i];
    if (v.empty()) return p.fail(arg + ": needs a value, got ''");
    if (param) paramFlags.emplace_back(*param, v);
    else if (isLate(flag)) late.emplace_back(flag, v);
    else if (flag == "steps") { if (!p.integer(flag, v, 0, kMaxSteps, o.steps)) return false; }
    else if (flag == "png-step") {
      int k;
      if (!p.integer(flag, v, 0, kMaxSteps, k)) return false;
      o.pngSteps.push_back(k);
    } else if (flag == "scenario") { if (!p.scenario(v)) return false; }
    else if (flag == "fish-heading") {
      const ParamSpec& spec = actionSpec(ActionValue::FishHeading);
      double d;
      if (!parseNumber(v, d)) return p.fail(valueError(arg, v, spec, Problem::NotNumber));
      if (std::string e = checkRange(arg, d, spec); !e.empty()) return p.fail(e);
      o.fishHeading = static_cast<float>(d);
    } else if (flag == "mesh-size" || flag == "mesh-density" || flag == "mesh-spheres") {
      const ParamSpec spec = meshOptionSpec(flag);
      double d;
      if (!parseNumber(v, d)) return p.fail(valueError(arg, v, spec, Problem::NotNumber));
      if (std::string e = checkRange(arg, d, spec); !e.empty()) return p.fail(e);
      if (flag == "mesh-size") o.meshSize = static_cast<float>(d);
      else if (flag == "mesh-density") o.meshDensity = static_cast<float>(d);
      else o.meshSpheres = static_cast<int>(d);
    } else if (flag == "mesh") o.mesh = v;
    else if (flag == "weights") weights = v;
    else if (flag == "csv") o.csv = v;
    else if (flag == "out") o.out = v;
    else if (flag == "png") o.png = v;
  }
  // --fish without --scenario means the fish scenario (its preset included).
  for (auto& [flag, v] : late)
    if (flag == "fish" && o.scenario == Scenario::None) o.scenario = Scenario::Fish;
  // Scenario presets first, so that flags given explicitly win over them.
  applyScenarioPreset(o.params, o.scenario);
  bool kernelGiven = false;
  for (auto& [id, v] : paramFlags) {
    std::string e = o.params.setText(id, v);
    if (!e.empty()) return p.fail(withFlagNames(e));
    kernelGiven = kernelGiven || id == ParamId::Kernel;
  }
  if (weights) {
    // --weights c00,c01,...,c22: the custom filter's nine weights, row-major; it implies
    // --kernel custom.
    if (kernelGiven && o.params.kernel() != Kernel::Custom)
      return p.fail("--weights: needs --kernel custom, got --kernel " + o.params.text(ParamId::Kernel));
    if (std::string e = o.params.setWeightsText(*weights); !e.empty()) return p.fail("--" + e);
    o.params.setText(ParamId::Kernel, "custom");
  }
  std::string consistency = o.params.checkConsistency();
  if (!consistency.empty()) return p.fail(withFlagNames(consistency));
  p.size = o.params.size();
  p.spacing = o.params.size() / static_cast<float>(o.params.grid() - 1);
  for (auto& [flag, v] : late)
    if (!p.late(flag, v)) return false;
  ParamSpec pngStep{ParamId::Count, "png-step", "png-step", "", 0, 0, double(o.steps), true,
                     nullptr, ""};
  for (int k : o.pngSteps)
    if (k > o.steps) return p.fail(valueError("--png-step", std::to_string(k), pngStep) + " (--steps)");
  if (!o.pngSteps.empty() && o.png.empty()) return p.fail("--png-step: needs --png FILE");
  return true;
}

std::string pngPathFor(const std::string& base, int step, bool perStep) {
  if (!perStep) return base;
  size_t dot = base.rfind(".png");
  std::string stem = dot == std::string::npos ? base : base.substr(0, dot);
  return stem + "-step" + std::to_string(step) + ".png";
}

std::string simUsage() {
  std::ostringstream s;
  s << "water-sim: batch runs of the Sumyeon water (height-field convolution, Table 1 bodies)\n"
       "usage: water-sim [flags]\n"
       "  --steps K               fixed steps to run (default 0)\n"
       "  --version               print the version and stop\n"
       "  --scenario S            " << scenarioChoices() << "\n"
       "                          (cannon and fish set the paper's AF and Dp; float: a buoy, a\n"
       "                          boat and a duck around the landing, then the default shot)\n"
       "  --drop X,Z,A,R          start from rest with a cosine dent, depth A, radius R (m)\n"
       "  --drop-sphere X,Z,R,H   drop a sphere of radius R from height H above (x, z)\n"
       "  --fish X,Z              where the fish leaps (with --fish-heading DEG)\n"
       "  --float KIND,X,Z[,DEG]  a floating body at rest at (x, z), heading DEG (repeatable);\n"
       "                          KIND buoy|boat|duck|mesh; the CSV gets its tilt and level\n"
       "  --mesh FILE             your own object (OBJ, STL, glTF/GLB): scaled to --mesh-size M\n"
       "                          (default 1 m), --mesh-density D kg/m^3 (default 500), fitted\n"
       "                          with --mesh-spheres N (1..64, default 8); dropped at (0, 0)\n"
       "                          from 1 m unless --float mesh,X,Z places it\n"
       "  --probe X,Z             height at a world point, a CSV column (repeatable)\n"
       "  --csv FILE              a row per step: step,time,min,max,mean,energy,probes,bodies\n"
       "  --out FILE              final h[t], raw little-endian float32, row-major N*N\n"
       "  --png FILE              final field as an image; --png-step K (repeatable) instead\n"
       "                          writes FILE-stepK.png at step K\n"
       "  --hash                  print the FNV-1a 64 hash of the final h[t] bytes\n"
       "  --json                  print the bodies' first impact points as JSON\n"
       "  --weights C00,...,C22   the custom 3x3 filter, nine weights row-major (row z-1 first,\n"
       "                          columns x-1, x, x+1); implies --kernel custom\n"
       "  --filter-report         print the filter's stability and wave speeds as JSON\n"
       "parameters:\n";
  for (const ParamSpec& spec : allParamSpecs()) {
    std::string flag = std::string("--") + spec.flag;
    flag.resize(20, ' ');
    s << "  " << flag << "    " << spec.help << "; " << rangeText(spec);
    if (spec.unit[0] && !spec.choices) s << " " << spec.unit;
    Params defaults;
    s << " (default " << defaults.text(spec.id) << ")\n";
  }
  s << "World: x, z in metres, origin at the centre; heights in metres from rest.\n";
  return s.str();
}

}  // namespace sumyeon
