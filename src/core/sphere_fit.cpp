// Sphere sets from meshes (see sphere_fit.h): the two fits, bisect and inscribed, on the
// sampled mesh of mesh_sampling.h, and the fish's sets.
#include "core/sphere_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <queue>

#include "core/fish_mesh.h"
#include "core/mesh_sampling.h"

namespace sumyeon {
namespace {

using sampling::distanceToSurface;
using sampling::Grid;
using sampling::Samples;
using sampling::sphereVolume;

const ParamSpec kSphereCount{ParamId::Count, "sphereCount", "spheres", "", 8, 1, 64, true, nullptr,
                             "spheres fitted to a mesh"};
const ParamSpec kResolution{ParamId::Count, "resolution", "resolution", "", 64, 8, 256, true, nullptr,
                            "sample cells along a mesh's largest extent"};

// The smallest float sphere around the centre (rounded to float) holding every point.
FitSphere enclose(const glm::dvec3& centre, double r2max) {
  FitSphere s{glm::vec3(centre), 0.0f};
  s.radius = std::nextafter(static_cast<float>(std::sqrt(r2max)), INFINITY);
  return s;
}

struct Cell {
  std::vector<uint32_t> samples, vertices;
  FitSphere sphere{};
  double cost = 0;
  bool splittable = false;
  glm::dvec3 lo{0}, hi{0};  // the bounding box of its points
};

void fitCell(Cell& c, const Samples& s, const TriMesh& m) {
  c.lo = glm::dvec3(INFINITY);
  c.hi = glm::dvec3(-INFINITY);
  for (uint32_t i : c.samples) { c.lo = glm::min(c.lo, s.points[i]); c.hi = glm::max(c.hi, s.points[i]); }
  for (uint32_t i : c.vertices) { c.lo = glm::min(c.lo, glm::dvec3(m.positions[i])); c.hi = glm::max(c.hi, glm::dvec3(m.positions[i])); }
  glm::dvec3 centre(glm::vec3(0.5 * (c.lo + c.hi)));
  double r2 = 0;
  for (uint32_t i : c.samples) { glm::dvec3 d = s.points[i] - centre; r2 = std::max(r2, glm::dot(d, d)); }
  for (uint32_t i : c.vertices) { glm::dvec3 d = glm::dvec3(m.positions[i]) - centre; r2 = std::max(r2, glm::dot(d, d)); }
  c.sphere = enclose(centre, r2);
  double h = s.grid.h;
  c.cost = sphereVolume(c.sphere.radius) - static_cast<double>(c.samples.size()) * h * h * h;
  glm::dvec3 ext = c.hi - c.lo;
  c.splittable = c.samples.size() >= 2 && std::max({ext.x, ext.y, ext.z}) > h;
}

std::vector<FitSphere> fitBisect(const TriMesh& m, const Samples& s, int count) {
  std::vector<Cell> cells(1);
  for (uint32_t i = 0; i < s.points.size(); ++i) cells[0].samples.push_back(i);
  for (uint32_t i = 0; i < m.positions.size(); ++i) cells[0].vertices.push_back(i);
  fitCell(cells[0], s, m);
  while (static_cast<int>(cells.size()) < count) {
    int worst = -1;
    for (size_t i = 0; i < cells.size(); ++i)
      if (cells[i].splittable && (worst < 0 || cells[i].cost > cells[static_cast<size_t>(worst)].cost))
        worst = static_cast<int>(i);
    if (worst < 0) break;
    Cell& c = cells[static_cast<size_t>(worst)];
    // The split: across the axis and at the place (a quarter to three quarters of the cell)
    // that leaves the least sphere volume; the longest axis's middle first, so that it wins ties.
    glm::dvec3 ext = c.hi - c.lo;
    std::array<int, 3> axes{0, 1, 2};
    std::stable_sort(axes.begin(), axes.end(), [&](int a, int b) { return ext[a] > ext[b]; });
    Cell left, right;
    double best = INFINITY;
    for (int axis : axes) {
      if (ext[axis] <= s.grid.h) continue;
      for (double share : {0.5, 0.375, 0.625, 0.25, 0.75}) {
        double cut = c.lo[axis] + share * ext[axis];
        Cell l, r;
        for (uint32_t i : c.samples) (s.points[i][axis] < cut ? l : r).samples.push_back(i);
        for (uint32_t i : c.vertices) (m.positions[i][axis] < cut ? l : r).vertices.push_back(i);
        if (l.samples.empty() || r.samples.empty()) continue;
        fitCell(l, s, m);
        fitCell(r, s, m);
        double v = sphereVolume(l.sphere.radius) + sphereVolume(r.sphere.radius);
        if (v < best) {
          best = v;
          left = std::move(l);
          right = std::move(r);
        }
      }
    }
    if (!(best < INFINITY)) {
      c.splittable = false;  // every cut leaves one side only surface thinner than a sample
      continue;
    }
    c = std::move(left);
    cells.push_back(std::move(right));
  }
  std::vector<FitSphere> out;
  for (const Cell& c : cells) out.push_back(c.sphere);
  return out;
}

// The inscribed fit's candidates: the medial ridge, the inside samples at a local maximum of
// the distance to the outside (d2) along at least one axis (the mid-plane of a slab, the axis
// of a tube).
std::vector<uint32_t> ridgeCandidates(const Samples& s, const std::vector<double>& d2) {
  const Grid& g = s.grid;
  std::vector<uint32_t> candidates;
  auto d2At = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= g.n[0] || j >= g.n[1] || k >= g.n[2]) return 0.0;
    return d2[g.index(i, j, k)];
  };
  for (uint32_t p = 0; p < s.points.size(); ++p) {
    size_t c = s.cells[p];
    int i = static_cast<int>(c % g.n[0]), j = static_cast<int>(c / g.n[0] % g.n[1]), k = static_cast<int>(c / g.n[0] / g.n[1]);
    double d = d2[c];
    // At least both neighbours, above one of them (a plateau is not a ridge; a ridge two
    // samples wide keeps both).
    auto peak = [d](double a, double b) { return a <= d && b <= d && (a < d || b < d); };
    bool ridge = peak(d2At(i - 1, j, k), d2At(i + 1, j, k)) || peak(d2At(i, j - 1, k), d2At(i, j + 1, k)) ||
                 peak(d2At(i, j, k - 1), d2At(i, j, k + 1));
    if (ridge) candidates.push_back(p);
  }
  return candidates;
}

