// The mirrored water (see mirrored_water.h).
#include "core/mirrored_water.h"

#include <chrono>
#include <utility>

namespace sumyeon {

MirroredWater::MirroredWater(std::unique_ptr<WaterBackend> primary, int n, float size)
    : primary_(std::move(primary)), mirror_(n, size) {}

template <class F> void MirroredWater::onMirror(F&& pass) {
  auto t0 = std::chrono::steady_clock::now();
  pass();
  mirrorMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void MirroredWater::reset(int n, float size) {
  primary_->reset(n, size);
  onMirror([&] { mirror_.reset(n, size); });
}

void MirroredWater::capture(const std::vector<CaptureDisk>& disks) {
  primary_->capture(disks);
  onMirror([&] { mirror_.capture(disks); });
}

void MirroredWater::displace(const std::vector<Displacement>& list, float sign, float softness) {
  primary_->displace(list, sign, softness);
  onMirror([&] { mirror_.displace(list, sign, softness); });
}

void MirroredWater::imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options) {
  primary_->imprint(imprints, options);
  onMirror([&] { mirror_.imprint(imprints, options); });
}

void MirroredWater::convolve(const StepOptions& options) {
  primary_->convolve(options);
  onMirror([&] { mirror_.convolve(options); });
}

std::string MirroredWater::writeState(const FieldState& state) {
  std::string e = primary_->writeState(state);
  if (e.empty()) onMirror([&] { mirror_.writeState(state); });
  return e;
}

void MirroredWater::copyMirror(FieldState& into) const {
  const HeightField& f = mirror_.field();
  into.n = f.n();
  into.current.assign(f.current().begin(), f.current().end());
  into.previous.assign(f.previous().begin(), f.previous().end());
  into.fixHeight.assign(mirror_.fixHeight().begin(), mirror_.fixHeight().end());
}

}  // namespace sumyeon
