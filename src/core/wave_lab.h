// The wave lab: a ripple tank on the paper's water. Obstacles (walls, slit barriers, blocks,
// discs) are cells that hold the water at rest, so waves reflect from them; media are regions
// of another wave speed (a factor s in (0, 1] on equation (1)'s spread about the centre);
// sources drive the water at a point or along a line with a sine, a pulse or a packet, and a
// point source may move (the Doppler effect). Every item is placed in metres on the water and
// has an id by which it is moved or removed.
//
// How the step uses it (height_field.cpp): with a speed factor s at a cell, equation (1)'s
// temp becomes 2 h + s^2 (temp - 2 h) (the filter's spread about the rest level scaled, which
// scales the long-wave speed by s and keeps a filter of sum 2 at rest; a cell with s = 1 uses
// temp exactly); then a wall cell's h[t+1] is 0; then each source blends its value v into its
// footprint, h = h (1 - g) + g v with g = (1 - d^2 / R^2)^2 for d < R (d the distance in
// cells from the point or the segment, R = kSourceRadius cells). Both backends run it (the
// GPU's convolve.glsl in the same operations and order, to the bit): the formulas below that
// both share take no division, since GLSL does not promise to round one as IEEE does; the
// CPU computes each reciprocal once and the GPU is given it.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/params.h"

