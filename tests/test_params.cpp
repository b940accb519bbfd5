// The one parameter set: every value is range-checked, errors name the parameter and its
// range, and a rejected value changes nothing. Also water-sim's argument parser.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/params.h"
#include "tools/sim_cli.h"

using namespace sumyeon;

namespace {

void expectRejected(Params& p, const ParamSpec& s, double v) {
  Params before = p;
  std::string e = p.set(s.id, v);
  EXPECT_FALSE(e.empty()) << s.name << " accepted " << v;
  EXPECT_NE(e.find(s.name), std::string::npos) << e;
  EXPECT_NE(e.find(rangeText(s)), std::string::npos) << e;
  EXPECT_EQ(p.text(s.id), before.text(s.id)) << "rejected value changed " << s.name;
}

TEST(Params, DefaultsAreValidAndConsistent) {
  Params p;
  for (const ParamSpec& s : allParamSpecs()) {
    EXPECT_GE(s.def, s.min) << s.name;
    EXPECT_LE(s.def, s.max) << s.name;
    // Each default survives a round trip through its text form.
    EXPECT_EQ(p.setText(s.id, p.text(s.id)), "") << s.name;
  }
  EXPECT_EQ(Params().checkConsistency(), "");
}

TEST(Params, RejectsOutOfRangeNanAndInfinityForEveryNumber) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const ParamSpec& s : allParamSpecs()) {
    if (s.choices) continue;
    Params p;
    double span = s.max - s.min;
    for (double bad : {s.min - 0.01 * span - 1e-9, s.max + 0.01 * span + 1e-9, nan, inf, -inf})
      expectRejected(p, s, bad);
    if (s.integer) expectRejected(p, s, s.min + 0.5);
    EXPECT_EQ(p.set(s.id, s.min), "") << s.name;
    EXPECT_EQ(p.set(s.id, s.max), "") << s.name;
    EXPECT_EQ(p.value(s.id), s.max);
  }
}

TEST(Params, ChoicesAcceptTheirLabelsOnly) {
  Params p;
  EXPECT_EQ(p.setText(ParamId::Kernel, "4"), "");
  EXPECT_EQ(p.kernel(), Kernel::Four);
  EXPECT_EQ(p.set(ParamId::Kernel, 8), "");
  EXPECT_EQ(p.kernel(), Kernel::Eight);
  EXPECT_EQ(p.setText(ParamId::Boundary, "reflect"), "");
  EXPECT_EQ(p.boundary(), Boundary::Reflect);
  EXPECT_EQ(p.setText(ParamId::AfMode, "physical"), "");
  EXPECT_EQ(p.afMode(), AfMode::Physical);
  for (auto [id, bad] : {std::pair{ParamId::Kernel, "5"}, {ParamId::Boundary, "wall"},
                         {ParamId::AfMode, ""}, {ParamId::Backend, "webgpu"}}) {
    Params before = p;
    std::string e = p.setText(id, bad);
    EXPECT_NE(e.find(paramSpec(id).choices), std::string::npos) << e;
    EXPECT_NE(e.find(paramSpec(id).name), std::string::npos) << e;
    EXPECT_EQ(p.text(id), before.text(id));
  }
  Params q;
  EXPECT_FALSE(q.set(ParamId::Kernel, 6).empty());
  EXPECT_FALSE(q.set(ParamId::Kernel, std::nan("")).empty());
  EXPECT_FALSE(q.setText(ParamId::Damping, "0.5x").empty());
  EXPECT_FALSE(q.setText(ParamId::Damping, "").empty());
}

TEST(Params, SpongeMustFitTheGrid) {
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 32), "");
  ASSERT_EQ(p.set(ParamId::Sponge, 16), "");
  std::string e = p.checkConsistency();
  EXPECT_NE(e.find("sponge"), std::string::npos);
  EXPECT_NE(e.find("grid/4 = 8"), std::string::npos) << e;
}

TEST(Params, FindsByNameAndFlag) {
  EXPECT_EQ(findParam("afMode"), ParamId::AfMode);
  EXPECT_EQ(findParam("af-mode"), ParamId::AfMode);
  EXPECT_EQ(findParam("dp"), ParamId::Damping);
  EXPECT_FALSE(findParam("nonsense").has_value());
}

// water-sim's parser: each bad flag fails with a message naming the flag and its range.
std::string parseError(std::vector<const char*> args) {
  args.insert(args.begin(), "water-sim");
  SimOptions o;
  std::string error;
  bool ok = parseSimArgs(static_cast<int>(args.size()), args.data(), o, error);
  return ok ? "" : error;
}