// The inside samples the inscribed fit's spheres have covered so far.
struct Coverage {
  const Samples& s;
  std::vector<uint8_t> covered;

  explicit Coverage(const Samples& samples) : s(samples), covered(samples.grid.size(), 0) {}
  // Uncovered inside samples within rCells of candidate p (marked covered where `mark`);
  // scoring (not marking) a large sphere counts every stride-th sample in each direction (at
  // most 9 a side), weighted by stride^3.
  size_t gain(uint32_t p, double rCells, bool mark) {
    const Grid& g = s.grid;
    size_t c = s.cells[p];
    int i = static_cast<int>(c % g.n[0]), j = static_cast<int>(c / g.n[0] % g.n[1]), k = static_cast<int>(c / g.n[0] / g.n[1]);
    int r = static_cast<int>(std::floor(rCells));
    int stride = mark ? 1 : std::max(1, (r + 3) / 4);
    r -= r % stride;
    size_t n = 0;
    for (int dk = -r; dk <= r; dk += stride)
      for (int dj = -r; dj <= r; dj += stride)
        for (int di = -r; di <= r; di += stride) {
          if (di * di + dj * dj + dk * dk > rCells * rCells) continue;
          int a = i + di, b = j + dj, e = k + dk;
          if (a < 0 || b < 0 || e < 0 || a >= g.n[0] || b >= g.n[1] || e >= g.n[2]) continue;
          size_t q = g.index(a, b, e);
          if (!s.inside[q] || covered[q]) continue;
          ++n;
          if (mark) covered[q] = 1;
        }
    return n * static_cast<size_t>(stride * stride * stride);
  }
};

