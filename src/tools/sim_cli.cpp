// water-sim argument parsing (see sim_cli.h).
#include "tools/sim_cli.h"

#include "core/action_table.h"
#include "core/custom_object.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

namespace sumyeon {
namespace {

constexpr int kMaxSteps = 10000000;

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
    if (!parseDecimal(item, v)) return false;
    out.push_back(v);
  }
  return out.size() == count && text.back() != ',';
}

// Splits "a,b,c" (no empty entry).
std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

// Where each action flag's checked values go (water_sim.cpp runs them in its own order, which
// the hashes depend on): one line an action that has a flag.
bool storeAction(const ActionDef& def, const std::string& kind, const ActionValues& values, SimOptions& o,
                 std::string& error) {
  std::string name = def.name, e;
  if (name == "dent") {
    DentSpec d;
    if ((e = dentWith(o.params, values, d)).empty()) o.dents.push_back({d.x, d.z, d.depth, d.radius});
  } else if (name == "drop") {
    SphereDropSpec d;
    if ((e = dropWith(o.params, values, d)).empty()) o.sphereDrop = d;
  } else if (name == "add") {
    FloatSpec f;
    if ((e = floatWith(o.params, kind, values, f)).empty()) o.floats.push_back(f);
  } else if (name == "jumpFish") {
    o.fishX = static_cast<float>(values[0].second);
    o.fishZ = static_cast<float>(values[1].second);
  }
  if (!e.empty()) error = "--" + std::string(def.flag) + " " + e;
  return e.empty();
}

struct Parser {
  Parser(SimOptions& options, std::string& message) : o(options), error(message) {}
  SimOptions& o;
  std::string& error;
  std::optional<std::string> weights;
  std::vector<std::pair<ParamId, std::string>> params;  // applied after the scenario's preset
  std::vector<std::pair<const ActionDef*, std::string>> actions;  // checked once the size is final
  std::vector<std::string> probes;                                 // --probe X,Z: the same
  std::vector<std::pair<const ActionDef*, std::string>> labs;      // --wall k=v,...: the same
  double size = 0.0;     // L, known once the params are final

  bool fail(const std::string& message) {
    error = message;
    return false;
  }
  // Each value of a list flag through the one range check: "--probe x: '11' is out of ...".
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
    if (!parseDecimal(v, d)) return fail(valueError("--" + flag, v, spec, Problem::NotNumber));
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
  // --<flag>-<arg> (--fish-heading, --mesh-size): one argument of an action, in its range.
  bool option(const ActionDef& def, const std::string& arg, const std::string& flag, const std::string& v) {
    ParamSpec spec = findArg(def, arg)->spec(o.params);
    double d;
    if (!parseDecimal(v, d)) return fail(valueError("--" + flag, v, spec, Problem::NotNumber));
    if (std::string e = checkActionValue(def, o.params, arg, d, "--" + flag); !e.empty()) return fail(e);
    if (flag == "fish-heading") o.fishHeading = static_cast<float>(d);
    else if (flag == "mesh-size") o.meshSize = static_cast<float>(d);
    else if (flag == "mesh-density") o.meshDensity = static_cast<float>(d);
    else if (flag == "mesh-spheres") o.meshSpheres = static_cast<int>(d);
    return true;
  }
  bool action(const ActionDef& def, const std::string& v);
  bool labItem(const ActionDef& def, const std::string& v);
};

