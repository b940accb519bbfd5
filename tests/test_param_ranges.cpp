// Parameters and the scene against outside answers: every range's bounds from the committed
// fixture tests/fixtures/param_ranges.txt (hand-written from the docs, not from the table),
// the number syntax params.h documents ("an optional sign, digits with an optional fraction,
// an optional exponent; no spaces, no hex, no inf or nan, nothing that overflows or
// underflows"), messages with control characters, the sponge (zero width, its profile from
// the formula in height_field.h, after a change of border), which changes remake the water
// (scene.h: "A new grid or size resets the water"), and the line read's sample bound.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "core/height_field.h"
#include "core/line_read.h"
#include "core/params.h"
#include "core/scene.h"
#include "param_fixture.h"
#include "test_util.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

const double kInf = std::numeric_limits<double>::infinity();

ParamId idOf(const DocumentedRange& r) {
  auto id = findParam(r.name);
  EXPECT_TRUE(id.has_value()) << r.name;
  return id.value_or(ParamId::Grid);
}

}  // namespace

// The table says what the docs say: the same parameters, kinds, bounds, units and labels.
TEST(ParamRanges, TableMatchesTheDocumentedFixture) {
  std::vector<DocumentedRange> docs = documentedRanges();
  ASSERT_EQ(docs.size(), static_cast<size_t>(kParamCount)) << "a parameter without a documented range (or one too many)";
  std::set<std::string> seen;
  for (const DocumentedRange& r : docs) {
    EXPECT_TRUE(seen.insert(r.name).second) << r.name << " twice";
    const ParamSpec& s = paramSpec(idOf(r));
    EXPECT_EQ(std::string(s.name), r.name);
    if (r.choice) {
      ASSERT_NE(s.choices, nullptr) << r.name;
      EXPECT_EQ(std::string(s.choices), r.labels) << r.name;
      continue;
    }
    EXPECT_EQ(s.choices, nullptr) << r.name;
    EXPECT_EQ(s.min, r.min) << r.name;
    EXPECT_EQ(s.max, r.max) << r.name;
    EXPECT_EQ(s.integer, r.integer) << r.name;
    EXPECT_EQ(std::string(s.unit), r.unit) << r.name;
  }
}

// Both bounds accepted, the nearest doubles beyond them refused (and for an integer, the next
// integers and a half), each refusal naming the parameter and the documented range; a
// refused value changes nothing. Through set() and setText().
TEST(ParamRanges, BoundsAcceptedAndJustPastRefused) {
  for (const DocumentedRange& r : documentedRanges()) {
    ParamId id = idOf(r);
    if (r.choice) {
      // Every label in order, and nothing past them.
      Params p;
      std::vector<std::string> labels;
      std::stringstream ls(r.labels);
      for (std::string l; std::getline(ls, l, '|');) labels.push_back(l);
      for (size_t i = 0; i < labels.size(); ++i) {
        EXPECT_EQ(p.setText(id, labels[i]), "") << r.name << " " << labels[i];
        EXPECT_EQ(p.value(id), static_cast<double>(i)) << r.name;
        EXPECT_EQ(p.text(id), labels[i]);
      }
      std::string e = p.setText(id, labels[0] + "x");
      EXPECT_EQ(e, r.name + ": '" + labels[0] + "x' is not one of " + r.labels);
      EXPECT_FALSE(p.set(id, static_cast<double>(labels.size())).empty()) << r.name;
      EXPECT_FALSE(p.set(id, -1).empty()) << r.name;
      continue;
    }
    std::string range = "[" + r.minText + ", " + r.maxText + "]" + (r.unit.empty() ? "" : " " + r.unit) +
                        (r.integer ? " (an integer)" : "");
    Params p;
    EXPECT_EQ(p.set(id, r.min), "") << r.name;
    EXPECT_EQ(p.value(id), r.min) << r.name;
    EXPECT_EQ(p.set(id, r.max), "") << r.name;
    EXPECT_EQ(p.value(id), r.max) << r.name;
    EXPECT_EQ(p.setText(id, r.minText), "") << r.name;
    EXPECT_EQ(p.setText(id, r.maxText), "") << r.name;
    std::vector<double> past = {std::nextafter(r.min, -kInf), std::nextafter(r.max, kInf)};
    if (r.integer) past.insert(past.end(), {r.min - 1, r.max + 1, r.min + 0.5, r.max - 0.5});
    for (double v : past) {
      Params q;
      ASSERT_EQ(q.set(id, r.min + (r.integer ? 1 : 0)), "");
      double before = q.value(id);
      std::string e = q.set(id, v);
      EXPECT_EQ(e, r.name + ": '" + formatNumber(v) + "' is out of range " + range) << r.name << " " << v;
      EXPECT_EQ(q.value(id), before) << r.name;
      // As text (the nearest double written out in full); below 0 by the least subnormal
      // the text is not a decimal number at all (the syntax refuses subnormals).
      e = q.setText(id, formatNumber(v));
      bool subnormal = v != 0 && std::fabs(v) < std::numeric_limits<double>::min();
      EXPECT_EQ(e, r.name + ": '" + formatNumber(v) + (subnormal ? "' is not a decimal number; range " : "' is out of range ") +
                       range)
          << r.name << " " << v;
      EXPECT_EQ(q.value(id), before) << r.name;
    }
  }
}

