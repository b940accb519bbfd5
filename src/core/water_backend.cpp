// The CPU reference backend (see water_backend.h).
#include "core/water_backend.h"

#include <algorithm>

namespace sumyeon {

void CpuWater::reset(int n, float size) {
  field_ = HeightField(n, size);
  fix_.assign(static_cast<size_t>(n) * n, 0.0f);
  scratch_.clear();
}

void CpuWater::capture(const std::vector<CaptureDisk>& disks) { applyCaptures(field_, fix_, disks); }

void CpuWater::imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options) {
  applyImprints(field_, fix_, imprints, scratch_, options);
}

FieldState CpuWater::readState() {
  return FieldState{field_.n(), field_.current(), field_.previous(), fix_};
}

void CpuWater::writeState(const FieldState& s) {
  if (s.n != field_.n()) reset(s.n, field_.size());
  field_.current() = s.current;
  field_.previous() = s.previous;
  fix_ = s.fixHeight;
}

}  // namespace sumyeon
