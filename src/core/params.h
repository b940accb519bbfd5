// The one parameter set of Sumyeon: every value any front end (CLI, panel, JS API) can set,
// with its name, unit, default and valid range. Validation lives here and nowhere else.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "core/filter.h"

namespace sumyeon {

enum class ParamId {
  Grid,            // vertices per side
  Size,            // side of the square, metres
  Dt,              // fixed step, seconds
  Damping,         // paper: Dp
  Kernel,          // 3x3 filter C(i,j): 4 | 8 | iso | custom | iwave (filter.h)
  IsoSpeed,        // iso: long-wave speed c, cells per step
  IwaveGain,       // iwave: beta = g dt^2 / dx, the vertical derivative's gain
  W00, W01, W02,   // custom: the nine weights C(i,j), row-major (filter.h)
  W10, W11, W12,
  W20, W21, W22,
  AllowUnstable,   // no | yes: run a filter that the stability check finds growing
  Boundary,        // reflect | absorb
  Sponge,          // absorbing band width, cells
  AccelFactor,     // paper: AF (fixed mode)
  AfMode,          // fixed | physical
  AfCoeff,         // physical AF = afCoeff * ln(mass * speed / afRef)
  AfRef,           // physical AF: the momentum whose AF is 0
  AfForm,          // equation (3): offset | push | body | share
  Softness,        // imprint edge width, cells (0 = hard)
  Volume,          // keep | free: the rim that keeps the water's volume
  Elevation,       // cannon launch angle, degrees above the horizon
  Azimuth,         // cannon steering angle, degrees from +z toward +x
  Force,           // launch impulse, N s  (v0 = force / mass)
  Radius,          // shell radius, metres
  Density,         // shell density, kg/m^3 (mass = density * 4/3 pi r^3)
  Material,        // custom (density above) | a named material with its density
  FishSpeed,       // fish leap speed, m/s
  FishAngle,       // fish leap angle, degrees above the horizon
  FishSpheres,     // paper | fit3 | fit8 | fit16: the fish's bounding spheres (issue 10)
  StepsPerFrame,   // fixed-step clock cap
  Backend,         // auto | gpu | cpu (front ends only; the core ignores it)
  Resolution,      // drawing-buffer scale of devicePixelRatio, 0 = adaptive (front ends only)
  Caustics,        // off | on: the sun's light focused by the waves on the pool floor (drawing only)
  Underwater,      // off | on: the camera may dip below the surface and sees the pool from inside
  Snapshot,        // auto | read | mirror: where the GPU water's context-loss snapshot comes from (front ends only)
  FloatCoupling,   // pressure | imprint: how a floater presses on the water (float_pressure.h)
  Count
};

constexpr int kParamCount = static_cast<int>(ParamId::Count);

struct ParamSpec {
  ParamId id;
  const char* name;     // key in the JS API and the panel (camelCase)
  const char* flag;     // water-sim flag, without the leading "--"
  const char* unit;     // "" for unitless values
  double def, min, max; // for a choice parameter: index of the default, 0, count-1
  bool integer;
  const char* choices;  // "a|b|c" for an enumeration, nullptr for a number
  const char* help;
};

const ParamSpec& paramSpec(ParamId id);
const std::array<ParamSpec, kParamCount>& allParamSpecs();
// Finds a parameter by its API name or its CLI flag.
std::optional<ParamId> findParam(std::string_view nameOrFlag);
// "[0, 1]" or "4|8": the valid range as the error messages print it.
std::string rangeText(const ParamSpec& spec);

// The values of the one-off actions (water-sim's --drop-sphere, the page's drop()) that are
// not parameters of the set: one table, like the parameters', shared by every front end. The
// drop's density is the `density` parameter's own range.
// PageFishX/Z: where the page's fish leaps unless told, as a share of the side (its default
// is the value); PageFishHeading: its heading there (west, across the default view).
enum class ActionValue { DropRadius, DropHeight, FishHeading, DentDepth, PageFishX, PageFishZ,
                         PageFishHeading, FloatHeading, FloatHeight, FloatVelocity, Count };
const ParamSpec& actionSpec(ActionValue value);
// A world coordinate on the square of side `size`: x or z in [-size/2, size/2] m.
ParamSpec worldSpec(const char* name, double size);
// A cosine dent's radius (water-sim --drop, the page's dent()): at least one cell (a narrower
// dent falls between the vertices), at most half the square.
ParamSpec dentRadiusSpec(const char* name, double spacing, double size);

// Strict decimal numbers, the one number syntax of every front end: an optional sign, digits
// with an optional fraction, an optional exponent; no spaces, no hex, no inf or nan, nothing
// that overflows or underflows (a nonzero literal that would round to 0 or a subnormal).
bool parseDecimal(std::string_view text, double& out);

enum class Kernel { Four, Eight, Iso, Custom, Iwave };
// The kernels without a fast path of their own: their weights go through the general sum.
enum class Boundary { Reflect, Absorb };
enum class AfMode { Fixed, Physical };
enum class Backend { Auto, Gpu, Cpu };
// The GPU water's context-loss snapshot: read back from the GPU, or a CPU copy of the water
// that follows every step (core/mirrored_water.h); auto picks (app/backend_choice.h).
enum class SnapshotSource { Auto, Read, Mirror };
// How a floating body presses on the water: its hull as the water's rest shape under it
// (pressure, float_pressure.h), or Table 1's imprint with its rim, as shells do (imprint).
enum class FloatCoupling { Pressure, Imprint };
enum class AfForm;  // sphere_contact.h
// Shell materials (the `material` choice); kMaterialDensity[i] in kg/m^3, 0 for custom.
enum class Material { Custom, Brick, Stone, Iron, Steel, Lead };
constexpr double kMaterialDensity[] = {0, 1900, 2600, 7200, 7850, 11340};

// A complete, always valid set of values. set*() leave it unchanged on error and return a
// message that names the parameter and its range; they return "" on success.
// The widest absorbing band, cells: the `sponge` parameter's maximum and the GPU's sponge
// uniform's size (glsl_shared.h kSpongeSlots), so the GPU never clamps a valid band.
constexpr int kMaxSponge = 256;

class Params {
 public:
  Params();