// The number syntax's edge cases (params.h, parseDecimal). Expected values are the literals'.
TEST(ParamRanges, NumberSyntaxEdges) {
  struct Good { const char* text; double value; };
  const Good good[] = {
      {".5", 0.5}, {"5.", 5.0}, {"-.5", -0.5}, {"+.5e1", 5.0}, {"00.25", 0.25}, {"1e+0", 1.0},
      {"1E2", 100.0}, {"2.5e-3", 0.0025}, {"1e-307", 1e-307},
      {"2.2250738585072014e-308", 2.2250738585072014e-308},  // the least normal double
      {"1.7976931348623157e308", 1.7976931348623157e308},    // the largest double
      {"0e-999", 0.0}, {"0.000e400", 0.0}, {"-0", -0.0}, {"1e0000000000000000000002", 100.0},
  };
  for (const Good& g : good) {
    double v = 12345;
    EXPECT_TRUE(parseDecimal(g.text, v)) << "'" << g.text << "'";
    EXPECT_EQ(v, g.value) << "'" << g.text << "'";
  }
  double z = 1;
  ASSERT_TRUE(parseDecimal("-0", z));
  EXPECT_TRUE(std::signbit(z));
  const char* bad[] = {
      "", " ", "1 ", " 1", "1\t", "\n1", "1\n", "0x10", "0X1A", "0x", "0b1", ".", ".e1", "e1", "1e", "1e+", "1e-",
      "+", "-", "+-1", "-+1", "1.2.3", "1,5", "1e1.5", "5.abc", "1.0abc", "1d5", "1f", "inf", "infinity", "NaN",
      "1e-400", "-1e-400", "1e-308",  // 1e-308 is below the least normal: a subnormal
      ".5e-400", "0.5e-400", "-.05e-400", "0.0005e-400",  // a nonzero fraction underflows too
      "4.9e-324", "1e309", "1.7976931348623159e308", "-1e999", "1_0", "\xd9\xa3", "1e5e5", "++1",
  };
  for (const char* b : bad) {
    double v = 777;
    EXPECT_FALSE(parseDecimal(b, v)) << "'" << printable(b) << "'";
    EXPECT_EQ(v, 777) << "'" << printable(b) << "': a refused text leaves the output alone";
  }
  // Through a parameter: a refused text is "not a decimal number" and changes nothing.
  Params p;
  for (const char* b : {"", " 0.5", "0.5 ", ".", "0x1", "5.x"}) {
    EXPECT_EQ(p.setText(ParamId::Damping, b), std::string("dp: '") + b + "' is not a decimal number; range [0, 1]");
    EXPECT_EQ(p.damping(), 0.99f);
  }
  EXPECT_EQ(p.setText(ParamId::Damping, ".5"), "");
  EXPECT_EQ(p.value(ParamId::Damping), 0.5);
  EXPECT_EQ(p.setText(ParamId::Grid, "64."), "");
  EXPECT_EQ(p.grid(), 64);
  EXPECT_EQ(p.setText(ParamId::Grid, "6.4e1"), "");
  EXPECT_EQ(p.grid(), 64);
}

// Control characters in a value are escaped in the message (params.h printable(): "\n, \t or
// \xNN, so a message is one line"); DEL (0x7f) is a control character too; bytes of UTF-8
// text pass through.
TEST(ParamRanges, ControlCharactersAreEscapedInMessages) {
  Params p;
  std::string e = p.setText(ParamId::Damping, std::string("1\x01\x1b\r\x7f\n\t", 7));
  EXPECT_EQ(e, "dp: '1\\x01\\x1b\\x0d\\x7f\\n\\t' is not a decimal number; range [0, 1]");
  e = p.setText(ParamId::Kernel, std::string("is\0o", 4));
  EXPECT_EQ(e, "kernel: 'is\\x00o' is not one of 4|8|iso|custom|iwave");
  e = p.setText(ParamId::Boundary, "w\xc3\xa4ll");  // "wäll"
  EXPECT_EQ(e, "boundary: 'w\xc3\xa4ll' is not one of reflect|absorb");
  for (const std::string& m : {p.setText(ParamId::Grid, "\x1f"), p.setText(ParamId::Material, "\x7f")})
    for (unsigned char c : m) EXPECT_TRUE(c >= 0x20 && c != 0x7f) << printable(m);
}