// A key=value flag (--wall x0=-2,z0=0,x1=2,z1=0): its pairs, the text argument by its key
// (shape=lens, wave=pulse), the numbers as decimals; then the lab item's own check.
bool Parser::labItem(const ActionDef& def, const std::string& v) {
  std::string flag = std::string("--") + def.flag;
  ActionInput in;
  for (const std::string& pair : split(v)) {
    size_t eq = pair.find('=');
    if (eq == std::string::npos || eq == 0)
      return fail(flag + ": expected key=value pairs (" + def.flagForm + "), got '" + printable(pair) + "'");
    std::string key = pair.substr(0, eq), text = pair.substr(eq + 1);
    if (def.textArg && key == def.textArg) { in.text = text; continue; }
    const ActionArg* arg = findArg(def, key);
    if (!arg) return fail(flag + " " + unknownKey(def, key));
    double d;
    if (!parseDecimal(text, d)) return fail(valueError(flag + " " + key, text, arg->spec(o.params), Problem::NotNumber));
    for (const auto& kv : in.values)
      if (kv.first == key) return fail(flag + " " + key + ": given twice");
    in.values.emplace_back(key, d);
  }
  LabItem item;
  if (std::string e = labItemWith(def, o.params, in, item); !e.empty()) return fail(flag + " " + e);
  o.labItems.push_back(item);
  return true;
}

// An action flag's value (--drop X,Z,A,R): its values by the table's flagArgs, each in its
// argument's range (the message names the flag and the value's label), then the action's own
// check (core/action_table.h), stored for water_sim.cpp to run.
bool Parser::action(const ActionDef& def, const std::string& v) {
  std::string flag = def.flag, rest = v, kind;
  if (def.textArg) {  // KIND,X,Z[,HEADING]: the kind by name, then numbers
    size_t comma = v.find(',');
    kind = v.substr(0, comma);
    rest = comma == std::string::npos ? "" : v.substr(comma + 1);
    const BodyKindDef* k = kindByName(kind);
    if (!k || !k->placeable)
      return fail("--" + flag + ": kind '" + printable(kind) + "' is not a kind that floats; valid kinds: " + placeableKindNames());
    if (k->kind == BodyKind::Mesh && o.mesh.empty()) return fail("--" + flag + " mesh: needs --mesh FILE");
  }
  std::vector<std::string> keys = split(def.flagArgs), labels = split(def.flagLabels);
  size_t count = rest.empty() ? 0 : split(rest).size();
  if (def.textArg && count >= 2 && count < keys.size()) keys.resize(count);  // trailing values optional
  std::vector<double> d;
  if (!point(flag, rest, def.flagForm, keys.size(), d)) return false;
  ActionValues values;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (std::string e = checkActionValue(def, o.params, keys[i], d[i], "--" + flag + " " + labels[i]); !e.empty())
      return fail(e);
    values.emplace_back(keys[i], d[i]);
  }
  return storeAction(def, kind, values, o, error);
}

// The flags that are neither parameters nor actions (those come from the core's two tables):
// name, whether it takes a value, whether it may be given more than once, what it does.
struct FlagDef {
  const char* flag;
  bool value;
  bool repeatable;
  bool (*apply)(Parser& p, const std::string& v);
};
const FlagDef kFlags[] = {
    {"hash", false, false, [](Parser& p, const std::string&) { return p.o.hash = true; }},
    {"json", false, false, [](Parser& p, const std::string&) { return p.o.json = true; }},
    {"filter-report", false, false, [](Parser& p, const std::string&) { return p.o.filterReport = true; }},
    {"steps", true, false, [](Parser& p, const std::string& v) { return p.integer("steps", v, 0, kMaxSteps, p.o.steps); }},
    {"png-step", true, true, [](Parser& p, const std::string& v) {
       int k;
       if (!p.integer("png-step", v, 0, kMaxSteps, k)) return false;
       p.o.pngSteps.push_back(k);
       return true;
     }},
    {"scenario", true, false, [](Parser& p, const std::string& v) { return p.scenario(v); }},
    {"weights", true, false, [](Parser& p, const std::string& v) { p.weights = v; return true; }},
    {"csv", true, false, [](Parser& p, const std::string& v) { p.o.csv = v; return true; }},
    {"out", true, false, [](Parser& p, const std::string& v) { p.o.out = v; return true; }},
    {"png", true, false, [](Parser& p, const std::string& v) { p.o.png = v; return true; }},
    {"probe", true, true, [](Parser& p, const std::string& v) { p.probes.push_back(v); return true; }},
    {"setup", true, false, [](Parser& p, const std::string& v) {
       std::string text;
       if (const char* g = findGallerySetup(v)) text = g;
       else {
         std::ifstream f(v, std::ios::binary);
         if (!f)
           return p.fail("--setup: '" + printable(v) + "' is neither a setup of the gallery (" + galleryNames() +
                         ") nor a file that can be read");
         text.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
       }
       Setup s;
       if (std::string e = parseSetup(text, s); !e.empty()) return p.fail("--" + e);
       p.o.setup = std::move(s);
       return true;
     }},
    {"intensity", true, false, [](Parser& p, const std::string& v) { p.o.intensity = v; return true; }},
    {"intensity-from", true, false, [](Parser& p, const std::string& v) {
       return p.integer("intensity-from", v, 0, kMaxSteps, p.o.intensityFrom);
     }},
};
// Action flags that may be given more than once (each a dent, each a floater).
bool repeatableAction(const ActionDef& def) {
  return def.keyValueFlag || std::string(def.name) == "dent" || std::string(def.name) == "add";
}

