// The intensity's line read and theory lines (intensity.h).
#include "core/intensity.h"

#include <algorithm>
#include <cmath>

#include "core/scene.h"

namespace sumyeon {
namespace {

const LabItem* firstSine(const std::vector<LabItem>& items) {
  for (const LabItem& it : items)
    if ((it.kind == LabKind::Source || it.kind == LabKind::LineSource) && it.wave == Waveform::Sine) return &it;
  return nullptr;
}

// Where a ray from (x, z) along the unit (dx, dz) leaves the square of half side h.
double toEdge(double x, double z, double dx, double dz, double h) {
  double t = 1e30;
  if (std::fabs(dx) > 1e-12) t = std::min(t, ((dx > 0 ? h : -h) - x) / dx);
  if (std::fabs(dz) > 1e-12) t = std::min(t, ((dz > 0 ? h : -h) - z) / dz);
  return std::max(t, 0.0);
}

// The rays of m = -M..M about the normal (nx, nz), the axis (ux, uz) along d, from (cx, cz).
void addRays(std::vector<TheoryLine>& out, double cx, double cz, double ux, double uz, double nx, double nz,
             double lambda, double d, double half) {
  int most = static_cast<int>(std::floor(d / lambda - 1e-9));
  for (int m = -most; m <= most; ++m) {
    double s = m * lambda / d, c = std::sqrt(std::max(0.0, 1.0 - s * s));
    double dx = c * nx + s * ux, dz = c * nz + s * uz, t = toEdge(cx, cz, dx, dz, half);
    out.push_back(TheoryLine{m, cx, cz, cx + t * dx, cz + t * dz});
  }
}

}  // namespace

std::vector<double> fieldLine(const std::vector<float>& field, const LineSpec& spec, int n, float size) {
  LinePlan plan = planLine(spec, n, size);
  std::vector<float> corners;
  cornersFromField(field.data(), n, plan.cells, corners);
  return finishLine(plan, corners);
}

std::string sceneIntensityLine(Scene& scene, const LineSpec& spec, std::vector<double>& out) {
  out.clear();
  if (!scene.intensityOn()) return "intensityLine: the intensity is not being measured; start it first (startIntensity)";
  std::vector<float> mean;
  scene.intensity(mean);
  out = fieldLine(mean, spec, scene.params().grid(), scene.params().size());
  return "";
}

std::vector<TheoryLine> theoryLines(const std::vector<LabItem>& items, const Params& params) {
  std::vector<TheoryLine> out;
  const LabItem* source = firstSine(items);
  if (!source) return out;
  double lambda = sourceWavelength(source->f, params), half = 0.5 * params.size();
  if (!(lambda > 0)) return out;
  for (const LabItem& it : items) {
    if (it.kind != LabKind::Slits || it.n < 2 || !(it.d > 0)) continue;
    double ux = it.x1 - it.x0, uz = it.z1 - it.z0, len = std::hypot(ux, uz);
    if (!(len > 0)) continue;
    ux /= len, uz /= len;
    double cx = 0.5 * (it.x0 + it.x1), cz = 0.5 * (it.z0 + it.z1), nx = -uz, nz = ux;
    // Away from the source: a line source's midpoint, or the point source.
    double sx = source->x0, sz = source->z0;
    if (source->kind == LabKind::LineSource) sx = 0.5 * (source->x0 + source->x1), sz = 0.5 * (source->z0 + source->z1);
    if ((sx - cx) * nx + (sz - cz) * nz > 0) nx = -nx, nz = -nz;
    addRays(out, cx, cz, ux, uz, nx, nz, lambda, it.d, half);
    return out;
  }
  const LabItem* a = nullptr;
  for (const LabItem& it : items) {
    if (it.kind != LabKind::Source || it.wave != Waveform::Sine) continue;
    if (!a) { a = &it; continue; }
    if (it.f != a->f || std::fabs(std::remainder(it.phase - a->phase, 360.0)) > 1e-9) continue;
    double ux = it.x0 - a->x0, uz = it.z0 - a->z0, d = std::hypot(ux, uz);
    if (!(d > 0)) continue;
    ux /= d, uz /= d;
    double cx = 0.5 * (a->x0 + it.x0), cz = 0.5 * (a->z0 + it.z0);
    addRays(out, cx, cz, ux, uz, -uz, ux, lambda, d, half);
    addRays(out, cx, cz, ux, uz, uz, -ux, lambda, d, half);
    return out;
  }
  return out;
}

double intensityReference(const std::vector<LabItem>& items) {
  double a = 0;
  for (const LabItem& it : items)
    if ((it.kind == LabKind::Source || it.kind == LabKind::LineSource) && it.wave == Waveform::Sine) a = std::max(a, it.a);
  if (!(a > 0)) a = 0.01;
  return 0.5 * a * a;
}

}  // namespace sumyeon