// A long value is quoted by its first 80 bytes (params.h kQuoteMax), cut back to a whole UTF-8
// character, and its length: a 20 MB string gives a message of about 150 bytes (issue 24).
TEST(ParamRanges, LongValuesAreQuotedShort) {
  Params p;
  std::string e = p.setText(ParamId::Damping, std::string(20 * 1000 * 1000, 'x'));
  EXPECT_EQ(e, "dp: '" + std::string(80, 'x') + "... (20000000 bytes in all)' is not a decimal number; range [0, 1]");
  std::string korean;
  for (int i = 0; i < 40; i++) korean += "\xeb\xac\xbc";  // 26 whole characters (78 bytes) fit in 80
  e = p.setText(ParamId::Boundary, korean);
  std::string shown;
  for (int i = 0; i < 26; i++) shown += "\xeb\xac\xbc";
  EXPECT_EQ(e, "boundary: '" + shown + "... (120 bytes in all)' is not one of reflect|absorb");
  EXPECT_EQ(printable(std::string(80, 'y')), std::string(80, 'y'));
}

// A zero-width sponge: refused as a parameter (documented range [1, 256]); and a band of
// width 0 is no band: the friction b is 1 everywhere (height_field.h: "1 outside the band").
TEST(ParamRanges, ZeroWidthSponge) {
  Params p;
  EXPECT_EQ(p.set(ParamId::Sponge, 0), "sponge: '0' is out of range [1, 256] cells (an integer)");
  EXPECT_EQ(p.setText(ParamId::Sponge, "0"), "sponge: '0' is out of range [1, 256] cells (an integer)");
  StepOptions o{Kernel::Eight, 1.0f, Boundary::Absorb, 0, presetWeights(Kernel::Eight)};
  for (float b : spongeProfile(32, o)) EXPECT_EQ(b, 1.0f);
}

// The profile from the formula (height_field.h): at distance d < w from a border sigma =
// 0.5 ((w - d) / w)^2 and b = 1 / (1 + sigma / 2); 1 beyond the band and for reflect.
TEST(ParamRanges, SpongeProfileIsTheFormula) {
  for (int n : {32, 65})
    for (int w : {1, 4, 8}) {
      StepOptions o{Kernel::Eight, 1.0f, Boundary::Absorb, w, presetWeights(Kernel::Eight)};
      std::vector<float> prof = spongeProfile(n, o);
      ASSERT_EQ(prof.size(), static_cast<size_t>(n));
      for (int i = 0; i < n; ++i) {
        int d = std::min(i, n - 1 - i);
        double want = 1.0;
        if (d < w) {
          double u = static_cast<double>(w - d) / w, sigma = 0.5 * u * u;
          want = 1.0 / (1.0 + 0.5 * sigma);
        }
        EXPECT_NEAR(prof[static_cast<size_t>(i)], want, 1e-7) << "n " << n << " w " << w << " i " << i;
      }
      o.boundary = Boundary::Reflect;
      for (float b : spongeProfile(n, o)) EXPECT_EQ(b, 1.0f);
    }
}

// After a change of border (or of band width) a field steps with the new profile: the same
// state stepped by a field that ran absorb before, and by a fresh field, gives the same bits;
// and a border cell's next height is equation (2) with the band's b worked out here.
TEST(ParamRanges, SpongeProfileFollowsAChangeOfBorder) {
  const int n = 40;
  HeightField a(n, 10.0f);
  cosineDent(a, 4, 20, 0.5f, 6.0f);  // at the x border, so the band's cells move
  StepOptions absorb8{Kernel::Eight, 0.99f, Boundary::Absorb, 8, presetWeights(Kernel::Eight)};
  StepOptions reflect = absorb8;
  reflect.boundary = Boundary::Reflect;
  StepOptions absorb4 = absorb8;
  absorb4.sponge = 4;
  for (int s = 0; s < 5; ++s) a.step(absorb8);
  for (const StepOptions* next : {&reflect, &absorb4, &absorb8, &reflect}) {
    HeightField fresh(n, 10.0f);
    fresh.current() = a.current();
    fresh.previous() = a.previous();
    std::vector<float> cur = a.current(), prev = a.previous();
    a.step(*next);
    fresh.step(*next);
    EXPECT_EQ(a.current(), fresh.current()) << "border " << (next->boundary == Boundary::Absorb ? "absorb " : "reflect ")
                                            << next->sponge;
    // Cell (1, 20): distance 1 from the x border; b = profile[1] * profile[20], profile[20] = 1.
    double b = 1.0;
    if (next->boundary == Boundary::Absorb) {
      double u = static_cast<double>(next->sponge - 1) / next->sponge;
      b = 1.0 / (1.0 + 0.25 * u * u);
    }
    auto at = [&](int x, int y) { return static_cast<double>(cur[static_cast<size_t>(y * n + x)]); };
    double temp = 0.25 * (at(0, 19) + at(1, 19) + at(2, 19) + at(0, 20) + at(2, 20) + at(0, 21) + at(1, 21) + at(2, 21));
    double want = 0.99 * (b * temp - (2 * b - 1) * prev[static_cast<size_t>(20 * n + 1)]);
    EXPECT_NEAR(a.at(1, 20), want, 1e-6 * std::max(1.0, std::fabs(want))) << next->sponge;
  }
}

