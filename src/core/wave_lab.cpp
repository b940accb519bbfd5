// The wave lab's items, their raster and their sources (see wave_lab.h).
#include "core/wave_lab.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/det_math.h"
#include "core/filter.h"
#include "core/grid_coords.h"

namespace sumyeon {
namespace {

// Squared distance from (px, pz) to the segment (ax, az)-(bx, bz), and the position along it
// (0 at a, 1 at b; clamped).
double segmentDistance2(double px, double pz, double ax, double az, double bx, double bz, double* along = nullptr) {
  double ux = bx - ax, uz = bz - az, len2 = ux * ux + uz * uz;
  double u = len2 > 0 ? ((px - ax) * ux + (pz - az) * uz) / len2 : 0.0;
  if (along) *along = u;
  u = std::clamp(u, 0.0, 1.0);
  double dx = px - (ax + u * ux), dz = pz - (az + u * uz);
  return dx * dx + dz * dz;
}

bool insideTriangle(double px, double pz, const LabItem& m) {
  auto side = [&](double ax, double az, double bx, double bz) { return (bx - ax) * (pz - az) - (bz - az) * (px - ax); };
  double a = side(m.x0, m.z0, m.x1, m.z1), b = side(m.x1, m.z1, m.x2, m.z2), c = side(m.x2, m.z2, m.x0, m.z0);
  return (a >= 0 && b >= 0 && c >= 0) || (a <= 0 && b <= 0 && c <= 0);
}

// Whether world (x, z) is in obstacle `o` (spacing sp).
bool inObstacle(const LabItem& o, double x, double z, double sp) {
  switch (o.kind) {
    case LabKind::Wall:
    case LabKind::Slits: {
      double half = std::max(0.5 * o.t, kMinWallHalf * sp), along;
      if (segmentDistance2(x, z, o.x0, o.z0, o.x1, o.z1, &along) > half * half) return false;
      if (o.kind == LabKind::Wall) return true;
      // The slits: n gaps of width w, centres d apart, centred on the segment.
      double len = std::hypot(o.x1 - o.x0, o.z1 - o.z0), u = (along - 0.5) * len;
      for (int i = 0; i < o.n; ++i) {
        double centre = (i - 0.5 * (o.n - 1)) * o.d;
        if (std::fabs(u - centre) < 0.5 * o.w) return false;
      }
      return true;
    }
    case LabKind::Block:
      return x >= std::min(o.x0, o.x1) && x <= std::max(o.x0, o.x1) && z >= std::min(o.z0, o.z1) &&
             z <= std::max(o.z0, o.z1);
    case LabKind::Disc:
      return (x - o.x0) * (x - o.x0) + (z - o.z0) * (z - o.z0) <= o.r * o.r;
    default:
      return false;
  }
}

// A medium's speed factor at world (x, z), or 1 outside it.
double mediumFactor(const LabItem& m, double x, double z) {
  switch (m.shape) {
    case MediumShape::Box:
      return x >= std::min(m.x0, m.x1) && x <= std::max(m.x0, m.x1) && z >= std::min(m.z0, m.z1) &&
                     z <= std::max(m.z0, m.z1) ? m.s : 1.0;
    case MediumShape::Disc:
      return (x - m.x0) * (x - m.x0) + (z - m.z0) * (z - m.z0) <= m.r * m.r ? m.s : 1.0;
    case MediumShape::Lens: {
      // A biconvex lens on the x axis: aperture 2r along z, thickness w on the axis; the
      // intersection of two discs of radius R = (r^2 + (w/2)^2) / w.
      double h = 0.5 * m.w, R = (m.r * m.r + h * h) / m.w, off = R - h;
      auto in = [&](double cx) { return (x - cx) * (x - cx) + (z - m.z0) * (z - m.z0) <= R * R; };
      return in(m.x0 - off) && in(m.x0 + off) ? m.s : 1.0;
    }
    case MediumShape::Prism:
      return insideTriangle(x, z, m) ? m.s : 1.0;
    case MediumShape::Ramp: {
      double along;
      segmentDistance2(x, z, m.x0, m.z0, m.x1, m.z1, &along);
      return 1.0 + (m.s - 1.0) * std::clamp(along, 0.0, 1.0);
    }
  }
  return 1.0;
}

double spacingOf(const Params& p) { return gridSpacing<double>(p.size(), p.grid()); }

std::string outOfRange(const char* key, double v, const char* range) {
  return std::string(key) + ": " + formatNumber(v) + " is out of range " + range;
}

}  // namespace

const char* labKindName(LabKind kind) {
  switch (kind) {
    case LabKind::Wall: return "wall";
    case LabKind::Slits: return "slits";
    case LabKind::Block: return "block";
    case LabKind::Disc: return "disc";
    case LabKind::Medium: return "medium";
    case LabKind::Source: return "source";
    case LabKind::LineSource: return "lineSource";
  }
  return "?";
}
const char* mediumShapeName(MediumShape s) {
  switch (s) {
    case MediumShape::Box: return "box";
    case MediumShape::Disc: return "disc";
    case MediumShape::Lens: return "lens";
    case MediumShape::Prism: return "prism";
    case MediumShape::Ramp: return "ramp";
  }
  return "?";
}
const char* waveformName(Waveform w) {
  switch (w) {
    case Waveform::Sine: return "sine";
    case Waveform::Pulse: return "pulse";
    case Waveform::Packet: return "packet";
  }
  return "?";
}

std::string labKeys(LabKind kind, MediumShape shape) {
  switch (kind) {
    case LabKind::Wall: return "x0,z0,x1,z1,t";
    case LabKind::Slits: return "x0,z0,x1,z1,n,w,d,t";
    case LabKind::Block: return "x0,z0,x1,z1";
    case LabKind::Disc: return "x,z,r";
    case LabKind::Source: return "x,z,f,a,phase,vx,vz,start,stop";
    case LabKind::LineSource: return "x0,z0,x1,z1,f,a,phase,start,stop";
    case LabKind::Medium:
      switch (shape) {
        case MediumShape::Box: return "x0,z0,x1,z1,s";
        case MediumShape::Disc: return "x,z,r,s";
        case MediumShape::Lens: return "x,z,r,w,s";
        case MediumShape::Prism: return "x0,z0,x1,z1,x2,z2,s";
        case MediumShape::Ramp: return "x0,z0,x1,z1,s";
      }
  }
  return "";
}

std::vector<std::pair<std::string, double>> labItemValues(const LabItem& it) {
  const std::pair<const char*, double> fields[] = {
      {"x0", it.x0}, {"z0", it.z0}, {"x1", it.x1}, {"z1", it.z1}, {"x2", it.x2}, {"z2", it.z2}, {"x", it.x0},
      {"z", it.z0}, {"r", it.r}, {"t", it.t}, {"n", static_cast<double>(it.n)}, {"w", it.w}, {"d", it.d},
      {"s", it.s}, {"f", it.f}, {"a", it.a}, {"phase", it.phase}, {"vx", it.vx}, {"vz", it.vz},
      {"start", it.start}, {"stop", it.stop}};
  std::vector<std::pair<std::string, double>> out;
  for (auto [key, v] : fields)
    if (labReads(it.kind, it.shape, key)) out.emplace_back(key, v);
  return out;
}

bool labReads(LabKind kind, MediumShape shape, std::string_view key) {
  return ("," + labKeys(kind, shape) + ",").find("," + std::string(key) + ",") != std::string::npos;
}

bool sourceValue(const LabItem& src, double t, double& value) {
  double tau = t - src.start;
  if (tau < 0 || t >= src.stop) return false;
  double phase = src.phase * det::kPi / 180.0, arg = 2.0 * det::kPi * src.f * tau;
  switch (src.wave) {
    case Waveform::Sine:
      value = src.a * det::sin(arg + phase);
      return true;
    case Waveform::Pulse:  // one raised-cosine period: up and back to rest
      if (src.f * tau >= 1.0) return false;
      value = src.a * 0.5 * (1.0 - det::cos(arg));
      return true;
    case Waveform::Packet: {  // a sine under a Hann window of five periods
      double span = 5.0 / src.f;
      if (tau >= span) return false;
      value = src.a * det::sin(arg + phase) * 0.5 * (1.0 - det::cos(2.0 * det::kPi * tau / span));
      return true;
    }
  }
  return false;
}

void sourcePosition(const LabItem& src, double t, double& x, double& z) {
  double tau = std::max(0.0, t - src.start);
  x = src.x0 + src.vx * tau;
  z = src.z0 + src.vz * tau;
}

namespace {
void findSlowSpans(LabField& f) {
  if (f.speed2.empty()) return;
  f.slowFrom.assign(static_cast<size_t>(f.n), 0);
  f.slowTo.assign(static_cast<size_t>(f.n), 0);
  f.rowSpeed2.assign(static_cast<size_t>(f.n), 0.0f);
  for (int row = 0; row < f.n; ++row) {
    const float* s = f.speed2.data() + static_cast<size_t>(row) * f.n;
    int a = 0, b = f.n;
    while (a < f.n && s[a] == 1.0f) ++a;
    while (b > a && s[b - 1] == 1.0f) --b;
    f.slowFrom[static_cast<size_t>(row)] = a;
    f.slowTo[static_cast<size_t>(row)] = b;
    bool uniform = a < b;
    for (int c = a; c < b && uniform; ++c) uniform = s[c] == s[a];
    f.rowSpeed2[static_cast<size_t>(row)] = uniform ? s[a] : 0.0f;
  }
}
}  // namespace

LabField rasterizeLab(const std::vector<LabItem>& items, int n, float size) {
  static std::atomic<uint64_t> versions{0};
  LabField f;
  f.n = n;
  f.version = ++versions;
  double sp = gridSpacing<double>(size, n);
  size_t cells = static_cast<size_t>(n) * n;
  for (const LabItem& it : items) {
    bool obstacle = it.kind == LabKind::Wall || it.kind == LabKind::Slits || it.kind == LabKind::Block ||
                    it.kind == LabKind::Disc;
    if (!obstacle && it.kind != LabKind::Medium) continue;
    if (obstacle && f.wall.empty()) f.wall.assign(cells, 0);
    if (!obstacle && f.speed2.empty()) f.speed2.assign(cells, 1.0f);
    for (int row = 0; row < n; ++row)
      for (int col = 0; col < n; ++col) {
        double x = vertexAt<double>(col, size, sp), z = vertexAt<double>(row, size, sp);
        size_t i = static_cast<size_t>(row) * n + col;
        if (obstacle) {
          if (inObstacle(it, x, z, sp)) f.wall[i] = 1;
        } else {
          double s = mediumFactor(it, x, z);
          f.speed2[i] = std::min(f.speed2[i], static_cast<float>(s * s));
        }
      }
  }
  findSlowSpans(f);
  return f;
}

std::vector<SourceDrive> sourceDrives(const std::vector<LabItem>& items, double t, int n, float size) {
  std::vector<SourceDrive> out;
  double sp = gridSpacing<double>(size, n);
  auto cell = [&](double w) { return static_cast<float>(gridCoord<double>(w, size, sp)); };
  for (const LabItem& it : items) {
    if (it.kind != LabKind::Source && it.kind != LabKind::LineSource) continue;
    double v;
    if (!sourceValue(it, t, v)) continue;
    SourceDrive d;
    d.value = static_cast<float>(v);
    if (it.kind == LabKind::Source) {
      double x, z;
      sourcePosition(it, t, x, z);
      d.cx = d.ex = cell(x);
      d.cz = d.ez = cell(z);
    } else {
      d.segment = true;
      d.cx = cell(it.x0), d.cz = cell(it.z0), d.ex = cell(it.x1), d.ez = cell(it.z1);
    }
    out.push_back(d);
  }
  return out;
}

float driveInvLength2(const SourceDrive& d) {
  if (!d.segment) return 0.0f;
  float ux = d.ex - d.cx, uy = d.ez - d.cz, len2 = ux * ux + uy * uy;
  return len2 > 0.0f ? 1.0f / len2 : 0.0f;
}

float driveDistance2(const SourceDrive& d, float x, float y) {
  if (!d.segment) {
    float dx = x - d.cx, dy = y - d.cz;
    return dx * dx + dy * dy;
  }
  float ux = d.ex - d.cx, uy = d.ez - d.cz;
  float u = ((x - d.cx) * ux + (y - d.cz) * uy) * driveInvLength2(d);
  u = std::min(std::max(u, 0.0f), 1.0f);
  float dx = x - (d.cx + u * ux), dy = y - (d.cz + u * uy);
  return dx * dx + dy * dy;
}

void applyDrives(float* h, int n, const std::vector<SourceDrive>& drives) {
  int reach = static_cast<int>(std::ceil(kSourceRadius));
  for (const SourceDrive& d : drives) {
    int c0 = std::max(0, static_cast<int>(std::floor(std::min(d.cx, d.ex))) - reach);
    int c1 = std::min(n - 1, static_cast<int>(std::ceil(std::max(d.cx, d.ex))) + reach);
    int r0 = std::max(0, static_cast<int>(std::floor(std::min(d.cz, d.ez))) - reach);
    int r1 = std::min(n - 1, static_cast<int>(std::ceil(std::max(d.cz, d.ez))) + reach);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        float g = sourceWeight(driveDistance2(d, static_cast<float>(col), static_cast<float>(row)));
        if (g == 0.0f) continue;
        float& v = h[static_cast<size_t>(row) * n + col];
        v = v * (1.0f - g) + g * d.value;
      }
  }
}