// What a flag is: one of kFlags, a parameter, an action (or one of its --<flag>-<arg>).
struct FlagRef {
  const FlagDef* fixed = nullptr;
  std::optional<ParamId> param;
  const ActionDef* action = nullptr;
  std::string actionArg;  // --<flag>-<arg>
};
FlagRef lookUp(const std::string& flag) {
  FlagRef r;
  for (const FlagDef& f : kFlags)
    if (flag == f.flag) r.fixed = &f;
  if (auto id = findParam(flag); id && flag == paramSpec(*id).flag) r.param = id;
  for (const ActionDef& d : allActions()) {
    if (!d.flag) continue;
    if (flag == d.flag) r.action = &d;
    if (!d.optionFlags) continue;
    for (const std::string& arg : split(d.optionFlags))
      if (flag == std::string(d.flag) + "-" + arg) { r.action = &d; r.actionArg = arg; }
  }
  return r;
}

// The flags as given, in order: each checked for its value (types and ranges that do not
// depend on the final parameters now, the rest later).
bool readFlags(Parser& p, int argc, const char* const* argv) {
  std::map<std::string, std::string> seen;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0) return p.fail("unexpected argument '" + printable(arg) + "' (see --help)");
    std::string flag = arg.substr(2);
    if (flag == "help") { p.o.help = true; return true; }
    if (flag == "version") { p.o.version = true; return true; }
    FlagRef ref = lookUp(flag);
    bool takesValue = !ref.fixed || ref.fixed->value;
    std::string given = i + 1 < argc && takesValue ? argv[i + 1] : "";
    bool repeatable = (ref.fixed && ref.fixed->repeatable) ||
                      (ref.action && ref.actionArg.empty() && repeatableAction(*ref.action));
    if (!repeatable && seen.count(flag))
      return p.fail(printable(arg) + ": given twice ('" + printable(seen[flag]) + "', then '" +
                    printable(given) + "'); give it once");
    seen[flag] = given;
    if (!ref.fixed && !ref.param && !ref.action) return p.fail("unknown flag '" + printable(arg) + "' (see --help)");
    if (!takesValue) { ref.fixed->apply(p, ""); continue; }
    if (i + 1 >= argc) return p.fail(arg + ": missing value");
    std::string v = argv[++i];
    if (v.empty()) return p.fail(arg + ": needs a value, got ''");
    if (ref.param) p.params.emplace_back(*ref.param, v);
    else if (ref.fixed) { if (!ref.fixed->apply(p, v)) return false; }
    else if (!ref.actionArg.empty()) { if (!p.option(*ref.action, ref.actionArg, flag, v)) return false; }
    else if (ref.action->keyValueFlag) p.labs.emplace_back(ref.action, v);
    else if (!ref.action->flagArgs) p.o.mesh = v;  // --mesh FILE: the file, read by water_sim.cpp
    else p.actions.emplace_back(ref.action, v);
  }
  return true;
}

