// The sampled mesh (see mesh_sampling.h): the grid, the watertight ray-parity inside test and
// the open mesh's six-ray vote, the spheres' union on the grid, the distances to the surface
// (exact) and to the outside (a distance transform), and sphere_fit.h's sampled measures.
#include "core/mesh_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/sphere_fit.h"

namespace sumyeon {
namespace sampling {
namespace {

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

}  // namespace

double largestExtent(const TriMesh& m) {
  glm::dvec3 lo, hi;
  bounds(m, lo, hi);
  return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
}

double distanceToSurface(const TriMesh& m, const glm::dvec3& p) {
  double best = INFINITY;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    best = std::min(best, distance2ToTriangle(p, glm::dvec3(m.positions[m.indices[t]]),
                                              glm::dvec3(m.positions[m.indices[t + 1]]),
                                              glm::dvec3(m.positions[m.indices[t + 2]])));
  return std::sqrt(best);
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

}  // namespace sampling

using sampling::bounds;
using sampling::classify;
using sampling::crossing;
using sampling::Grid;
using sampling::gridOver;
using sampling::Samples;
using sampling::unionMask;

double sampledVolume(const TriMesh& m, bool closed, int resolution) {
  if (m.indices.empty()) return 0;
  Samples s = sampling::sampleMesh(m, closed, resolution);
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

}  // namespace sumyeon
