// The parameter table and its validation (see params.h).
#include "core/params.h"

#include <cerrno>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace sumyeon {
namespace {

using P = ParamId;
// name, flag, unit, default, min, max, integer, choices, help
const std::array<ParamSpec, kParamCount> kSpecs = {{
    {P::Grid, "grid", "grid", "vertices", 256, 8, 4096, true, nullptr,
     "height-field vertices per side (N x N)"},
    {P::Size, "size", "size", "m", 20, 1, 1000, false, nullptr, "side of the water square"},
    {P::Dt, "dt", "dt", "s", 1.0 / 60.0, 1e-4, 0.1, false, nullptr, "fixed simulation step"},
    {P::Damping, "dp", "dp", "", 0.99, 0, 1, false, nullptr,
     "paper: Dp, wave lifetime (0 = gone next step, 1 = never dies)"},
    {P::Kernel, "kernel", "kernel", "", 1, 0, 4, true, "4|8|iso|custom|iwave",
     "3x3 filter C(i,j): 4-neighbour (1/2 on axes), 8-neighbour (1/4 on all), iso "
     "(2 delta + c^2 L9), custom (the weights w00..w22) or iwave (2 delta - beta G)"},
    {P::IsoSpeed, "isoSpeed", "iso-speed", "cells/step", 0.7, 0.01, 1, false, nullptr,
     "kernel iso: the long-wave speed c (stable at Dp 1 up to sqrt(3)/2 = 0.866)"},
    {P::IwaveGain, "iwaveGain", "iwave-gain", "", 1, 0.01, 2, false, nullptr,
     "kernel iwave: beta = g dt^2 / dx, the gain of the radius-1 vertical derivative "
     "(stable at Dp 1 up to 1.244)"},
    {P::W00, "w00", "w00", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(-1,-1), row z-1, column x-1"},
    {P::W01, "w01", "w01", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(0,-1), row z-1, column x"},
    {P::W02, "w02", "w02", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(1,-1), row z-1, column x+1"},
    {P::W10, "w10", "w10", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(-1,0), row z, column x-1"},
    {P::W11, "w11", "w11", "", 0, -4, 4, false, nullptr, "kernel custom: C(0,0), the centre"},
    {P::W12, "w12", "w12", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(1,0), row z, column x+1"},
    {P::W20, "w20", "w20", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(-1,1), row z+1, column x-1"},
    {P::W21, "w21", "w21", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(0,1), row z+1, column x"},
    {P::W22, "w22", "w22", "", 0.25, -4, 4, false, nullptr, "kernel custom: C(1,1), row z+1, column x+1"},
    {P::AllowUnstable, "allowUnstable", "allow-unstable", "", 0, 0, 1, true, "no|yes",
     "yes: run a filter the stability check refuses (it is stopped, and reported, once it blows up)"},
    {P::Boundary, "boundary", "boundary", "", 1, 0, 1, true, "reflect|absorb",
     "border: reflect (pool walls) or absorb (open water, sponge band)"},
    {P::Sponge, "sponge", "sponge", "cells", 16, 1, kMaxSponge, true, nullptr,
     "width of the absorbing band"},
    {P::AccelFactor, "af", "af", "", 0, -1, 1, false, nullptr,
     "paper: AF, the acceleration factor of equation (3) in fixed mode"},
    {P::AfMode, "afMode", "af-mode", "", 0, 0, 1, true, "fixed|physical",
     "AF as given (fixed) or from mass and speed at contact (physical)"},
    {P::AfCoeff, "afCoeff", "af-coeff", "", 0.075, 0, 1, false, nullptr,
     "physical AF = afCoeff * ln(mass * speed / afRef), clamped to [-1, 1]"},
    {P::AfRef, "afRef", "af-ref", "kg m/s", 1000, 1, 1000000, false, nullptr,
     "physical AF: the momentum at contact whose AF is 0 (the paper's shell)"},
    {P::AfForm, "afForm", "af-form", "", 2, 0, 3, true, "offset|push|body|share",
     "equation (3): how h[t-1] changes under a sphere (offset: the rejected first form)"},
    {P::Softness, "softness", "softness", "cells", 3, 0, 4, false, nullptr,
     "width of the smooth edge of a sphere's footprint (0 = the hard per-vertex edge)"},
    {P::Volume, "volume", "volume", "", 0, 0, 1, true, "keep|free",
     "keep: what a sphere pushes aside goes to a rim around it; free: it is lost"},
    {P::Elevation, "elevation", "elevation", "deg", 30, 0, 89, false, nullptr,
     "cannon launch angle above the horizon"},
    {P::Azimuth, "azimuth", "azimuth", "deg", 0, -80, 80, false, nullptr,
     "cannon steering angle, from +z (across the water) toward +x"},
    {P::Force, "force", "force", "N s", 850, 10, 5000, false, nullptr,
     "launch impulse J; the shell leaves at v0 = J / mass"},
    {P::Radius, "radius", "radius", "m", 0.25, 0.05, 1, false, nullptr, "shell radius"},
    {P::Density, "density", "density", "kg/m^3", 1500, 1100, 20000, false, nullptr,
     "shell density (heavier than water, so it sinks); mass = density * 4/3 pi r^3"},
    {P::Material, "material", "material", "", 0, 0, 5, true, "custom|brick|stone|iron|steel|lead",
     "shell material: custom uses density; brick 1900, stone 2600, iron 7200, steel 7850, lead 11340 kg/m^3"},
    {P::FishSpeed, "fishSpeed", "fish-speed", "m/s", 6, 0.5, 15, false, nullptr,
     "speed at which the fish leaves its start point"},
    {P::FishAngle, "fishAngle", "fish-angle", "deg", 60, 10, 85, false, nullptr,
     "fish leap angle above the horizon"},
    {P::FishSpheres, "fishSpheres", "fish-spheres", "", 0, 0, 3, true, "paper|fit3|fit8|fit16",
     "the fish's bounding spheres: the paper's three (Figure 9), or 3, 8 or 16 fitted to its mesh"},
    {P::StepsPerFrame, "stepsPerFrame", "steps-per-frame", "steps", 8, 1, 64, true, nullptr,
     "fixed-step clock: most steps taken for one displayed frame"},
    {P::Backend, "backend", "backend", "", 0, 0, 2, true, "auto|gpu|cpu",
     "where the convolution runs in the browser (auto picks gpu when it can)"},
    {P::Resolution, "resolution", "resolution", "", 0, 0, 1, false, nullptr,
     "drawing buffer as a share of devicePixelRatio: 0 adapts it (0.4 to 1), and the water mesh, to hold the frame rate"},
    {P::Caustics, "caustics", "caustics", "", 1, 0, 1, true, "off|on",
     "the sun's light refracted by the waves onto the pool floor, bright where they focus it (drawing only)"},
    {P::Underwater, "underwater", "underwater", "", 1, 0, 1, true, "off|on",
     "on: the camera may go below the surface (pitch under 0) and sees the pool from inside (drawing only)"},
    {P::Snapshot, "snapshot", "snapshot", "", 0, 0, 2, true, "auto|read|mirror",
     "the GPU water's context-loss snapshot: read back from the GPU, or a CPU copy that follows "
     "every step (auto: the copy on a software rasteriser up to grid 1024; the page and the window)"},
    {P::FloatCoupling, "floatCoupling", "float-coupling", "", 1, 0, 1, true, "pressure|imprint",
     "how a floater presses on the water: pressure (the water under it rests at its hull, so a "
     "floater at rest disturbs nothing) or imprint (Table 1's dent and rim, as a shell does)"},
}};

// The actions' values (ActionValue order). The id is unused (ParamId::Count).
const ParamSpec kActionSpecs[] = {
    {P::Count, "radius", "radius", "m", 0.3, 0.05, 1, false, nullptr, "a dropped sphere's radius"},
    {P::Count, "height", "height", "m", 2, 0, 50, false, nullptr,
     "a dropped sphere's start: its centre's height above the rest level"},
    {P::Count, "heading", "fish-heading", "deg", 0, -360, 360, false, nullptr,
     "the fish's leap direction, from +z toward +x"},
    {P::Count, "depth A", "drop", "m", 0.2, 0, 10, false, nullptr,
     "water-sim --drop: the depth of the cosine dent"},
    {P::Count, "x", "fish", "", 0.10, -0.5, 0.5, false, nullptr,
     "the page's fish: where it leaps unless told, x as a share of the side"},
    {P::Count, "z", "fish", "", -0.12, -0.5, 0.5, false, nullptr,
     "the page's fish: where it leaps unless told, z as a share of the side"},
    {P::Count, "heading", "fish-heading", "deg", -90, -360, 360, false, nullptr,
     "the page's fish: its heading unless told (west, across the default view)"},
    {P::Count, "heading", "float", "deg", 0, -360, 360, false, nullptr,
     "a floater's heading, from +z toward +x"},
    {P::Count, "height", "float", "m", 0, -2, 50, false, nullptr,
     "a floater's start: its centre of mass above the rest level (default: at its draft)"},
    {P::Count, "velocity", "float", "m/s", 0, -60, 60, false, nullptr,
     "a thrown floater's start velocity, each of vx, vy, vz"},
};
static_assert(sizeof kActionSpecs / sizeof kActionSpecs[0] == static_cast<size_t>(ActionValue::Count));

// Index of `label` in "a|b|c", or -1.
int choiceIndex(const char* choices, std::string_view label) {
  int index = 0;
  const char* start = choices;
  for (const char* c = choices;; ++c) {
    if (*c == '|' || *c == '\0') {
      if (std::string_view(start, static_cast<size_t>(c - start)) == label) return index;
      if (*c == '\0') return -1;
      ++index;
      start = c + 1;
    }
  }
}

std::string choiceLabel(const char* choices, int index) {
  std::string all(choices);
  size_t pos = 0;
  for (int i = 0; i < index; ++i) pos = all.find('|', pos) + 1;
  return all.substr(pos, all.find('|', pos) - pos);
}

}  // namespace

std::string formatNumber(double v) {
  // The shortest text that reads back as the same double (1/60 is 0.016666666666666666).
  char buf[64];
  for (int digits = 10; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v || !std::isfinite(v)) break;
  }
  return buf;
}

// At most this many bytes of an input are quoted in a message (issue 24).
constexpr size_t kQuoteMax = 80;

std::string printable(std::string_view text) {
  std::string out;
  // At most kQuoteMax bytes of the input are quoted (a 20 MB value gives a short message),
  // cut back to the start of a UTF-8 character, then how long the whole text was.
  std::string_view shown = text;
  if (text.size() > kQuoteMax) {
    size_t end = kQuoteMax;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) end--;
    shown = text.substr(0, end);
  }
  for (unsigned char c : shown) {
    if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", c);
      out += buf;
    } else out.push_back(static_cast<char>(c));
  }
  if (shown.size() < text.size()) out += "... (" + std::to_string(text.size()) + " bytes in all)";
  return out;
}

bool parseDecimal(std::string_view text, double& out) {
  size_t i = 0, n = text.size();
  auto digits = [&]() {
    size_t start = i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  size_t whole = digits(), fraction = 0;
  bool nonzero = false;
  for (size_t k = 0; k < i; ++k) nonzero |= text[k] >= '1' && text[k] <= '9';
  if (i < n && text[i] == '.') {
    ++i;
    size_t start = i;
    fraction = digits();
    for (size_t k = start; k < i; ++k) nonzero |= text[k] != '0';
  }
  if (whole + fraction == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  if (i != n) return false;
  std::string owned(text);
  errno = 0;
  double v = std::strtod(owned.c_str(), nullptr);
  // NOTE: glibc sets ERANGE for overflow and for results that underflow (0 or subnormal).
  if (!std::isfinite(v) || (errno == ERANGE && v != 0.0) || (nonzero && v == 0.0) ||
      (v != 0.0 && std::fabs(v) < 2.2250738585072014e-308))
    return false;
  out = v;
  return true;
}

const ParamSpec& paramSpec(ParamId id) { return kSpecs[static_cast<int>(id)]; }
const ParamSpec& actionSpec(ActionValue value) { return kActionSpecs[static_cast<int>(value)]; }

ParamSpec dentRadiusSpec(const char* name, double spacing, double size) {
  // NOTE: the default, 0.5 m, is what dent() and --drop without a radius give (core/action_table.cpp).
  return ParamSpec{ParamId::Count, name, "drop", "m", std::clamp(0.5, spacing, 0.5 * size), spacing, 0.5 * size, false, nullptr, ""};
}

ParamSpec worldSpec(const char* name, double size) {
  return {ParamId::Count, name, name, "m", 0, -0.5 * size, 0.5 * size, false, nullptr, ""};
}
const std::array<ParamSpec, kParamCount>& allParamSpecs() { return kSpecs; }

std::optional<ParamId> findParam(std::string_view key) {
  for (const ParamSpec& s : kSpecs)
    if (key == s.name || key == s.flag) return s.id;
  return std::nullopt;
}

std::string rangeText(const ParamSpec& spec) {
  if (spec.choices) return spec.choices;
  return "[" + formatNumber(spec.min) + ", " + formatNumber(spec.max) + "]";
}

std::string valueError(std::string_view who, std::string_view valueText, const ParamSpec& spec,
                       Problem problem) {
  std::string unit = spec.unit[0] && !spec.choices ? std::string(" ") + spec.unit : "";
  std::string integer = spec.integer && !spec.choices ? " (an integer)" : "";
  // NOTE: a Type problem's text is describeApiValue's, already printable (and cut to kQuoteMax).
  std::string quoted = problem == Problem::Type ? std::string(valueText)
                                                : "'" + printable(valueText) + "'";
  std::string what = spec.choices               ? " is not one of "
                     : problem == Problem::Range ? " is out of range "
                     : problem == Problem::Type  ? " is not a number; range "
                                                 : " is not a decimal number; range ";
  if (spec.choices && problem == Problem::Type) what = " is not one of the labels ";
  return printable(who) + ": " + quoted + what + rangeText(spec) + unit + integer;
}

std::string paramError(const ParamSpec& spec, std::string_view valueText, bool useFlag,
                       Problem problem) {
  std::string who = useFlag ? std::string("--") + spec.flag : std::string(spec.name);
  return valueError(who, valueText, spec, problem);
}

std::string checkRange(std::string_view who, double v, const ParamSpec& spec) {
  // NOTE: the negated comparison also rejects NaN.
  if (!(v >= spec.min && v <= spec.max) || (spec.integer && v != std::floor(v)))
    return valueError(who, formatNumber(v), spec);
  return "";
}

std::string setFromApi(Params& params, std::string_view key, const ApiValue& value) {
  auto id = findParam(key);
  if (!id || key != paramSpec(*id).name) {
    std::string all;
    for (const ParamSpec& s : kSpecs) all += (all.empty() ? "" : ", ") + std::string(s.name);
    return "'" + printable(key) + "' is not a parameter; parameters: " + all;
  }
  if (value.type == "number") return params.set(*id, value.number);
  if (value.type == "string") return params.setText(*id, value.text);
  return paramError(paramSpec(*id), describeApiValue(value), false, Problem::Type);
}

std::string describeApiValue(const ApiValue& value) {
  bool vowel = !value.type.empty() && std::strchr("aeiou", value.type[0]);
  std::string shown = value.type == "bigint" ? "(" + printable(value.text) + "n)" : "('" + printable(value.text) + "')";
  return (vowel ? "an " : "a ") + value.type + " " + shown;
}

std::string withFlagNames(const std::string& message) {
  for (const ParamSpec& s : kSpecs) {
    std::string prefix = std::string(s.name) + ":";
    if (message.compare(0, prefix.size(), prefix) == 0)
      return std::string("--") + s.flag + ":" + message.substr(prefix.size());
  }
  return message;
}

Params::Params() {
  for (const ParamSpec& s : kSpecs) values_[static_cast<int>(s.id)] = s.def;
}

std::string Params::set(ParamId id, double v) {
  const ParamSpec& s = paramSpec(id);
  if (s.choices) {
    // A number given for a choice names the label (kernel 4 or 8).
    if (!std::isfinite(v) || v != std::floor(v)) return paramError(s, formatNumber(v), false);
    return setText(id, formatNumber(v));
  }
  if (std::string e = checkRange(s.name, v, s); !e.empty()) return e;
  values_[static_cast<int>(id)] = v;
  return "";
}

std::string Params::setText(ParamId id, std::string_view text) {
  const ParamSpec& s = paramSpec(id);
  if (s.choices) {
    int index = choiceIndex(s.choices, text);
    if (index < 0) return paramError(s, text, false);
    values_[static_cast<int>(id)] = index;
    return "";
  }
  double v;
  if (!parseDecimal(text, v)) return paramError(s, text, false, Problem::NotNumber);
  // The message quotes the text as given ("1e3", not "1000").
  if (!(v >= s.min && v <= s.max) || (s.integer && v != std::floor(v))) return paramError(s, text, false);
  return set(id, v);
}

FilterWeights Params::customWeights() const {
  FilterWeights w{};
  for (int i = 0; i < 9; ++i) w[static_cast<size_t>(i)] = static_cast<float>(value(static_cast<ParamId>(static_cast<int>(ParamId::W00) + i)));
  return w;
}

FilterWeights Params::filterWeights() const {
  switch (kernel()) {
    case Kernel::Iso: return isoWeights(value(ParamId::IsoSpeed));
    case Kernel::Iwave: return iwaveWeights(value(ParamId::IwaveGain));
    case Kernel::Custom: return customWeights();
    default: return presetWeights(kernel());
  }
}

std::string Params::setWeights(const double* values, size_t count) {
  if (count != 9)
    return "weights: expected 9 numbers (row-major C(-1,-1) .. C(1,1)), got " + formatNumber(static_cast<double>(count));
  Params next = *this;
  for (int i = 0; i < 9; ++i) {
    ParamId id = static_cast<ParamId>(static_cast<int>(ParamId::W00) + i);
    std::string e = next.set(id, values[i]);
    if (!e.empty()) return "weights: weight " + std::to_string(i) + " (" + e + ")";
  }
  *this = next;
  return "";
}

std::string Params::setWeightsText(std::string_view text) {
  std::vector<std::string> items(1);
  for (char c : text) {
    if (c == ',') items.emplace_back();
    else items.back() += c;
  }
  if (items.size() != 9) return setWeights(nullptr, items.size());  // its message for a wrong count
  double w[9];
  for (int i = 0; i < 9; ++i)
    if (!parseDecimal(items[static_cast<size_t>(i)], w[i]))
      return "weights: weight " + std::to_string(i) + " (" +
             paramSpec(static_cast<ParamId>(static_cast<int>(ParamId::W00) + i)).name + ") '" +
             printable(items[static_cast<size_t>(i)]) + "' is not a number in [-4, 4]";
  return setWeights(w, 9);
}

std::string Params::checkConsistency() const {
  // An unstable filter is refused unless asked for (a lecture that shows the blow-up).
  if (!allowUnstable()) {
    FilterReport r = filterReport();
    if (!r.stable)
      return "kernel: the filter " + text(ParamId::Kernel) + " is unstable: " + r.problem +
             "; set allowUnstable yes to run it anyway";
  }
  // The band is used by the absorbing border only; it must leave the middle of the grid free.
  if (boundary() == Boundary::Absorb && sponge() * 4 > grid())
    return "sponge: '" + formatNumber(sponge()) + "' is out of range: at most grid/4 = " +
           formatNumber(grid() / 4) + " cells for grid " + formatNumber(grid()) +
           " with boundary absorb (lower sponge or raise grid)";
  return "";
}

double Params::shellDensity() const {
  double d = kMaterialDensity[choice(ParamId::Material)];
  return d > 0 ? d : value(ParamId::Density);
}

std::string Params::text(ParamId id) const {
  const ParamSpec& s = paramSpec(id);
  if (s.choices) return choiceLabel(s.choices, choice(id));
  return formatNumber(value(id));
}

}  // namespace sumyeon