double phaseSpeedAt(double lambda, const Params& p) {
  double sp = spacingOf(p);
  WaveSpeed w = waveSpeed(p.filterWeights(), p.damping(), lambda / sp, 0.0);
  return w.phase * sp / p.dt();
}

double sourceWavelength(double f, const Params& p) {
  double sp = spacingOf(p), target = 2.0 * det::kPi * f * p.dt();  // radians a step
  auto omega = [&](double cells) {
    return waveSpeed(p.filterWeights(), p.damping(), cells, 0.0).phase * 2.0 * det::kPi / cells;
  };
  double lo = 2.0, hi = 1e7;  // cells; omega falls as the wavelength grows
  if (!(omega(lo) >= target)) return 0.0;
  for (int i = 0; i < 200; ++i) {
    double mid = std::sqrt(lo * hi);
    (omega(mid) >= target ? lo : hi) = mid;
  }
  return lo * sp;
}

namespace {

// "" when lo <= v <= hi, else "key: v is out of range [lo, hi] unit".
std::string inRange(const char* key, double v, double lo, double hi, const char* unit) {
  if (std::isfinite(v) && v >= lo && v <= hi) return "";
  std::string r = "[" + formatNumber(lo) + ", " + formatNumber(hi) + "] " + unit;
  return outOfRange(key, v, r.c_str());
}

// The points and sizes of an item's shape.
std::string checkShape(const LabItem& it, const Params& p) {
  double L = p.size(), half = 0.5 * L, sp = spacingOf(p);
  auto reads = [&](const char* key) { return labReads(it.kind, it.shape, key); };
  const std::pair<const char*, double> coords[] = {{"x0", it.x0}, {"z0", it.z0}, {"x1", it.x1}, {"z1", it.z1},
                                                   {"x2", it.x2}, {"z2", it.z2}, {"x", it.x0}, {"z", it.z0}};
  for (auto [key, v] : coords)
    if (reads(key))
      if (std::string e = inRange(key, v, -half, half, "m"); !e.empty()) return e;
  bool segment = it.kind == LabKind::Wall || it.kind == LabKind::Slits || it.kind == LabKind::LineSource ||
                 (it.kind == LabKind::Medium && it.shape == MediumShape::Ramp);
  if (segment && std::hypot(it.x1 - it.x0, it.z1 - it.z0) < sp)
    return "x1, z1: the segment is shorter than one cell (" + formatNumber(sp) + " m)";
  if (reads("t"))
    if (std::string e = inRange("t", it.t, 0, half, "m"); !e.empty()) return e;
  if (reads("r"))
    if (std::string e = inRange("r", it.r, sp, L, "m"); !e.empty()) return e;
  if (it.kind == LabKind::Slits) {
    if (!(it.n >= 1 && it.n <= 16)) return "n: " + std::to_string(it.n) + " is out of range [1, 16] slits";
    if (std::string e = inRange("w", it.w, sp, L, "m"); !e.empty()) return e;
    if (it.n > 1)
      if (std::string e = inRange("d", it.d, it.w, L, "m (at least w)"); !e.empty()) return e;
    double len = std::hypot(it.x1 - it.x0, it.z1 - it.z0), span = (it.n - 1) * it.d + it.w;
    if (span > len) return "d: the slits span " + formatNumber(span) + " m, longer than the barrier (" + formatNumber(len) + " m)";
  }
  if (it.kind == LabKind::Medium) {
    if (!(std::isfinite(it.s) && it.s > 0 && it.s <= 1)) return "s: " + formatNumber(it.s) + " is out of range (0, 1]";
    if (it.shape == MediumShape::Lens)
      if (std::string e = inRange("w", it.w, sp, 2 * it.r, "m (at most 2 r)"); !e.empty()) return e;
  }
  return "";
}

// A source's waveform, and what the water can carry: waves of 4 cells or more, a source
// slower than its waves.
std::string checkSource(const LabItem& it, const Params& p) {
  double sp = spacingOf(p), fmax = 0.5 / p.dt();
  if (!(std::isfinite(it.f) && it.f > 0 && it.f <= fmax))
    return "f: " + formatNumber(it.f) + " is out of range (0, " + formatNumber(fmax) + "] Hz";
  if (std::string e = inRange("a", it.a, -1, 1, "m"); !e.empty()) return e;
  if (std::string e = inRange("phase", it.phase, -360, 360, "degrees"); !e.empty()) return e;
  if (std::string e = inRange("start", it.start, 0, 1e9, "s"); !e.empty()) return e;
  if (!(std::isfinite(it.stop) && it.stop > it.start))
    return "stop: " + formatNumber(it.stop) + " must come after start (" + formatNumber(it.start) + " s)";
  double lambda = sourceWavelength(it.f, p), minLambda = 4.0 * sp;
  if (!(lambda >= minLambda)) {
    double c4 = phaseSpeedAt(minLambda, p);  // the highest frequency: its wavelength is 4 cells
    return "f: " + formatNumber(it.f) + " Hz makes waves shorter than 4 cells (" + formatNumber(minLambda) +
           " m); at most " + formatNumber(c4 / minLambda) + " Hz at this grid, size and filter";
  }
  double v = std::hypot(it.vx, it.vz), c = phaseSpeedAt(lambda, p);
  if (!(std::isfinite(v) && v < c))
    return "vx, vz: the source moves at " + formatNumber(v) + " m/s, not slower than its waves (" +
           formatNumber(c) + " m/s)";
  return "";
}

}  // namespace

std::string checkLabItem(const LabItem& it, const Params& p) {
  if (std::string e = checkShape(it, p); !e.empty()) return e;
  if (it.kind == LabKind::Source || it.kind == LabKind::LineSource) return checkSource(it, p);
  return "";
}

bool wallAt(const LabField& f, float size, float x, float z) {
  if (f.wall.empty() || f.n < 2) return false;
  float cell = gridSpacing(size, f.n);
  long col = std::lround(gridCoord(x, size, cell)), row = std::lround(gridCoord(z, size, cell));
  if (col < 0 || row < 0 || col >= f.n || row >= f.n) return false;
  return f.wall[static_cast<size_t>(row) * f.n + col] != 0;
}

}  // namespace sumyeon
