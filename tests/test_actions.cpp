// The action table (core/action_table.h) walked row by row: every action runs on a scene and
// does what it says; every argument refuses a value out of its range with the one message
// (its name, the value, the range); water-sim's action flags give the same range in the same
// format; the window keys are distinct. The web front ends are walked the same way by
// tests/web/actions.test.mjs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "core/action_table.h"
#include "core/scene_actions.h"
#include "tools/sim_cli.h"

using namespace sumyeon;

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == ',') out.emplace_back();
    else out.back() += c;
  }
  return out;
}

std::string parseError(std::vector<std::string> args) {
  args.insert(args.begin(), "water-sim");
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  SimOptions o;
  std::string error;
  bool ok = parseSimArgs(static_cast<int>(argv.size()), argv.data(), o, error);
  return ok ? "" : error;
}

// A value just outside the spec's range.
double outside(const ParamSpec& spec) { return spec.max + std::max(1.0, std::fabs(spec.max)); }

}  // namespace

TEST(ActionTable, EveryRowIsComplete) {
  std::set<std::string> names;
  for (const ActionDef& d : allActions()) {
    SCOPED_TRACE(d.name);
    EXPECT_TRUE(names.insert(d.name).second) << "the name twice";
    EXPECT_GT(std::string(d.help).size(), 10u);
    EXPECT_GT(std::string(d.helpKo).size(), 10u);
    ASSERT_NE(d.run, nullptr);
    Params p;
    for (const ActionArg& a : d.args) {
      SCOPED_TRACE(a.name);
      EXPECT_FALSE(std::string(a.help).empty());
      EXPECT_FALSE(std::string(a.helpKo).empty());
      ParamSpec s = a.spec(p);
      EXPECT_LE(s.min, s.def);
      EXPECT_LE(s.def, s.max);
    }
    if (d.flagArgs) {
      EXPECT_EQ(split(d.flagArgs).size(), split(d.flagLabels).size());
      for (const std::string& key : split(d.flagArgs)) EXPECT_NE(findArg(d, key), nullptr) << key;
    }
  }
  // The actions the JS API, the embed protocol and the issue name.
  for (const char* n : {"fire", "jumpFish", "drop", "dent", "add", "loadMesh", "step", "line"})
    EXPECT_NE(findAction(n), nullptr) << n;
}

// Ranges known from outside the table: the README's and the paper's numbers at the defaults
// (grid 256 on 20 m: spacing 20/255 m).
TEST(ActionTable, RangesAtTheDefaults) {
  Params p;
  auto spec = [&](const char* action, const char* key) { return findArg(*findAction(action), key)->spec(p); };
  EXPECT_EQ(spec("dent", "radius").min, 20.0 / 255.0);
  EXPECT_EQ(spec("dent", "radius").max, 10.0);
  EXPECT_EQ(spec("dent", "radius").def, 0.5);
  EXPECT_EQ(spec("dent", "depth").def, 0.2);
  EXPECT_EQ(spec("drop", "radius").min, 0.05);
  EXPECT_EQ(spec("drop", "height").max, 50.0);
  EXPECT_EQ(spec("add", "x").min, -10.0);
  EXPECT_EQ(spec("step", "n").max, 100000.0);
  EXPECT_EQ(spec("line", "row").max, 255.0);
  EXPECT_EQ(spec("fire", "elevation").max, 89.0);
  EXPECT_EQ(spec("loadMesh", "spheres").max, 64.0);
}

// Every argument (but line's, whose shapes checkLine words) refuses a value out of its range
// with "<name>: '<value>' is out of range <range>", and changes nothing.
TEST(ActionTable, EveryArgumentRefusesOutOfRange) {
  for (const ActionDef& d : allActions()) {
    if (std::string(d.name) == "line" || std::string(d.name) == "intensityLine") continue;  // the line read's own words
    for (const ActionArg& a : d.args) {
      SCOPED_TRACE(std::string(d.name) + " " + a.name);
      Params p;
      Scene scene(p);
      SceneActionHost host(scene);
      ParamSpec s = a.spec(p);
      double bad = outside(s);
      ActionResult r = runAction(d.name, host, p, ActionInput{{{a.name, bad}}, "", ""});
      std::string want = std::string(s.name) + ": '" + formatNumber(bad) + "' is out of range " + rangeText(s);
      EXPECT_EQ(r.error.rfind(want, 0), 0u) << r.error << "\nwanted: " << want;
      EXPECT_TRUE(scene.bodies().empty());
      EXPECT_EQ(scene.steps(), 0);
    }
    Params p;
    Scene scene(p);
    SceneActionHost host(scene);
    ActionResult r = runAction(d.name, host, p, ActionInput{{{"colour", 1}}, "", ""});
    EXPECT_EQ(r.error.rfind("'colour' is not a known key; known: ", 0), 0u) << d.name << ": " << r.error;
  }
}