  std::string set(ParamId id, double value);
  std::string setText(ParamId id, std::string_view text);
  // Checks the relations between values (e.g. the sponge must fit in the grid).
  std::string checkConsistency() const;

  double value(ParamId id) const { return values_[static_cast<int>(id)]; }
  // The value as text: the number, or the choice's label.
  std::string text(ParamId id) const;

  int grid() const { return static_cast<int>(value(ParamId::Grid)); }
  float size() const { return static_cast<float>(value(ParamId::Size)); }
  double dt() const { return value(ParamId::Dt); }
  float damping() const { return static_cast<float>(value(ParamId::Damping)); }
  Kernel kernel() const { return static_cast<Kernel>(choice(ParamId::Kernel)); }
  // The current filter's nine weights (the preset's, iso's, iwave's or the custom ones).
  FilterWeights filterWeights() const;
  // The custom weights w00..w22 (whatever the kernel).
  FilterWeights customWeights() const;
  // Sets the nine custom weights, all or none; the message names the weight (w12, index 5).
  std::string setWeights(const double* values, size_t count);
  // The same from text, "c00,c01,...,c22" (water-sim --weights, the URL's weights): nine
  // numbers in the documented syntax (parseDecimal), no empty entry; "" or the message.
  std::string setWeightsText(std::string_view text);
  bool allowUnstable() const { return choice(ParamId::AllowUnstable) == 1; }
  // The stability and speed of the current filter at the current Dp.
  FilterReport filterReport() const { return analyzeFilter(filterWeights(), damping()); }
  Boundary boundary() const { return static_cast<Boundary>(choice(ParamId::Boundary)); }
  int sponge() const { return static_cast<int>(value(ParamId::Sponge)); }
  float accelFactor() const { return static_cast<float>(value(ParamId::AccelFactor)); }
  AfMode afMode() const { return static_cast<AfMode>(choice(ParamId::AfMode)); }
  float afCoeff() const { return static_cast<float>(value(ParamId::AfCoeff)); }
  float afRef() const { return static_cast<float>(value(ParamId::AfRef)); }
  AfForm afForm() const { return static_cast<AfForm>(choice(ParamId::AfForm)); }
  float softness() const { return static_cast<float>(value(ParamId::Softness)); }
  bool keepVolume() const { return choice(ParamId::Volume) == 0; }
  // The fish's sphere set: 0 for the paper's three hand-placed spheres (Figure 9), else the
  // count of a set fitted to its mesh (3, 8 or 16; sphere_fit.h).
  int fishSphereCount() const {
    static constexpr int kCounts[] = {0, 3, 8, 16};
    return kCounts[choice(ParamId::FishSpheres)];
  }
  Material material() const { return static_cast<Material>(choice(ParamId::Material)); }
  // The shell density: the material's, or the `density` parameter for custom.
  double shellDensity() const;
  int stepsPerFrame() const { return static_cast<int>(value(ParamId::StepsPerFrame)); }
  Backend backend() const { return static_cast<Backend>(choice(ParamId::Backend)); }
  SnapshotSource snapshotSource() const { return static_cast<SnapshotSource>(choice(ParamId::Snapshot)); }
  FloatCoupling floatCoupling() const { return static_cast<FloatCoupling>(choice(ParamId::FloatCoupling)); }

