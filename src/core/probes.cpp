// Probes (see probes.h).
#include "core/probes.h"

#include <cmath>
#include <limits>

#include "core/water_backend.h"

namespace sumyeon {
namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
long long tagOf(int layout, int step) { return (static_cast<long long>(layout) << 32) | static_cast<unsigned>(step); }
}  // namespace

int ProbeRecorder::add(double x, double z, std::string& error) {
  if (probes_.size() >= static_cast<size_t>(kMaxProbes)) {
    error = "probe: at most " + std::to_string(kMaxProbes) + " probes at once; remove one first";
    return -1;
  }
  probes_.push_back(ProbePoint{nextId_++, x, z});
  ringHeights_.emplace_back(static_cast<size_t>(kProbeWindow), kNaN);
  replan(n_, size_);
  return probes_.back().id;
}

bool ProbeRecorder::remove(int id) {
  for (size_t k = 0; k < probes_.size(); ++k) {
    if (probes_[k].id != id) continue;
    probes_.erase(probes_.begin() + static_cast<std::ptrdiff_t>(k));
    ringHeights_.erase(ringHeights_.begin() + static_cast<std::ptrdiff_t>(k));
    replan(n_, size_);
    return true;
  }
  return false;
}

void ProbeRecorder::clear() {
  probes_.clear();
  ringHeights_.clear();
  replan(n_, size_);
  forget();
}

void ProbeRecorder::replan(int n, float size) {
  if (n != n_ || size != size_) forget();  // another water: the old heights mean nothing on it
  n_ = n;
  size_ = size;
  plan_ = LinePlan{};
  Layout layout;
  layout.number = ++layout_;
  for (const ProbePoint& p : probes_) layout.ids.push_back(p.id);
  if (n_ >= 2) {
    // One one-sample segment per probe, the plans joined: the line read's cells and weights.
    for (const ProbePoint& p : probes_) {
      LineSpec spec;
      spec.x0 = spec.x1 = p.x;
      spec.z0 = spec.z1 = p.z;
      spec.samples = 1;
      LinePlan one = planLine(spec, n_, size_);
      plan_.cells.push_back(one.cells[0]);
      plan_.u.push_back(one.u[0]);
      plan_.v.push_back(one.v[0]);
      plan_.inside.push_back(one.inside[0]);
    }
  }
  layout.plan = plan_;
  layouts_.push_back(std::move(layout));
  if (layouts_.size() > 16) layouts_.erase(layouts_.begin());
}

void ProbeRecorder::forget() {
  ringSteps_.assign(static_cast<size_t>(kProbeWindow), 0);
  for (auto& ring : ringHeights_) ring.assign(static_cast<size_t>(kProbeWindow), kNaN);
  head_ = count_ = 0;
  layouts_.clear();  // rows still in flight are of the water before: dropped
}

void ProbeRecorder::record(WaterBackend& water, int step) {
  if (probes_.empty()) return;
  if (layouts_.empty() || layouts_.back().number != layout_) replan(n_, size_);
  water.recordCorners(plan_.cells, tagOf(layout_, step));
  collect(water, false);
}

void ProbeRecorder::collect(WaterBackend& water, bool wait) {
  std::vector<WaterBackend::CornerRow> rows;
  water.takeCorners(rows, wait);
  for (const auto& row : rows) {
    int number = static_cast<int>(row.tag >> 32);
    for (const Layout& layout : layouts_) {
      if (layout.number != number || row.corners.size() != 4 * layout.plan.cells.size()) continue;
      push(static_cast<int>(row.tag & 0xffffffffLL), layout, finishLine(layout.plan, row.corners));
    }
  }
}

void ProbeRecorder::push(int step, const Layout& layout, const std::vector<double>& values) {
  ringSteps_[static_cast<size_t>(head_)] = step;
  for (size_t k = 0; k < probes_.size(); ++k) {
    float h = kNaN;
    for (size_t j = 0; j < layout.ids.size() && j < values.size(); ++j)
      if (layout.ids[j] == probes_[k].id) h = static_cast<float>(values[j]);
    ringHeights_[k][static_cast<size_t>(head_)] = h;
  }
  head_ = (head_ + 1) % kProbeWindow;
  if (count_ < kProbeWindow) ++count_;
}

std::vector<int> ProbeRecorder::steps() const {
  std::vector<int> out;
  for (int i = 0; i < count_; ++i) out.push_back(ringSteps_[static_cast<size_t>((head_ - count_ + i + kProbeWindow) % kProbeWindow)]);
  return out;
}

std::vector<float> ProbeRecorder::heights(size_t k) const {
  std::vector<float> out;
  if (k >= ringHeights_.size()) return out;
  for (int i = 0; i < count_; ++i) out.push_back(ringHeights_[k][static_cast<size_t>((head_ - count_ + i + kProbeWindow) % kProbeWindow)]);
  return out;
}

float ProbeRecorder::latest(size_t k) const {
  if (k >= ringHeights_.size() || count_ == 0) return kNaN;
  return ringHeights_[k][static_cast<size_t>((head_ - 1 + kProbeWindow) % kProbeWindow)];
}

}  // namespace sumyeon
