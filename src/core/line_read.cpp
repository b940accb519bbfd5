// The line read (see line_read.h).
#include "core/line_read.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/grid_coords.h"

namespace sumyeon {

std::string checkLine(const LineSpec& s, int n, const char* who) {
  std::string w = who;
  if (s.kind == LineSpec::Kind::Row || s.kind == LineSpec::Kind::Column) {
    const char* name = s.kind == LineSpec::Kind::Row ? "row" : "column";
    if (s.index < 0 || s.index > n - 1)
      return w + ": " + name + " '" + std::to_string(s.index) + "' is out of range: an integer in [0, " +
             std::to_string(n - 1) + "] (the grid is " + std::to_string(n) + ")";
    return "";
  }
  const double ends[4] = {s.x0, s.z0, s.x1, s.z1};
  const char* names[4] = {"x0", "z0", "x1", "z1"};
  for (int k = 0; k < 4; ++k)
    if (!std::isfinite(ends[k])) return w + ": " + names[k] + " is not a finite number (metres on the water)";
  if (s.samples < 1 || s.samples > kMaxLineSamples)
    return w + ": samples '" + std::to_string(s.samples) + "' is out of range: an integer in [1, " +
           std::to_string(kMaxLineSamples) + "]";
  return "";
}

LinePlan planLine(const LineSpec& s, int n, float size) {
  LinePlan p;
  if (s.kind != LineSpec::Kind::Segment) {
    p.exact = true;
    p.cells.resize(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k)
      p.cells[static_cast<size_t>(k)] = s.kind == LineSpec::Kind::Row ? GridCell{k, s.index} : GridCell{s.index, k};
    p.u.assign(static_cast<size_t>(n), 0.0);
    p.v.assign(static_cast<size_t>(n), 0.0);
    p.inside.assign(static_cast<size_t>(n), 1);
    return p;
  }
  const double last = n - 1;
  for (int k = 0; k < s.samples; ++k) {
    double t = s.samples == 1 ? 0.0 : static_cast<double>(k) / (s.samples - 1);
    double x = s.x0 + (s.x1 - s.x0) * t, z = s.z0 + (s.z1 - s.z0) * t;
    // NOTE: section_plot.js's sample(): fx = (x / size + 0.5) * (n - 1), floor, the last cell shared.
    double fx = gridCoordLine(x, size, n), fz = gridCoordLine(z, size, n);
    bool in = !(fx < 0 || fz < 0 || fx > last || fz > last);
    int i = in ? std::min(static_cast<int>(std::floor(fx)), n - 2) : 0;
    int j = in ? std::min(static_cast<int>(std::floor(fz)), n - 2) : 0;
    p.cells.push_back({i, j});
    p.u.push_back(in ? fx - i : 0.0);
    p.v.push_back(in ? fz - j : 0.0);
    p.inside.push_back(in ? 1 : 0);
  }
  return p;
}

std::vector<double> finishLine(const LinePlan& p, const std::vector<float>& c) {
  std::vector<double> out(p.cells.size(), std::numeric_limits<double>::quiet_NaN());
  for (size_t k = 0; k < p.cells.size() && 4 * k + 3 < c.size(); ++k) {
    if (!p.inside[k]) continue;
    double a = c[4 * k], b = c[4 * k + 1], d = c[4 * k + 2], e = c[4 * k + 3];
    if (p.exact) { out[k] = a; continue; }
    double u = p.u[k], v = p.v[k];
    out[k] = (a * (1 - u) + b * u) * (1 - v) + (d * (1 - u) + e * u) * v;
  }
  return out;
}

void cornersFromField(const float* f, int n, const std::vector<GridCell>& cells, std::vector<float>& out) {
  out.resize(cells.size() * 4);
  for (size_t k = 0; k < cells.size(); ++k) {
    int c = std::clamp(cells[k].col, 0, n - 1), r = std::clamp(cells[k].row, 0, n - 1);
    int c1 = std::min(c + 1, n - 1), r1 = std::min(r + 1, n - 1);
    size_t row0 = static_cast<size_t>(r) * n, row1 = static_cast<size_t>(r1) * n;
    out[4 * k] = f[row0 + c];
    out[4 * k + 1] = f[row0 + c1];
    out[4 * k + 2] = f[row1 + c];
    out[4 * k + 3] = f[row1 + c1];
  }
}

}  // namespace sumyeon