 private:
  int choice(ParamId id) const { return static_cast<int>(value(id)); }
  std::array<double, kParamCount> values_{};
};

// The one error formatter of every front end:
//   "<who>: '<text>' is out of range [min, max] unit (an integer)"   Problem::Range
//   "<who>: '<text>' is not one of a|b|c"                            (for a choice)
//   "<who>: '<text>' is not a decimal number; range [min, max] unit"  Problem::NotNumber
//   "<who>: <text> is not a number; range [min, max] unit"            Problem::Type (text says
//                                                                      what was given)
enum class Problem { Range, NotNumber, Type };

// A value as the JavaScript API hands it over (set(), create() options, URL query texts):
// its JavaScript type (typeof, or "array"), the number for a "number", String(value) else.
struct ApiValue {
  std::string type;
  double number = 0.0;
  std::string text;
};
std::string valueError(std::string_view who, std::string_view valueText, const ParamSpec& spec,
                       Problem problem = Problem::Range);
// valueError for a parameter, named by its API name or (useFlag) "--flag".
std::string paramError(const ParamSpec& spec, std::string_view valueText, bool useFlag,
                       Problem problem = Problem::Range);
// "" when v is a number in the spec's range (an integer where it must be), else valueError.
std::string checkRange(std::string_view who, double v, const ParamSpec& spec);
// The number as the messages and text() print it: the shortest %g text (10 to 17 digits)
// that reads back as the same double.
std::string formatNumber(double v);
// Text as a message quotes it: control characters as \n, \t or \xNN, so a message is one line;
// at most 80 bytes of it (cut at a whole UTF-8 character), then "... (N bytes in all)".
std::string printable(std::string_view text);
// Sets the parameter named `key` (its API name, not its flag) from an API value: a number; a
// string in the strict decimal syntax or a choice's label. Any other type (a bigint, an array,
// a boolean) is refused naming the parameter, what was given and the range. "" on success.
std::string setFromApi(Params& params, std::string_view key, const ApiValue& value);
// What an API value was, for messages: "a bigint (64n)", "an array ('64')", "a string ('x')".
std::string describeApiValue(const ApiValue& value);

// Rewrites a message produced with API names so it names CLI flags instead.
std::string withFlagNames(const std::string& message);

}  // namespace sumyeon
