// Sphere sets from meshes (see sphere_fit.h): the sampled inside test, the measure, the two
// fits, and the fish's sets.
#include "core/sphere_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <queue>

#include "core/fish_mesh.h"

namespace sumyeon {
namespace {

const ParamSpec kSphereCount{ParamId::Count, "sphereCount", "spheres", "", 8, 1, 64, true, nullptr,
                             "spheres fitted to a mesh"};
const ParamSpec kResolution{ParamId::Count, "resolution", "resolution", "", 64, 8, 256, true, nullptr,
                            "sample cells along a mesh's largest extent"};
constexpr double kPi = 3.14159265358979323846;

// Cubic cells of side h from origin; samples at the cell centres.
struct Grid {
  glm::dvec3 origin{0};
  double h = 1;
  std::array<int, 3> n{1, 1, 1};
  size_t size() const { return static_cast<size_t>(n[0]) * n[1] * n[2]; }
  size_t index(int i, int j, int k) const { return static_cast<size_t>(i) + static_cast<size_t>(n[0]) * (static_cast<size_t>(j) + static_cast<size_t>(n[1]) * k); }
  double coord(int axis, int i) const { return origin[axis] + (i + 0.5) * h; }
  glm::dvec3 centre(int i, int j, int k) const { return {coord(0, i), coord(1, j), coord(2, k)}; }
};

// Cells of side h covering [lo, hi], centred on it.
Grid gridOver(glm::dvec3 lo, glm::dvec3 hi, double h) {
  Grid g;
  g.h = h;
  for (int a = 0; a < 3; ++a) {
    double ext = hi[a] - lo[a];
    g.n[a] = std::max(1, static_cast<int>(std::ceil(ext / h - 1e-9)));
    g.origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * g.n[a] * h;
  }
  return g;
}

void bounds(const TriMesh& m, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(INFINITY);
  hi = glm::dvec3(-INFINITY);
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
}

double largestExtent(const TriMesh& m) {
  glm::dvec3 lo, hi;
  bounds(m, lo, hi);
  return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
}

struct P2 {
  double u, v;
};

// The side of p from the edge a->b (+1 or -1, never 0): the edge's line is evaluated in one
// canonical direction, so two triangles sharing the edge see exactly opposite values, and a
// point on the line counts as shifted by (epsilon, epsilon^2).
int edgeSide(P2 a, P2 b, P2 p) {
  bool swap = b.u < a.u || (b.u == a.u && b.v < a.v);
  if (swap) std::swap(a, b);
  double f = (b.u - a.u) * (p.v - a.v) - (b.v - a.v) * (p.u - a.u);
  int s = f > 0 ? 1 : f < 0 ? -1 : (b.v != a.v ? (b.v > a.v ? -1 : 1) : 1);
  return swap ? -s : s;
}

// Where the ray through p along `axis` meets the triangle, if it does.
bool crossing(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, int axis, P2 p, double& t) {
  int ua = (axis + 1) % 3, va = (axis + 2) % 3;
  P2 pa{a[ua], a[va]}, pb{b[ua], b[va]}, pc{c[ua], c[va]};
  double area = (pb.u - pa.u) * (pc.v - pa.v) - (pb.v - pa.v) * (pc.u - pa.u);
  if (area == 0) return false;  // seen edge-on: its neighbours' shared edges decide
  int s0 = edgeSide(pa, pb, p), s1 = edgeSide(pb, pc, p), s2 = edgeSide(pc, pa, p);
  if (s0 != s1 || s1 != s2) return false;
  double wa = (pc.u - pb.u) * (p.v - pb.v) - (pc.v - pb.v) * (p.u - pb.u);
  double wb = (pa.u - pc.u) * (p.v - pc.v) - (pa.v - pc.v) * (p.u - pc.u);
  double wc = (pb.u - pa.u) * (p.v - pa.v) - (pb.v - pa.v) * (p.u - pa.u);
  t = (wa * a[axis] + wb * b[axis] + wc * c[axis]) / (wa + wb + wc);
  return true;
}

// Inside samples of the grid: parity along x (closed), or the six-ray majority (open).
std::vector<uint8_t> classify(const TriMesh& m, const Grid& g, bool closed) {
  std::vector<uint8_t> votes(g.size(), 0);
  int axes = closed ? 1 : 3;
  for (int axis = 0; axis < axes; ++axis) {
    int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    // Rows of samples along `axis`, indexed by their (u, v) sample.
    std::vector<std::vector<double>> rows(static_cast<size_t>(g.n[ua]) * g.n[va]);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
      glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
      double lu = std::min({a[ua], b[ua], c[ua]}), hu = std::max({a[ua], b[ua], c[ua]});
      double lv = std::min({a[va], b[va], c[va]}), hv = std::max({a[va], b[va], c[va]});
      int j0 = std::max(0, static_cast<int>(std::ceil((lu - g.origin[ua]) / g.h - 0.5)) - 1);
      int j1 = std::min(g.n[ua] - 1, static_cast<int>(std::floor((hu - g.origin[ua]) / g.h - 0.5)) + 1);
      int k0 = std::max(0, static_cast<int>(std::ceil((lv - g.origin[va]) / g.h - 0.5)) - 1);
      int k1 = std::min(g.n[va] - 1, static_cast<int>(std::floor((hv - g.origin[va]) / g.h - 0.5)) + 1);
      for (int k = k0; k <= k1; ++k)
        for (int j = j0; j <= j1; ++j) {
          double tt;
          if (crossing(a, b, c, axis, {g.coord(ua, j), g.coord(va, k)}, tt))
            rows[static_cast<size_t>(k) * g.n[ua] + j].push_back(tt);
        }
    }
    for (int k = 0; k < g.n[va]; ++k)
      for (int j = 0; j < g.n[ua]; ++j) {
        std::vector<double>& r = rows[static_cast<size_t>(k) * g.n[ua] + j];
        if (r.empty()) continue;
        std::sort(r.begin(), r.end());
        size_t before = 0;
        for (int i = 0; i < g.n[axis]; ++i) {
          double x = g.coord(axis, i);
          while (before < r.size() && r[before] < x) ++before;
          std::array<int, 3> idx{};
          idx[axis] = i; idx[ua] = j; idx[va] = k;
          size_t s = g.index(idx[0], idx[1], idx[2]);
          votes[s] = static_cast<uint8_t>(votes[s] + (before & 1) + (closed ? 0 : ((r.size() - before) & 1)));
        }
      }
  }
  for (uint8_t& v : votes) v = closed ? v : v >= 4;
  return votes;
}

double sphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// Marks the samples inside any sphere.
std::vector<uint8_t> unionMask(const Grid& g, const std::vector<FitSphere>& spheres) {
  std::vector<uint8_t> in(g.size(), 0);
  for (const FitSphere& s : spheres) {
    glm::dvec3 c(s.centre);
    double r = s.radius;
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::max(0, static_cast<int>(std::floor((c[a] - r - g.origin[a]) / g.h - 0.5)));
      hi[a] = std::min(g.n[a] - 1, static_cast<int>(std::ceil((c[a] + r - g.origin[a]) / g.h - 0.5)));
    }
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) {
          glm::dvec3 d = g.centre(i, j, k) - c;
          if (glm::dot(d, d) <= r * r) in[g.index(i, j, k)] = 1;
        }
  }
  return in;
}