// water-sim's action flags: each value out of range gives the table's range, in the same
// format, named by the flag and the value's label.
TEST(ActionTable, CliFlagsGiveTheTablesRanges) {
  Params p;
  for (const ActionDef& d : allActions()) {
    if (!d.flag || !d.flagArgs) continue;
    std::vector<std::string> keys = split(d.flagArgs), labels = split(d.flagLabels);
    std::vector<std::string> good;
    for (const std::string& k : keys) good.push_back(formatNumber(findArg(d, k)->spec(p).def));
    auto join = [&](const std::vector<std::string>& v) {
      std::string out = d.textArg ? "buoy" : "";
      for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
      return out;
    };
    EXPECT_EQ(parseError({std::string("--") + d.flag, join(good)}), "") << d.flag;
    for (size_t i = 0; i < keys.size(); ++i) {
      SCOPED_TRACE(std::string(d.flag) + " " + keys[i]);
      ParamSpec s = findArg(d, keys[i])->spec(p);
      std::vector<std::string> bad = good;
      bad[i] = formatNumber(outside(s));
      std::string want = "--" + std::string(d.flag) + " " + labels[i] + ": '" + bad[i] + "' is out of range " + rangeText(s);
      std::string got = parseError({std::string("--") + d.flag, join(bad)});
      EXPECT_EQ(got.rfind(want, 0), 0u) << got << "\nwanted: " << want;
      // The page's act() says the same range for the same value.
      Scene scene(p);
      SceneActionHost host(scene);
      ActionResult r = runAction(d.name, host, p, ActionInput{{{keys[i], outside(s)}}, d.textArg ? "buoy" : "", ""});
      EXPECT_NE(r.error.find("is out of range " + rangeText(s)), std::string::npos) << r.error;
    }
  }
  // --<flag>-<arg>: the argument's own flag, the same range.
  EXPECT_EQ(parseError({"--mesh-spheres", "65"}).rfind("--mesh-spheres: '65' is out of range [1, 64]", 0), 0u);
  EXPECT_EQ(parseError({"--fish-heading", "400"}).rfind("--fish-heading: '400' is out of range [-360, 360] deg", 0), 0u);
}

// Each action does what it says on a scene (expected values from the physics, not the table).
TEST(ActionTable, ActionsRunOnTheScene) {
  Params p;
  p.setText(ParamId::Grid, "64");
  p.setText(ParamId::Size, "10");
  Scene scene(p);
  SceneActionHost host(scene);
  ActionResult dent = runAction("dent", host, p, ActionInput{{{"depth", 0.3}, {"radius", 1}}, "", ""});
  ASSERT_EQ(dent.error, "");
  std::vector<float> h;
  scene.heights(h);
  EXPECT_NEAR(*std::min_element(h.begin(), h.end()), -0.3, 0.01);  // the dent's depth at its centre
  ActionResult row = runAction("line", host, p, ActionInput{{{"row", 32}}, "", ""});
  ASSERT_EQ(row.error, "");
  ASSERT_EQ(row.samples.size(), 64u);
  EXPECT_EQ(row.samples[32], h[32 * 64 + 32]);
  EXPECT_EQ(runAction("step", host, p, ActionInput{{{"n", 7}}, "", ""}).error, "");
  EXPECT_EQ(scene.steps(), 7);
  EXPECT_EQ(runAction("step", host, p, ActionInput{{{"n", 1.5}}, "", ""}).error,
            "step: '1.5' is out of range [0, 100000] (an integer)");
  ActionResult add = runAction("add", host, p, ActionInput{{{"x", 2}}, "boat", ""});
  ASSERT_EQ(add.error, "");
  ASSERT_EQ(scene.bodies().size(), 1u);
  EXPECT_EQ(scene.bodies()[0].id, add.id);
  EXPECT_FLOAT_EQ(scene.bodies()[0].position.x, 2.0f);
  EXPECT_EQ(runAction("add", host, p, ActionInput{{}, "submarine", ""}).error.rfind("kind: 'submarine' is not a kind that floats", 0), 0u);
  EXPECT_EQ(runAction("add", host, p, ActionInput{{}, "mesh", ""}).error,
            "kind: 'mesh' needs an object: load a mesh file first (loadMesh)");
  EXPECT_EQ(runAction("fire", host, p, ActionInput{}).error, "");
  EXPECT_EQ(runAction("drop", host, p, ActionInput{{{"radius", 0.2}}, "", ""}).error, "");
  EXPECT_EQ(scene.bodies().size(), 3u);
  EXPECT_EQ(runAction("wave", host, p, ActionInput{}).error.rfind("'wave' is not an action; actions: fire, ", 0), 0u);
}

// The window's keys: one action each, none the window keeps for itself (P pause, R reset,
// B spheres, Escape); Space fires and F makes the fish leap (web/README.md, Native window).
TEST(ActionTable, WindowKeysAreDistinct) {
  std::set<int> keys;
  for (const ActionDef& d : allActions()) {
    if (!d.key) continue;
    EXPECT_TRUE(keys.insert(d.key).second) << d.name;
    for (int own : {int('P'), int('R'), int('B'), 256}) EXPECT_NE(d.key, own) << d.name;
  }
  EXPECT_EQ(findAction("fire")->key, ' ');
  EXPECT_EQ(findAction("jumpFish")->key, 'F');
}