// scene.h: "A new grid or size resets the water". A new size with the same grid remakes it
// (water at rest, bodies gone, step count 0); Dp, the kernel, the border, the band, dt and
// the shot do not (the field's bits and the bodies stay).
TEST(ParamRanges, SceneRemakesTheWaterForGridAndSizeOnly) {
  Params base = ParamsBuilder().set(ParamId::Grid, 64).build();
  auto running = [&]() {
    auto s = std::make_unique<Scene>(base);
    s->addDent(0.0f, 0.0f, 0.3f, 2.0f);
    s->fire();
    for (int i = 0; i < 20; ++i) s->step();
    return s;
  };
  struct Change { const char* what; ParamId id; const char* text; bool remakes; };
  const Change changes[] = {
      {"size 30, same grid", ParamId::Size, "30", true},
      {"size 20.5, same grid", ParamId::Size, "20.5", true},
      {"grid 96", ParamId::Grid, "96", true},
      {"dp 0.9", ParamId::Damping, "0.9", false},
      {"kernel 4", ParamId::Kernel, "4", false},
      {"boundary reflect", ParamId::Boundary, "reflect", false},
      {"sponge 8", ParamId::Sponge, "8", false},
      {"dt 0.01", ParamId::Dt, "0.01", false},
      {"force 900", ParamId::Force, "900", false},
  };
  for (const Change& c : changes) {
    std::unique_ptr<Scene> s = running();
    std::vector<float> before;
    s->heights(before);
    ASSERT_GT(maxAbs(before), 0.0f);
    size_t bodies = s->bodies().size();
    ASSERT_EQ(bodies, 1u);
    Params next = base;
    ASSERT_EQ(next.setText(c.id, c.text), "") << c.what;
    s->setParams(next);
    std::vector<float> after;
    s->heights(after);
    if (c.remakes) {
      EXPECT_EQ(after.size(), static_cast<size_t>(next.grid() * next.grid())) << c.what;
      EXPECT_EQ(maxAbs(after), 0.0f) << c.what;
      EXPECT_EQ(s->steps(), 0) << c.what;
      EXPECT_TRUE(s->bodies().empty()) << c.what;
      EXPECT_FLOAT_EQ(s->worldOf(0), -0.5f * next.size()) << c.what;
    } else {
      EXPECT_EQ(after, before) << c.what;
      EXPECT_EQ(s->steps(), 20) << c.what;
      EXPECT_EQ(s->bodies().size(), bodies) << c.what;
    }
  }
}

// The line read's sample count is an integer in [1, kMaxLineSamples = 8192] (line_read.h):
// both bounds accepted, 0, -1 and 8193 refused naming the parameter and the range.
TEST(ParamRanges, LineReadSampleBound) {
  LineSpec s;
  s.kind = LineSpec::Kind::Segment;
  s.x0 = -1; s.x1 = 1;
  for (int n : {1, 2, 8192}) {
    s.samples = n;
    EXPECT_EQ(checkLine(s, 64, "line"), "") << n;
  }
  for (int n : {0, -1, 8193, 1 << 30}) {
    s.samples = n;
    EXPECT_EQ(checkLine(s, 64, "line"), "line: samples '" + std::to_string(n) + "' is out of range: an integer in [1, 8192]")
        << n;
  }
  // A row's index: [0, n - 1].
  LineSpec row;
  row.kind = LineSpec::Kind::Row;
  row.index = 63;
  EXPECT_EQ(checkLine(row, 64, "line"), "");
  row.index = 64;
  EXPECT_EQ(checkLine(row, 64, "line"), "line: row '64' is out of range: an integer in [0, 63] (the grid is 64)");
  row.index = -1;
  EXPECT_FALSE(checkLine(row, 64, "line").empty());
}
