// Actions as data: the one table of the playground's one-off actions (fire a shell, make the
// fish leap, drop a sphere, dent the water, place a floater, load your own object, run steps,
// read a line), beside the parameter table (params.h). Each row gives the action's name (the
// JS method, the embed protocol's call, the WASM binding's act(name, values)), its arguments
// as parameter specs (range, default, unit, English and Korean help), the water-sim flag and
// the window key that do it, and the scene function it calls. Every front end reads this
// table: the WASM binding (app/web_main.cpp), the JS API (web/sumyeon_*.js), the embed
// protocol (web/embed.js), water-sim (tools/sim_cli.cpp) and the native window
// (app/native_main.cpp). Adding an action: src/app/README.md.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/bodies.h"
#include "core/custom_object.h"
#include "core/line_read.h"
#include "core/params.h"
#include "core/wave_lab.h"

namespace sumyeon {

// An action's numeric arguments as given: key and value (all optional; unset ones take
// their spec's default).
using ActionValues = std::vector<std::pair<std::string, double>>;

// What a front end hands an action: the numbers, and for add() the kind's name or for
// loadMesh() the file's name and bytes.
struct ActionInput {
  ActionValues values;
  std::string text;   // add: the kind (default buoy); loadMesh: the file's name
  std::string bytes;  // loadMesh: the file
};

// A smooth cosine dent started from rest (water-sim --drop, the page's dent()).
struct DentSpec {
  float x = 0.0f, z = 0.0f, depth = 0.0f, radius = 0.0f;
};

// The scene functions an action calls: Scene itself in water-sim and the tests
// (SceneActionHost), App (through a thin adapter) in the page and the native window.
class ActionHost {
 public:
  virtual ~ActionHost() = default;
  virtual int fire(const ShotSpec& shot) = 0;
  virtual int jumpFish(const FishSpec& fish) = 0;
  virtual int dropSphere(const SphereDropSpec& drop) = 0;
  // The floater's id, or -1 when kind mesh has no object loaded.
  virtual int addFloater(const FloatSpec& spec) = 0;
  virtual void addDent(const DentSpec& dent) = 0;
  virtual void step(int n) = 0;
  virtual std::vector<double> line(const LineSpec& spec) = 0;
  // "" or the importer's message; a bad file changes nothing.
  virtual std::string loadMesh(const std::string& bytes, const std::string& name,
                               const CustomObjectOptions& options) = 0;
  // The wave lab (Scene::addLabItem and the others): the item's id, or -1 with `error` set.
  virtual int addLabItem(const LabItem& item, std::string& error) = 0;
  virtual std::string moveLabItem(int id, double dx, double dz) = 0;
  virtual bool removeLabItem(int id) = 0;
  virtual void clearLab() = 0;
  // Probes (Scene::addProbe and the others, core/probes.h): the id, or -1 with `error` set.
  virtual int addProbe(double x, double z, std::string& error) = 0;
  virtual bool removeProbe(int id) = 0;
  virtual void clearProbes() = 0;
  // The time-averaged intensity (Scene::startIntensity, core/intensity.h): "" or the message;
  // the mean of h^2 along a line into `out` ("" or why not: not started).
  virtual std::string startIntensity(int from) = 0;
  virtual std::string intensityLine(const LineSpec& spec, std::vector<double>& out) = 0;
};

// What an action gave back: "" or the message (naming the argument and its valid range), the
// new body's id (add), the samples (line).
struct ActionResult {
  ActionResult() = default;
  explicit ActionResult(std::string message) : error(std::move(message)) {}
  std::string error;
  int id = -1;
  std::vector<double> samples;
};

struct ActionArg {
  const char* name;                      // the option's key (JS, embed, act())
  ParamSpec (*spec)(const Params& params);  // its range, default and unit at these parameters
  const char* help;
  const char* helpKo;
};

using ActionRun = ActionResult (*)(ActionHost& host, const Params& params, const ActionInput& input);

struct ActionDef {
  const char* name;        // JS method, embed call, act(name)
  const char* help;
  const char* helpKo;
  std::vector<ActionArg> args;
  const char* textArg;     // the text argument's key ("kind", "name"), or nullptr
  const char* flag;        // water-sim flag without "--", or nullptr
  const char* flagArgs;    // the flag's comma-separated values, in order ("x,z,depth,radius")
  const char* flagLabels;  // their names in the flag's messages ("x,z,depth A,radius R")
  const char* flagForm;    // the flag's value as --help and its messages write it ("X,Z,A,R (metres)")
  const char* optionFlags; // arguments with a flag of their own, --<flag>-<arg> ("size,density,spheres")
  int key;                 // the window's key (GLFW's code: ' ' Space, 'F'), or 0
  const char* button;      // the panel's button (its words' key in panel_text.js), or nullptr
  ActionRun run;           // checks the input and calls the scene function
  // The flag takes key=value pairs (--wall x0=-2,z0=0,x1=2,z1=0), its text argument too
  // (shape=lens), and may be repeated; false: positional values (flagArgs).
  bool keyValueFlag = false;
};

const std::vector<ActionDef>& allActions();
const ActionDef* findAction(std::string_view name);
// The argument named `key` of `def`, or nullptr.
const ActionArg* findArg(const ActionDef& def, std::string_view key);
// Every given value against its argument's spec: "" or the message, one format for every
// front end ("'colour' is not a known key; known: x, z, ...", "radius: '3' is out of
// range [0.05, 1] m": the spec's name, the value, the range and unit).
std::string checkActionValues(const ActionDef& def, const Params& params, const ActionValues& values);
// "'<key>' is not a known key; known: <the text argument and the arguments>".
std::string unknownKey(const ActionDef& def, std::string_view key);
// One value of argument `key` (which must exist), its message prefixed by `who` instead of
// the spec's name ("--drop-sphere radius").
std::string checkActionValue(const ActionDef& def, const Params& params, std::string_view key, double v,
                             std::string_view who);
// The value of `key`: the one given, else its spec's default.
double actionValue(const ActionDef& def, const Params& params, const ActionValues& values, std::string_view key);
// Checks and runs the action named `name` on `host`.
ActionResult runAction(std::string_view name, ActionHost& host, const Params& params, const ActionInput& input);

// The typed specs the actions build (checked; "" or the message). `values` as act() takes
// them; unset keys take their defaults.
std::string shotWith(const Params& params, const ActionValues& values, ShotSpec& out);
std::string fishWith(const Params& params, const ActionValues& values, FishSpec& out);
std::string dropWith(const Params& params, const ActionValues& values, SphereDropSpec& out);
std::string dentWith(const Params& params, const ActionValues& values, DentSpec& out);
// `kind`: a placeable kind's name (buoy|boat|duck|mesh).
std::string floatWith(const Params& params, const std::string& kind, const ActionValues& values, FloatSpec& out);
std::string lineWith(const Params& params, const ActionValues& values, LineSpec& out);
// loadMesh's options (size, density, spheres): what the page's mesh worker checks with.
std::string meshOptionsWith(const Params& params, const ActionValues& values, CustomObjectOptions& out);
// The same for another row with line's arguments (intensityLine), its messages naming `who`.
std::string lineWith(const Params& params, const ActionValues& values, LineSpec& out, const char* who);
// A wave-lab action's item (wall, slits, block, disc, medium, source, lineSource): the keys
// its kind (and a medium's shape, a source's wave: `text`) reads, the geometry's keys all
// given, then checkLabItem.
std::string labItemWith(const ActionDef& def, const Params& params, const ActionInput& input, LabItem& out);

}  // namespace sumyeon