namespace sumyeon {

enum class LabKind { Wall, Slits, Block, Disc, Medium, Source, LineSource };
enum class MediumShape { Box, Disc, Lens, Prism, Ramp };
enum class Waveform { Sine, Pulse, Packet };

// One item of the lab, every field in metres, seconds, hertz or degrees. Which fields a kind
// reads: labKeys(kind).
struct LabItem {
  LabKind kind = LabKind::Wall;
  int id = -1;
  // Geometry: a segment (x0, z0)-(x1, z1) (wall, slits, line source, ramp), a box's corners
  // (block, medium box), a triangle with (x2, z2) (prism), a centre (x0, z0) with radius r
  // (disc, medium disc, lens, point source).
  double x0 = 0, z0 = 0, x1 = 0, z1 = 0, x2 = 0, z2 = 0;
  double r = 0;
  double t = 0;      // a wall's thickness (0: the thinnest that blocks, 1.5 cells)
  int n = 1;         // slits: how many
  double w = 0;      // slits: each one's width; lens: its thickness on its axis
  double d = 0;      // slits: centre-to-centre separation
  MediumShape shape = MediumShape::Box;
  double s = 1;      // a medium's speed factor (a ramp's at its far end)
  Waveform wave = Waveform::Sine;
  double f = 1, a = 0.01, phase = 0;   // Hz, m, degrees
  double vx = 0, vz = 0;               // a moving point source's velocity, m/s
  double start = 0, stop = 1e9;        // s of simulated time
};

// The footprint radius of a source, cells, and a thin wall's half-thickness, cells: a cell
// within 0.75 cells of a segment is in a wall, so a diagonal wall leaves no gap that the 3x3
// filter could reach across.
constexpr double kSourceRadius = 1.5;
// R^2 and 1 / R^2 as the floats sourceWeight() uses (convolve.glsl gets their bits).
constexpr float kSourceRadius2 = static_cast<float>(kSourceRadius * kSourceRadius);
constexpr float kSourceInvRadius2 = static_cast<float>(1.0 / (kSourceRadius * kSourceRadius));
constexpr double kMinWallHalf = 0.75;
constexpr int kMaxLabItems = 64;
constexpr int kMaxSources = 8;

const char* labKindName(LabKind kind);
const char* mediumShapeName(MediumShape shape);
const char* waveformName(Waveform wave);
// The keys each kind reads, in order ("x0,z0,x1,z1,t"); for a medium, those of its shape.
std::string labKeys(LabKind kind, MediumShape shape = MediumShape::Box);
// Whether that kind (and shape) reads `key`: one of labKeys' entries.
bool labReads(LabKind kind, MediumShape shape, std::string_view key);

// The item's values by the keys its kind reads (labKeys), in that order: what placing it
// again takes (the setup's text, the page's lab()).
std::vector<std::pair<std::string, double>> labItemValues(const LabItem& item);

// The value of a source at time t (seconds), or false where it is off (before start, after
// stop, a pulse after its one period): then it leaves the water alone.
bool sourceValue(const LabItem& source, double t, double& value);
// Where a point source is at time t (it moves with (vx, vz) from its start).
void sourcePosition(const LabItem& source, double t, double& x, double& z);

// The lab on an n x n grid of side `size`: per cell the speed factor squared (1 outside
// every medium; the slowest where media overlap) and whether it is a wall.
// version: a number no other rasterizeLab() result has (0: not from rasterizeLab), so a
// backend that keeps a copy (the GPU's texture) knows when to upload it anew; a field changed
// by hand must set it to 0 (then it is uploaded at every step).
struct LabField {
  int n = 0;
  std::vector<float> speed2;    // empty: no medium
  // Each row's slowed columns, [slowFrom, slowTo) (empty: none): the step's lab path runs
  // only there, the plain step elsewhere (the same numbers where s^2 = 1).
  std::vector<int> slowFrom, slowTo;
  // Each row's one s^2 (< 1) where every cell of [slowFrom, slowTo) has it, else 0: the step
  // then need not read speed2 there (findSlowSpans, height_field.cpp's plain()). The spans and
  // these are derived from speed2 by rasterizeLab: a field whose speed2 is changed by hand
  // must change them with it (the CPU step trusts them; the GPU reads speed2 alone).
  std::vector<float> rowSpeed2;
  std::vector<uint8_t> wall;    // empty: no wall
  uint64_t version = 0;
  bool empty() const { return speed2.empty() && wall.empty(); }
};
LabField rasterizeLab(const std::vector<LabItem>& items, int n, float size);
// Walls, slits, blocks and discs are stone from the pool's floor to this height above the
// rest level (drawn so, render/lab_shapes.h; bodies meet them there: Scene::meetWalls).
constexpr float kWallTop = 0.25f;
// Whether the vertex nearest world (x, z) is a wall cell (false off the square or with no wall).
bool wallAt(const LabField& field, float size, float x, float z);

// A source's footprint this step, in cells: a point (cx, cz), or a segment from (cx, cz) to
// (ex, ez); the value v blended in with g = (1 - d^2/R^2)^2 (see above).
struct SourceDrive {
  float cx = 0, cz = 0, ex = 0, ez = 0;
  bool segment = false;
  float value = 0;
};
std::vector<SourceDrive> sourceDrives(const std::vector<LabItem>& items, double t, int n, float size);
// The blend weight at squared distance d2 (cells^2): (1 - d2 (1/R^2))^2 below R^2, else 0.
// One formula, in one order, for the CPU and the shader (convolve.glsl).
inline float sourceWeight(float d2) {
  if (!(d2 < kSourceRadius2)) return 0.0f;
  float u = 1.0f - d2 * kSourceInvRadius2;
  return u * u;
}
// A segment drive's 1 / |e - c|^2 (cells^-2; 0 for a point or a segment of length 0): the
// one division of driveDistance2, made here and given to the GPU as it is.
float driveInvLength2(const SourceDrive& drive);
// Squared distance, cells, from cell (x, y) to a drive's point or segment (the position along
// a segment is the dot product times driveInvLength2; convolve.glsl computes the same).
float driveDistance2(const SourceDrive& drive, float x, float y);
// Applies the drives to h (n x n) in place: h = h (1 - g) + g v, in the drives' order.
void applyDrives(float* h, int n, const std::vector<SourceDrive>& drives);

// Checks one item against the water (n x n, side size, step dt) and the filter (the speed by
// wavelength): "" or the message naming the key and its valid range. A source whose
// wavelength would be under 4 cells, or that moves as fast as the waves it makes, is refused
// with the limit named.
std::string checkLabItem(const LabItem& item, const Params& params);
// The wavelength (m) a source of frequency f makes on open water at these parameters, along
// the grid's axis (0 where f is past the filter's highest frequency).
double sourceWavelength(double f, const Params& params);
// The phase speed (m/s) of waves of wavelength `lambda` (m) at these parameters, along the axis.
double phaseSpeedAt(double lambda, const Params& params);

}  // namespace sumyeon