TEST(SimCli, BadArgumentsNameTheFlagAndRange) {
  struct Case { std::vector<const char*> args; const char* expect; };
  const Case cases[] = {
      {{"--dp", "1.5"}, "--dp: '1.5' is out of range [0, 1]"},
      {{"--dp", "nan"}, "--dp: 'nan' is out of range [0, 1]"},
      {{"--grid", "7"}, "--grid: '7' is out of range [8, 4096] vertices (an integer)"},
      {{"--kernel", "3"}, "--kernel: '3' is not one of 4|8"},
      {{"--boundary", "open"}, "--boundary: 'open' is not one of reflect|absorb"},
      {{"--steps", "-1"}, "--steps: '-1' is out of range: an integer in [0, 10000000]"},
      {{"--scenario", "boat"}, "--scenario: 'boat' is not one of none|drop|cannon|fish"},
      {{"--drop", "0,0,1"}, "--drop: expected X,Z,A,R (metres)"},
      {{"--drop", "50,0,0.1,1"}, "--drop: x and z must be in [-10, 10] m"},
      {{"--drop", "0,0,-1,1"}, "--drop: depth A must be in (0, 10] m"},
      {{"--probe", "1"}, "--probe: expected X,Z (metres)"},
      {{"--af", "2"}, "--af: '2' is out of range [-1, 1]"},
      {{"--af-mode", "auto"}, "--af-mode: 'auto' is not one of fixed|physical"},
      {{"--elevation", "95"}, "--elevation: '95' is out of range [0, 89] deg"},
      {{"--radius", "0"}, "--radius: '0' is out of range [0.05, 1] m"},
      {{"--drop-sphere", "0,0,0,1"}, "--drop-sphere: radius R must be in [0.05, 2] m"},
      {{"--fish", "0"}, "--fish: expected X,Z (metres)"},
      {{"--png-step", "5", "--steps", "2", "--png", "x.png"}, "--png-step: 5 is out of range"},
      {{"--grid", "32", "--sponge", "16"}, "--sponge: '16' is out of range: at most grid/4 = 8"},
      {{"--frobnicate"}, "unknown flag '--frobnicate'"},
      {{"--csv", ""}, "--csv: needs a value, got ''"},
      {{"--drop", "0,0,0.1,0.01"}, "--drop: radius R must be in [0.0784314, 10] m"},
      {{"--drop-sphere", "0,0,0.001,1"}, "--drop-sphere: radius R must be in [0.05, 2] m"},
      {{"--density", "500"}, "--density: '500' is out of range [1100, 20000] kg/m^3"},
      {{"--dp"}, "--dp: missing value"},
  };
  for (const Case& c : cases) {
    std::string e = parseError(c.args);
    EXPECT_EQ(e.rfind(c.expect, 0), 0u) << "got: " << e << "\nwanted: " << c.expect;
  }
}

TEST(SimCli, FishFlagImpliesTheFishScenario) {
  std::vector<const char*> args = {"water-sim", "--fish", "2,1"};
  SimOptions o;
  std::string e;
  ASSERT_TRUE(parseSimArgs(3, args.data(), o, e)) << e;
  EXPECT_EQ(o.scenario, Scenario::Fish);
  EXPECT_FLOAT_EQ(o.params.accelFactor(), -0.3f);
  EXPECT_FLOAT_EQ(o.fishX, 2.0f);
}

TEST(Params, ReflectingBorderIgnoresTheSponge) {
  Params p;
  ASSERT_EQ(p.set(ParamId::Grid, 32), "");
  EXPECT_FALSE(p.checkConsistency().empty());  // absorb with a 16-cell band on 32 cells
  ASSERT_EQ(p.setText(ParamId::Boundary, "reflect"), "");
  EXPECT_EQ(p.checkConsistency(), "");
}

TEST(SimCli, ScenarioPresetsYieldToExplicitFlags) {
  std::vector<const char*> cannon = {"water-sim", "--scenario", "cannon"};
  SimOptions o;
  std::string e;
  ASSERT_TRUE(parseSimArgs(3, cannon.data(), o, e)) << e;
  EXPECT_FLOAT_EQ(o.params.damping(), 0.95f);
  EXPECT_FLOAT_EQ(o.params.accelFactor(), 0.0f);
  std::vector<const char*> fish = {"water-sim", "--scenario", "fish", "--dp", "0.5"};
  SimOptions f;
  ASSERT_TRUE(parseSimArgs(5, fish.data(), f, e)) << e;
  EXPECT_FLOAT_EQ(f.params.damping(), 0.5f);
  EXPECT_FLOAT_EQ(f.params.accelFactor(), -0.3f);
}

}  // namespace