std::vector<FitSphere> fitInscribed(const TriMesh& m, const Samples& s, int count) {
  const Grid& g = s.grid;
  std::vector<double> d2 = sampling::distanceToOutside(g, s.inside);
  std::vector<uint32_t> candidates = ridgeCandidates(s, d2);
  auto radiusCells = [&](uint32_t p) { return std::max(0.5, std::sqrt(d2[s.cells[p]]) - 0.5); };
  Coverage coverage(s);
  // Lazy greedy: a candidate's gain only falls as spheres are added.
  std::priority_queue<std::pair<double, int64_t>> queue;  // (gain, -candidate) for determinism
  for (size_t ci = 0; ci < candidates.size(); ++ci) {
    double r = radiusCells(candidates[ci]);
    queue.push({sphereVolume(r + 0.87), -static_cast<int64_t>(ci)});  // at least its sample count
  }
  std::vector<FitSphere> out;
  std::vector<uint32_t> chosen;  // their candidates
  while (static_cast<int>(out.size()) < count && !queue.empty()) {
    auto [stale, neg] = queue.top();
    queue.pop();
    uint32_t p = candidates[static_cast<size_t>(-neg)];
    // Wholly inside a chosen sphere (in cells): nothing to gain, no need to count.
    double rp = radiusCells(p);
    bool inside = false;
    for (size_t k = 0; k < chosen.size() && !inside; ++k)
      inside = glm::length(s.points[p] - s.points[chosen[k]]) / g.h + rp <= radiusCells(chosen[k]);
    if (inside) continue;
    // Scored one cell inside its radius: a sphere a cell beside a chosen one would otherwise
    // score the thin crescent between them, which on a large sphere is many samples.
    double fresh = static_cast<double>(coverage.gain(p, std::max(0.5, radiusCells(p) - 1.0), false));
    if (fresh <= 0) continue;
    if (!queue.empty() && fresh < queue.top().first) { queue.push({fresh, neg}); continue; }
    coverage.gain(p, radiusCells(p), true);
    chosen.push_back(p);
    // The sphere's radius: the exact distance from its centre to the surface.
    glm::dvec3 centre(glm::vec3(s.points[p]));
    double r = distanceToSurface(m, centre);
    out.push_back({glm::vec3(centre), std::nextafter(static_cast<float>(r), 0.0f)});
  }
  return out;
}

}  // namespace

const ParamSpec& sphereCountSpec() { return kSphereCount; }
const char* sphereFitMethods() { return "inscribed|bisect"; }

SphereFit fitSpheres(const TriMesh& m, const SphereFitOptions& o) {
  SphereFit f;
  if (std::string e = checkRange(kSphereCount.name, o.count, kSphereCount); !e.empty()) { f.error = e; return f; }
  if (std::string e = checkRange(kResolution.name, o.resolution, kResolution); !e.empty()) { f.error = e; return f; }
  if (o.method != "bisect" && o.method != "inscribed") {
    f.error = "method: '" + printable(o.method) + "' is not one of " + sphereFitMethods();
    return f;
  }
  if (m.indices.empty() || !(sampling::largestExtent(m) > 0)) { f.error = "mesh: no triangles to fit spheres to"; return f; }
  Samples s = sampling::sampleMesh(m, isClosed(m), o.resolution);
  if (s.points.empty()) {
    f.error = "mesh: it encloses no sample of a " + std::to_string(o.resolution) + "-cell grid (too thin or open)";
    return f;
  }
  f.spheres = o.method == "bisect" ? fitBisect(m, s, o.count) : fitInscribed(m, s, o.count);
  f.quality = measureSpheres(m, f.spheres, o.resolution);
  return f;
}

TriMesh fishTriMesh() {
  Mesh fish = makeFishMesh();
  TriMesh t;
  t.positions = fish.positions;
  t.indices.assign(fish.indices.begin(), fish.indices.end());
  return closedParts(weld(t));
}

const std::vector<FitSphere>& fishSphereSet(int n) {
  static std::mutex lock;
  static std::map<int, std::vector<FitSphere>> cache;
  n = std::min(64, std::max(1, n));
  std::lock_guard<std::mutex> guard(lock);
  auto it = cache.find(n);
  if (it == cache.end()) {
    SphereFitOptions o;
    o.count = n;
    o.resolution = 96;
    it = cache.emplace(n, fitSpheres(fishTriMesh(), o).spheres).first;
  }
  return it->second;
}

}  // namespace sumyeon