// Squared distance from p to the triangle (Ericson, Real-Time Collision Detection 5.1.5).
double distance2ToTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  glm::dvec3 ab = b - a, ac = c - a, ap = p - a, q;
  double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) q = a;
  else {
    glm::dvec3 bp = p - b;
    double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    glm::dvec3 cp = p - c;
    double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
    if (d3 >= 0 && d4 <= d3) q = b;
    else if (vc <= 0 && d1 >= 0 && d3 <= 0) q = a + ab * (d1 / (d1 - d3));
    else if (d6 >= 0 && d5 <= d6) q = c;
    else if (vb <= 0 && d2 >= 0 && d6 <= 0) q = a + ac * (d2 / (d2 - d6));
    else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) q = b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    else {
      double den = 1.0 / (va + vb + vc);
      q = a + ab * (vb * den) + ac * (vc * den);
    }
  }
  glm::dvec3 d = p - q;
  return glm::dot(d, d);
}

double distanceToSurface(const TriMesh& m, const glm::dvec3& p) {
  double best = INFINITY;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    best = std::min(best, distance2ToTriangle(p, glm::dvec3(m.positions[m.indices[t]]),
                                              glm::dvec3(m.positions[m.indices[t + 1]]),
                                              glm::dvec3(m.positions[m.indices[t + 2]])));
  return std::sqrt(best);
}

