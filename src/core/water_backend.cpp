// The CPU reference backend (see water_backend.h).
#include "core/water_backend.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/grid_coords.h"

namespace sumyeon {

void CpuWater::reset(int n, float size) {
  // NOTE: issue 11: the fields are cleared in place, or freed before the new ones are made, so
  // a reset never holds two grids' fields at once (water-sim at 4096 peaked at 28 B a cell).
  if (field_.n() == n && field_.size() == size) {
    field_.clear();
  } else {
    field_ = HeightField(2, size);
    field_ = HeightField(n, size);
  }
  fix_.assign(static_cast<size_t>(n) * n, 0.0f);
  std::vector<float>().swap(scratch_);
}

void CpuWater::capture(const std::vector<CaptureDisk>& disks) { applyCaptures(field_, fix_, disks); }

void CpuWater::imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options) {
  applyImprints(field_, fix_, imprints, scratch_, options);
}

float CpuWater::peakAbs() {
  float peak = 0.0f;
  for (float v : field_.current()) {
    if (!std::isfinite(v)) return std::numeric_limits<float>::infinity();
    peak = std::max(peak, std::fabs(v));
  }
  return peak;
}

FieldState CpuWater::readState() {
  return FieldState{field_.n(), field_.current(), field_.previous(), fix_};
}

float sampleHeight(const float* h, int n, float size, float x, float z) {
  float spacing = gridSpacing(size, n);
  float gx = std::clamp(gridCoord(x, size, spacing), 0.0f, static_cast<float>(n - 1));
  float gz = std::clamp(gridCoord(z, size, spacing), 0.0f, static_cast<float>(n - 1));
  int x0 = std::min(static_cast<int>(gx), n - 2), z0 = std::min(static_cast<int>(gz), n - 2);
  float fx = gx - static_cast<float>(x0), fz = gz - static_cast<float>(z0);
  const float* r0 = h + static_cast<size_t>(z0) * n + x0;
  const float* r1 = r0 + n;
  float a = r0[0] + fx * (r0[1] - r0[0]);
  float b = r1[0] + fx * (r1[1] - r1[0]);
  return a + fz * (b - a);
}

void CpuWater::requestSamples(const std::vector<glm::vec2>& points) {
  samples_.clear();
  for (const glm::vec2& p : points)
    samples_.push_back(sampleHeight(field_.current().data(), field_.n(), field_.size(), p.x, p.y));
}

bool CpuWater::takeSamples(std::vector<float>& out, bool) {
  out = samples_;
  return true;
}

void WaterBackend::readCorners(const std::vector<GridCell>& cells, std::vector<float>& out) {
  std::vector<float> field;
  readHeights(field);
  int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(field.size()))));
  cornersFromField(field.data(), n, cells, out);
}

void WaterBackend::recordCorners(const std::vector<GridCell>& cells, long long tag) {
  recorded_.push_back(CornerRow{tag, {}});
  readCorners(cells, recorded_.back().corners);
}

void WaterBackend::takeCorners(std::vector<CornerRow>& out, bool) {
  for (CornerRow& row : recorded_) out.push_back(std::move(row));
  recorded_.clear();
}

void WaterBackend::clearSquares() {
  squares_.clear();
  squareSteps_ = 0;
}

void WaterBackend::addSquaresOf(const float* h, size_t cells) {
  if (squares_.size() != cells) squares_.assign(cells, 0.0), squareSteps_ = 0;
  for (size_t i = 0; i < cells; ++i) squares_[i] += static_cast<double>(h[i]) * h[i];
  ++squareSteps_;
}

void WaterBackend::addSquares() {
  readHeights(squareFrame_);
  addSquaresOf(squareFrame_.data(), squareFrame_.size());
}

void WaterBackend::readSquares(std::vector<double>& out) { out = squares_; }

std::vector<double> readLine(WaterBackend& water, const LineSpec& spec, int n, float size) {
  LinePlan plan = planLine(spec, n, size);
  std::vector<float> corners;
  water.readCorners(plan.cells, corners);
  return finishLine(plan, corners);
}

std::string checkState(const FieldState& s) {
  size_t cells = s.n >= 2 ? static_cast<size_t>(s.n) * s.n : 0;
  if (s.n < 2 || s.current.size() != cells || s.previous.size() != cells || s.fixHeight.size() != cells)
    return "writeState: the state's fields do not each hold n * n = " + std::to_string(s.n) + " * " +
           std::to_string(s.n) + " values (h[t] " + std::to_string(s.current.size()) + ", h[t-1] " +
           std::to_string(s.previous.size()) + ", fixHeight " + std::to_string(s.fixHeight.size()) +
           "); nothing changed";
  return "";
}

std::string CpuWater::writeState(const FieldState& s) {
  if (std::string e = checkState(s); !e.empty()) return e;
  if (s.n != field_.n()) reset(s.n, field_.size());
  field_.current() = s.current;
  field_.previous() = s.previous;
  fix_ = s.fixHeight;
  return "";
}

}  // namespace sumyeon
