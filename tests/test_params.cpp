// The one parameter set: every value is range-checked, errors name the parameter and its
// range, and a rejected value changes nothing. Also water-sim's argument parser.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/params.h"
#include "core/bodies.h"
#include "core/scene.h"
#include "tools/sim_cli.h"
#include "param_fixture.h"

using namespace sumyeon;
using sumyeon::test::DocumentedRange;
using sumyeon::test::documentedRanges;

namespace {

// `range`: the documented range as the message must print it ("[8, 4096]").
void expectRejected(Params& p, const ParamSpec& s, double v, const std::string& range) {
  Params before = p;
  std::string e = p.set(s.id, v);
  EXPECT_FALSE(e.empty()) << s.name << " accepted " << v;
  EXPECT_NE(e.find(s.name), std::string::npos) << e;
  EXPECT_NE(e.find(range), std::string::npos) << e;
  EXPECT_EQ(p.text(s.id), before.text(s.id)) << "rejected value changed " << s.name;
}

TEST(Params, DefaultsAreValidAndConsistent) {
  // The bounds are the documented ones (tests/fixtures/param_ranges.txt), not the table's own.
  Params p;
  for (const DocumentedRange& r : documentedRanges()) {
    const ParamSpec& s = paramSpec(*findParam(r.name));
    if (!r.choice) {
      EXPECT_GE(s.def, r.min) << s.name;
      EXPECT_LE(s.def, r.max) << s.name;
    }
    // Each default survives a round trip through its text form.
    EXPECT_EQ(p.setText(s.id, p.text(s.id)), "") << s.name;
  }
  EXPECT_EQ(Params().checkConsistency(), "");
}

TEST(Params, RejectsOutOfRangeNanAndInfinityForEveryNumber) {
  // Expected bounds from the committed fixture of documented ranges (not from the table).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const DocumentedRange& r : documentedRanges()) {
    if (r.choice) continue;
    const ParamSpec& s = paramSpec(*findParam(r.name));
    std::string range = "[" + r.minText + ", " + r.maxText + "]";
    Params p;
    double span = r.max - r.min;
    for (double bad : {r.min - 0.01 * span - 1e-9, r.max + 0.01 * span + 1e-9, nan, inf, -inf})
      expectRejected(p, s, bad, range);
    if (r.integer) expectRejected(p, s, r.min + 0.5, range);
    EXPECT_EQ(p.set(s.id, r.min), "") << s.name;
    EXPECT_EQ(p.set(s.id, r.max), "") << s.name;
    EXPECT_EQ(p.value(s.id), r.max);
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

// Numbers are decimal: sign, digits, fraction, exponent; nothing else, nothing that rounds to
// 0 or overflows. Expected values are the literals' own.
TEST(Params, ParseDecimalIsStrict) {
  double v = -1;
  for (const char* good : {"0", "-0", "+2", "12.5", ".5", "5.", "1e3", "1E-3", "-2.5e+2", "0e-999", "0.000"})
    EXPECT_TRUE(parseDecimal(good, v)) << good;
  EXPECT_TRUE(parseDecimal("-2.5e+2", v));
  EXPECT_EQ(v, -250.0);
  EXPECT_TRUE(parseDecimal(".5", v));
  EXPECT_EQ(v, 0.5);
  for (const char* bad : {"", " 96", "96 ", "\t1", "0x80", "0X80", "0x1p-10", "1e-400", "-1e-320",
                          "1e400", "inf", "-inf", "nan", "NAN", "1,5", "1e", "e5", ".", "-", "+",
                          "--1", "1..2", "1e+", "1e5.5", "١", "12abc", "1_000"})
    EXPECT_FALSE(parseDecimal(bad, v)) << "'" << bad << "'";
}

TEST(Params, SetTextRefusesNonDecimalNamingTheParameterAndRange) {
  Params p;
  for (const char* bad : {"0x80", " 96", "96 ", "1e-400", "abc"}) {
    std::string e = p.setText(ParamId::Grid, bad);
    EXPECT_EQ(e, std::string("grid: '") + bad +
                     "' is not a decimal number; range [8, 4096] vertices (an integer)");
    EXPECT_EQ(p.grid(), 256);
  }
  EXPECT_EQ(p.setText(ParamId::Damping, "1e-400"), "dp: '1e-400' is not a decimal number; range [0, 1]");
  EXPECT_EQ(p.damping(), 0.99f);
}

// The API's values: numbers and strings convert, any other JavaScript type is named.
TEST(Params, ApiValuesOfOtherTypesNameTheParameterAndWhatCame) {
  Params p;
  EXPECT_EQ(setFromApi(p, "grid", {"bigint", 0, "64"}),
            "grid: a bigint (64n) is not a number; range [8, 4096] vertices (an integer)");
  EXPECT_EQ(setFromApi(p, "grid", {"array", 0, "64"}),
            "grid: an array ('64') is not a number; range [8, 4096] vertices (an integer)");
  EXPECT_EQ(setFromApi(p, "dp", {"boolean", 0, "true"}), "dp: a boolean ('true') is not a number; range [0, 1]");
  EXPECT_EQ(setFromApi(p, "kernel", {"bigint", 0, "4"}), "kernel: a bigint (4n) is not one of the labels 4|8|iso|custom|iwave");
  EXPECT_EQ(p.grid(), 256);
  EXPECT_EQ(setFromApi(p, "grid", {"number", 64, ""}), "");
  EXPECT_EQ(p.grid(), 64);
  EXPECT_EQ(setFromApi(p, "grid", {"string", 0, "128"}), "");
  EXPECT_EQ(p.grid(), 128);
  EXPECT_EQ(setFromApi(p, "grid", {"string", 0, "0x80"}).rfind("grid: '0x80' is not a decimal number", 0), 0u);
  EXPECT_EQ(setFromApi(p, "af-mode", {"string", 0, "fixed"}).rfind("'af-mode' is not a parameter", 0), 0u);
}

// The drop's rules are one definition: the action table (radius, height) and the density
// parameter, the same for water-sim and the page.
TEST(Params, SphereDropRulesAreTheTables) {
  Params p;
  SphereDropSpec d = defaultSphereDrop(p);
  EXPECT_EQ(checkSphereDrop(d, p), "");
  EXPECT_FLOAT_EQ(d.radius, 0.3f);
  EXPECT_FLOAT_EQ(d.height, 2.0f);
  EXPECT_FLOAT_EQ(d.density, 1500.0f);
  auto with = [&](float SphereDropSpec::*field, float v) { SphereDropSpec x = d; x.*field = v; return checkSphereDrop(x, p); };
  EXPECT_EQ(with(&SphereDropSpec::radius, 0.04f), "radius: '0.03999999910593033' is out of range [0.05, 1] m");
  EXPECT_EQ(with(&SphereDropSpec::radius, 1.0f), "");
  EXPECT_EQ(with(&SphereDropSpec::radius, 1.5f), "radius: '1.5' is out of range [0.05, 1] m");
  EXPECT_EQ(with(&SphereDropSpec::height, 0.0f), "");
  EXPECT_EQ(with(&SphereDropSpec::height, 50.5f), "height: '50.5' is out of range [0, 50] m");
  EXPECT_EQ(with(&SphereDropSpec::density, 500.0f), "density: '500' is out of range [1100, 20000] kg/m^3");
  EXPECT_EQ(with(&SphereDropSpec::x, 10.5f), "x: '10.5' is out of range [-10, 10] m");
  EXPECT_EQ(with(&SphereDropSpec::z, std::nanf("")), "z: 'nan' is out of range [-10, 10] m");
  // water-sim says the same, with its flag in front.
  std::vector<const char*> args = {"water-sim", "--drop-sphere", "0,0,0.3,2"};
  SimOptions o;
  std::string e;
  ASSERT_TRUE(parseSimArgs(3, args.data(), o, e)) << e;
  ASSERT_TRUE(o.sphereDrop.has_value());
  EXPECT_FLOAT_EQ(o.sphereDrop->density, 1500.0f);
}

// Found by fuzz_query: text() printed dt's default 1/60 as 0.01666666667, which read back
// as another number. Every value now survives its text; a message is one line whatever the
// text (found by fuzz_values: a key with a newline).
TEST(Params, TextRoundTripsAndMessagesStayOneLine) {
  Params p, q;
  EXPECT_EQ(q.setText(ParamId::Dt, p.text(ParamId::Dt)), "");
  EXPECT_EQ(q.dt(), 1.0 / 60.0);
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(p.setText(ParamId::Damping, "1\n2"), "dp: '1\\n2' is not a decimal number; range [0, 1]");
  std::string e = setFromApi(p, "ker\nnel", {"number", 4, ""});
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_EQ(e.rfind("'ker\\nnel' is not a parameter", 0), 0u) << e;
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
      {{"--dp", "nan"}, "--dp: 'nan' is not a decimal number; range [0, 1]"},
      {{"--grid", "7"}, "--grid: '7' is out of range [8, 4096] vertices (an integer)"},
      {{"--kernel", "3"}, "--kernel: '3' is not one of 4|8"},
      {{"--boundary", "open"}, "--boundary: 'open' is not one of reflect|absorb"},
      {{"--steps", "-1"}, "--steps: '-1' is out of range [0, 10000000] (an integer)"},
      {{"--scenario", "boat"}, "--scenario: 'boat' is not one of none|drop|cannon|fish"},
      {{"--drop", "0,0,1"}, "--drop: expected X,Z,A,R (metres) as decimal numbers"},
      {{"--drop", "50,0,0.1,1"}, "--drop x: '50' is out of range [-10, 10] m"},
      {{"--drop", "0,0,-1,1"}, "--drop depth A: '-1' is out of range [0, 10] m"},
      {{"--probe", "1"}, "--probe: expected X,Z (metres) as decimal numbers"},
      {{"--af", "2"}, "--af: '2' is out of range [-1, 1]"},
      {{"--af-mode", "auto"}, "--af-mode: 'auto' is not one of fixed|physical"},
      {{"--elevation", "95"}, "--elevation: '95' is out of range [0, 89] deg"},
      {{"--radius", "0"}, "--radius: '0' is out of range [0.05, 1] m"},
      {{"--drop-sphere", "0,0,0,1"}, "--drop-sphere radius: '0' is out of range [0.05, 1] m"},
      {{"--fish", "0"}, "--fish: expected X,Z (metres) as decimal numbers"},
      {{"--png-step", "5", "--steps", "2", "--png", "x.png"}, "--png-step: '5' is out of range [0, 2] (an integer) (--steps)"},
      {{"--grid", "32", "--sponge", "16"}, "--sponge: '16' is out of range: at most grid/4 = 8"},
      {{"--frobnicate"}, "unknown flag '--frobnicate'"},
      {{"--csv", ""}, "--csv: needs a value, got ''"},
      {{"--drop", "0,0,0.1,0.01"}, "--drop radius R: '0.01' is out of range [0.0784313725490196, 10] m"},
      {{"--drop-sphere", "0,0,0.001,1"}, "--drop-sphere radius: '0.001' is out of range [0.05, 1] m"},
      {{"--drop-sphere", "0,0,1.5,1"}, "--drop-sphere radius: '1.5' is out of range [0.05, 1] m"},
      {{"--drop-sphere", "0,0,0.3,60"}, "--drop-sphere height: '60' is out of range [0, 50] m"},
      {{"--density", "1200", "--drop-sphere", "0,0,0.3,2", "--density", "1300"}, "--density: given twice ('1200', then '1300')"},
      {{"--hash", "--hash"}, "--hash: given twice"},
      {{"--grid", "0x80"}, "--grid: '0x80' is not a decimal number; range [8, 4096] vertices (an integer)"},
      {{"--grid", " 96"}, "--grid: ' 96' is not a decimal number"},
      {{"--grid", "96 "}, "--grid: '96 ' is not a decimal number"},
      {{"--dt", "0x1p-10"}, "--dt: '0x1p-10' is not a decimal number; range [0.0001, 0.1] s"},
      {{"--dp", "1e-400"}, "--dp: '1e-400' is not a decimal number; range [0, 1]"},
      {{"--dp", "inf"}, "--dp: 'inf' is not a decimal number"},
      {{"--steps", "1e999"}, "--steps: '1e999' is not a decimal number"},
      {{"--fish-heading", "400"}, "--fish-heading: '400' is out of range [-360, 360] deg"},
      {{"--probe", "0x1,0"}, "--probe: expected X,Z (metres) as decimal numbers, got '0x1,0'"},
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

// Issue 20 item 9: a preset sets every value the paper names for it, whatever was set before:
// the cannon preset after the fish's left AF at -0.3 when presets listed only what differs
// from the defaults. The paper (section V): cannon AF 0, Dp 0.95; fish AF -0.3, Dp 0.90; AF a
// given number (fixed mode) in both.
TEST(ScenarioPresets, EachAfterAnyOtherOrAnyValuesGivesThePapersValues) {
  struct Paper {
    Scenario scenario;
    double af, dp;
  };
  const Paper paper[] = {{Scenario::Cannon, 0.0, 0.95}, {Scenario::Fish, -0.3, 0.90}};
  // Where a preset may be applied: the defaults, values unlike either preset's, and each
  // preset applied on top of those two.
  Params odd;
  ASSERT_EQ(odd.set(ParamId::AccelFactor, 0.7), "");
  ASSERT_EQ(odd.set(ParamId::Damping, 0.5), "");
  ASSERT_EQ(odd.setText(ParamId::AfMode, "physical"), "");
  ASSERT_EQ(odd.setText(ParamId::Kernel, "4"), "");
  ASSERT_EQ(odd.set(ParamId::Force, 900), "");
  std::vector<std::pair<std::string, Params>> starts = {{"defaults", Params()}, {"odd values", odd}};
  for (const Paper& before : paper)
    for (size_t k = 0, count = starts.size(); k < count; ++k) {
      Params p = starts[k].second;
      applyScenarioPreset(p, before.scenario);
      starts.push_back({std::string(scenarioName(before.scenario)) + " after " + starts[k].first, p});
    }
  for (const auto& [name, start] : starts)
    for (const Paper& want : paper) {
      Params p = start;
      applyScenarioPreset(p, want.scenario);
      std::string where = std::string(scenarioName(want.scenario)) + " after " + name;
      EXPECT_EQ(p.value(ParamId::AccelFactor), want.af) << where;
      EXPECT_EQ(p.value(ParamId::Damping), want.dp) << where;
      EXPECT_EQ(p.afMode(), AfMode::Fixed) << where;
      // Nothing else changes: the kernel, the shot and the rest are the caller's.
      for (const ParamSpec& s : allParamSpecs()) {
        if (s.id != ParamId::AccelFactor && s.id != ParamId::Damping && s.id != ParamId::AfMode) {
          EXPECT_EQ(p.value(s.id), start.value(s.id)) << where << ": " << s.name;
        }
      }
    }
  // The list the web API's presets() hands out names exactly those three, for both presets.
  for (const Paper& want : paper) {
    std::vector<ParamId> ids;
    for (const PresetValue& v : scenarioPreset(want.scenario)) ids.push_back(v.id);
    std::sort(ids.begin(), ids.end());
    EXPECT_EQ(ids, (std::vector<ParamId>{ParamId::Damping, ParamId::AccelFactor, ParamId::AfMode}))
        << scenarioName(want.scenario);
  }
  // The scenarios without a preset set nothing.
  for (Scenario s : {Scenario::None, Scenario::Drop, Scenario::Float}) {
    Params p = odd;
    applyScenarioPreset(p, s);
    EXPECT_TRUE(scenarioPreset(s).empty()) << scenarioName(s);
    for (const ParamSpec& spec : allParamSpecs()) EXPECT_EQ(p.value(spec.id), odd.value(spec.id)) << spec.name;
  }
}

}  // namespace