// One-dimensional squared distance transform (Felzenszwalb and Huttenlocher), in place.
void distance1d(std::vector<double>& f, std::vector<double>& d, std::vector<int>& v, std::vector<double>& z) {
  int n = static_cast<int>(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -INFINITY;
  z[1] = INFINITY;
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      int p = v[static_cast<size_t>(k)];
      s = ((f[static_cast<size_t>(q)] + q * q) - (f[static_cast<size_t>(p)] + p * p)) / (2.0 * q - 2.0 * p);
      if (std::isnan(s)) s = INFINITY;  // both infinite
      if (s <= z[static_cast<size_t>(k)] && k > 0) --k;
      else break;
    }
    if (s <= z[static_cast<size_t>(k)]) {  // k == 0: q replaces the only parabola
      v[0] = q;
      z[1] = INFINITY;
      continue;
    }
    ++k;
    v[static_cast<size_t>(k)] = q;
    z[static_cast<size_t>(k)] = s;
    z[static_cast<size_t>(k) + 1] = INFINITY;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<size_t>(k) + 1] < q) ++k;
    int p = v[static_cast<size_t>(k)];
    d[static_cast<size_t>(q)] = (q - p) * static_cast<double>(q - p) + f[static_cast<size_t>(p)];
  }
}

// Squared distance, in cells, from each sample to the nearest outside sample (the grid's
// outside border counts as outside).
std::vector<double> distanceToOutside(const Grid& g, const std::vector<uint8_t>& inside) {
  // A padded copy so that the border is outside.
  std::array<int, 3> n{g.n[0] + 2, g.n[1] + 2, g.n[2] + 2};
  auto at = [&](int i, int j, int k) { return static_cast<size_t>(i) + static_cast<size_t>(n[0]) * (static_cast<size_t>(j) + static_cast<size_t>(n[1]) * k); };
  std::vector<double> d(static_cast<size_t>(n[0]) * n[1] * n[2], 0.0);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (inside[g.index(i, j, k)]) d[at(i + 1, j + 1, k + 1)] = INFINITY;
  int most = std::max({n[0], n[1], n[2]});
  std::vector<double> f(static_cast<size_t>(most)), out(static_cast<size_t>(most)), z(static_cast<size_t>(most) + 1);
  std::vector<int> v(static_cast<size_t>(most));
  for (int axis = 0; axis < 3; ++axis) {
    int ua = (axis + 1) % 3, va = (axis + 2) % 3;
    f.resize(static_cast<size_t>(n[axis]));
    out.resize(f.size());
    for (int b = 0; b < n[va]; ++b)
      for (int a = 0; a < n[ua]; ++a) {
        std::array<int, 3> idx{};
        idx[ua] = a; idx[va] = b;
        for (int i = 0; i < n[axis]; ++i) { idx[axis] = i; f[static_cast<size_t>(i)] = d[at(idx[0], idx[1], idx[2])]; }
        distance1d(f, out, v, z);
        for (int i = 0; i < n[axis]; ++i) { idx[axis] = i; d[at(idx[0], idx[1], idx[2])] = out[static_cast<size_t>(i)]; }
      }
  }
  std::vector<double> r(g.size());
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) r[g.index(i, j, k)] = d[at(i + 1, j + 1, k + 1)];
  return r;
}

struct Samples {
  Grid grid;
  std::vector<uint8_t> inside;
  std::vector<glm::dvec3> points;   // the inside samples
  std::vector<size_t> cells;        // their grid index
};

Samples sampleMesh(const TriMesh& m, bool closed, int resolution) {
  Samples s;
  glm::dvec3 lo, hi;
  bounds(m, lo, hi);
  double ext = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  s.grid = gridOver(lo, hi, ext / resolution);
  s.inside = classify(m, s.grid, closed);
  for (int k = 0; k < s.grid.n[2]; ++k)
    for (int j = 0; j < s.grid.n[1]; ++j)
      for (int i = 0; i < s.grid.n[0]; ++i)
        if (s.inside[s.grid.index(i, j, k)]) {
          s.points.push_back(s.grid.centre(i, j, k));
          s.cells.push_back(s.grid.index(i, j, k));
        }
  return s;
}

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

