// A water on one backend (the GPU) followed, call for call, by a copy on the CPU: the state a
// lost GL context restores from, without reading the GPU back (issue 11, item 3).
//
// Every call that changes the fields (reset, capture, imprint, displace, convolve,
// writeState) goes to both; every read (heights, corners, the floaters' samples, readState)
// goes to the primary, so what is drawn and what the bodies feel stay the primary's. The copy
// runs the CPU reference on the same inputs, so it stays within the two backends' float32
// rounding of the primary (the GPU equivalence tests' 1e-5 of the peak).
//
// Why: on a software rasteriser every read-back waits for the frames in flight (30 to 60 ms
// on SwiftShader at grid 256, twice a second), while the CPU step of a small grid costs a
// few ms a second (grid 256 at 60 steps a second: 3.9 Mcells/s, about 1 Gcells/s in WASM).
// Where it is used: app/backend_choice.h (mirrorSnapshot).
#pragma once

#include <memory>

#include "core/water_backend.h"

namespace sumyeon {

class MirroredWater final : public WaterBackend {
 public:
  MirroredWater(std::unique_ptr<WaterBackend> primary, int n, float size);

  const char* name() const override { return primary_->name(); }
  void reset(int n, float size) override;
  void capture(const std::vector<CaptureDisk>& disks) override;
  void imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options = {}) override;
  void displace(const std::vector<Displacement>& list, float sign, float softness) override;
  void convolve(const StepOptions& options) override;
  bool supportsLab() const override { return primary_->supportsLab(); }
  void readHeights(std::vector<float>& out) override { primary_->readHeights(out); }
  void readCorners(const std::vector<GridCell>& cells, std::vector<float>& out) override {
    primary_->readCorners(cells, out);
  }
  void recordCorners(const std::vector<GridCell>& cells, long long tag) override { primary_->recordCorners(cells, tag); }
  void takeCorners(std::vector<CornerRow>& out, bool wait) override { primary_->takeCorners(out, wait); }
  float peakAbs() override { return primary_->peakAbs(); }
  void requestSamples(const std::vector<glm::vec2>& points) override { primary_->requestSamples(points); }
  bool takeSamples(std::vector<float>& out, bool wait) override { return primary_->takeSamples(out, wait); }
  bool samplesInFlight() const override { return primary_->samplesInFlight(); }
  const float* currentData() const override { return primary_->currentData(); }
  FieldState readState() override { return primary_->readState(); }
  // The intensity's sums are the primary's (the copy keeps none).
  void clearSquares() override { primary_->clearSquares(); }
  void addSquares() override { primary_->addSquares(); }
  void readSquares(std::vector<double>& out) override { primary_->readSquares(out); }
  int squareSteps() const override { return primary_->squareSteps(); }
  // The primary's answer; the copy takes the state only where the primary did.
  std::string writeState(const FieldState& state) override;

  WaterBackend& primary() { return *primary_; }
  // The copy's whole state into `into` (resized to fit): no GPU work, no wait.
  void copyMirror(FieldState& into) const;
  const CpuWater& mirror() const { return mirror_; }
  // Wall time spent on the copy's passes since the last call (or since it was made), ms.
  double takeMirrorMs() {
    double ms = mirrorMs_;
    mirrorMs_ = 0.0;
    return ms;
  }

 private:
  template <class F> void onMirror(F&& pass);

  std::unique_ptr<WaterBackend> primary_;
  CpuWater mirror_;
  double mirrorMs_ = 0.0;
};

}  // namespace sumyeon