// Scenario presets first, so that flags given explicitly win over them; then --weights.
bool applyParams(Parser& p) {
  SimOptions& o = p.o;
  if (o.setup)  // its parameters first: every flag given explicitly wins over them
    if (std::string e = setupParams(*o.setup, o.params); !e.empty()) return p.fail("--setup: " + e);
  applyScenarioPreset(o.params, o.scenario);
  bool kernelGiven = false;
  for (auto& [id, v] : p.params) {
    std::string e = o.params.setText(id, v);
    if (!e.empty()) return p.fail(withFlagNames(e));
    kernelGiven = kernelGiven || id == ParamId::Kernel;
  }
  if (p.weights) {
    // --weights c00,c01,...,c22: the custom filter's nine weights, row-major; it implies
    // --kernel custom.
    if (kernelGiven && o.params.kernel() != Kernel::Custom)
      return p.fail("--weights: needs --kernel custom, got --kernel " + o.params.text(ParamId::Kernel));
    if (std::string e = o.params.setWeightsText(*p.weights); !e.empty()) return p.fail("--" + e);
    o.params.setText(ParamId::Kernel, "custom");
  }
  std::string consistency = o.params.checkConsistency();
  return consistency.empty() || p.fail(withFlagNames(consistency));
}

}  // namespace

bool parseSimArgs(int argc, const char* const* argv, SimOptions& o, std::string& error) {
  Parser p(o, error);
  if (!readFlags(p, argc, argv)) return false;
  if (o.help || o.version) return true;
  // --fish without --scenario means the fish scenario (its preset included).
  for (auto& [def, v] : p.actions)
    if (std::string(def->name) == "jumpFish" && o.scenario == Scenario::None) o.scenario = Scenario::Fish;
  if (!applyParams(p)) return false;
  p.size = o.params.size();
  // The flags whose ranges depend on the final size, in the order given.
  if (o.setup)
    for (auto [x, z] : o.setup->probes) o.probes.push_back({static_cast<float>(x), static_cast<float>(z)});
  for (const std::string& v : p.probes) {
    std::vector<double> d;
    if (!p.point("probe", v, "X,Z (metres)", 2, d)) return false;
    o.probes.push_back({static_cast<float>(d[0]), static_cast<float>(d[1])});
  }
  for (auto& [def, v] : p.actions)
    if (!p.action(*def, v)) return false;
  for (auto& [def, v] : p.labs)
    if (!p.labItem(*def, v)) return false;
  if (o.intensityFrom > o.steps)
    return p.fail("--intensity-from: " + std::to_string(o.intensityFrom) + " is past --steps (" + std::to_string(o.steps) + ")");
  if (o.intensityFrom > 0 && o.intensity.empty()) return p.fail("--intensity-from: needs --intensity FILE");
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
       "                          (default " << formatNumber(meshSizeSpec().def) << " m), --mesh-density D kg/m^3 (default "
    << formatNumber(meshDensitySpec().def) << "), fitted\n"
       "                          with --mesh-spheres N (" << formatNumber(sphereCountSpec().min) << ".."
    << formatNumber(sphereCountSpec().max) << ", default " << formatNumber(sphereCountSpec().def) << "); dropped at (0, 0)\n"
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
       "  --setup NAME|FILE       a setup of the gallery, or a setup's JSON file (src/core/setup.h):\n"
       "                          its parameters (flags given win), its actions, its probes\n"
       "  --intensity FILE        the mean of h^2 over the steps after --intensity-from STEP\n"
       "                          (default 0), raw float32 row-major N*N like --out\n"
       "wave lab (metres, seconds, Hz; key=value pairs; each repeatable):\n";
  for (const ActionDef& d : allActions()) {
    if (!d.keyValueFlag) continue;
    s << "  --" << d.flag << " " << d.flagForm << "\n                          " << d.help << "\n";
  }
  s << 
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