std::vector<FitSphere> fitInscribed(const TriMesh& m, const Samples& s, int count) {
  const Grid& g = s.grid;
  std::vector<double> d2 = distanceToOutside(g, s.inside);
  // Candidates: the medial ridge, the inside samples at a local maximum of the distance to the
  // outside along at least one axis (the mid-plane of a slab, the axis of a tube).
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
  auto radiusCells = [&](uint32_t p) { return std::max(0.5, std::sqrt(d2[s.cells[p]]) - 0.5); };
  std::vector<uint8_t> covered(g.size(), 0);
  // Uncovered inside samples within rCells of candidate p; scoring (not marking) a large
  // sphere counts every stride-th sample in each direction (at most 9 a side), weighted by
  // stride^3.
  auto gain = [&](uint32_t p, double rCells, bool mark) {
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
  };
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
    double fresh = static_cast<double>(gain(p, std::max(0.5, radiusCells(p) - 1.0), false));
    if (fresh <= 0) continue;
    if (!queue.empty() && fresh < queue.top().first) { queue.push({fresh, neg}); continue; }
    gain(p, radiusCells(p), true);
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

double sampledVolume(const TriMesh& m, bool closed, int resolution) {
  if (m.indices.empty()) return 0;
  Samples s = sampleMesh(m, closed, resolution);
  return static_cast<double>(s.points.size()) * s.grid.h * s.grid.h * s.grid.h;
}

std::vector<bool> insidePoints(const TriMesh& m, const std::vector<glm::vec3>& points, bool closed) {
  std::vector<bool> out;
  for (const glm::vec3& q : points) {
    glm::dvec3 p(q);
    int votes = 0;
    for (int axis = 0; axis < (closed ? 1 : 3); ++axis) {
      int ua = (axis + 1) % 3, va = (axis + 2) % 3;
      size_t before = 0, after = 0;
      for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        double tt;
        if (crossing(glm::dvec3(m.positions[m.indices[t]]), glm::dvec3(m.positions[m.indices[t + 1]]),
                     glm::dvec3(m.positions[m.indices[t + 2]]), axis, {p[ua], p[va]}, tt))
          ++(tt < p[axis] ? before : after);
      }
      votes += static_cast<int>(before & 1) + (closed ? 0 : static_cast<int>(after & 1));
    }
    out.push_back(closed ? votes == 1 : votes >= 4);
  }
  return out;
}

SphereSetQuality measureSpheres(const TriMesh& m, const std::vector<FitSphere>& spheres, int resolution) {
  SphereSetQuality q;
  if (m.indices.empty()) return q;
  glm::dvec3 lo, hi;
  bounds(m, lo, hi);
  double h = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / resolution;
  for (const FitSphere& s : spheres) {
    lo = glm::min(lo, glm::dvec3(s.centre) - static_cast<double>(s.radius));
    hi = glm::max(hi, glm::dvec3(s.centre) + static_cast<double>(s.radius));
  }
  Grid g = gridOver(lo, hi, h);
  std::vector<uint8_t> inside = classify(m, g, isClosed(m));
  std::vector<uint8_t> in = unionMask(g, spheres);
  size_t mesh = 0, both = 0, uni = 0;
  for (size_t i = 0; i < g.size(); ++i) {
    mesh += inside[i];
    uni += in[i];
    both += inside[i] & in[i];
  }
  double cell = h * h * h;
  q.meshVolume = static_cast<double>(mesh) * cell;
  q.unionVolume = static_cast<double>(uni) * cell;
  q.coverage = mesh ? static_cast<double>(both) / static_cast<double>(mesh) : 0;
  q.excess = uni ? static_cast<double>(uni - both) / static_cast<double>(uni) : 0;
  return q;
}

SphereFit fitSpheres(const TriMesh& m, const SphereFitOptions& o) {
  SphereFit f;
  if (std::string e = checkRange(kSphereCount.name, o.count, kSphereCount); !e.empty()) { f.error = e; return f; }
  if (std::string e = checkRange(kResolution.name, o.resolution, kResolution); !e.empty()) { f.error = e; return f; }
  if (o.method != "bisect" && o.method != "inscribed") {
    f.error = "method: '" + printable(o.method) + "' is not one of " + sphereFitMethods();
    return f;
  }
  if (m.indices.empty() || !(largestExtent(m) > 0)) { f.error = "mesh: no triangles to fit spheres to"; return f; }
  Samples s = sampleMesh(m, isClosed(m), o.resolution);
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
