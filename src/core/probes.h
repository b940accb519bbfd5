// Probes (issue 22 item 4): points on the water whose height is recorded at every step, the
// wave meter's data. Each probe is sampled by the line read's own bilinear mix (line_read.h:
// planLine of a one-sample segment, the backend's corners, finishLine), so a probe reads what
// the cross-section reads at that point. The recording keeps the last kProbeWindow steps.
//
// The backend records the corners (WaterBackend::recordCorners): the CPU at once, every step;
// the GPU gathers them every step into a ring target, read back behind a fence once a frame
// (no stall), so its samples arrive a frame or two late but are every step's too.
#pragma once

#include <string>
#include <vector>

#include "core/line_read.h"

namespace sumyeon {

class WaterBackend;

constexpr int kMaxProbes = 8;        // probes at once
constexpr int kProbeWindow = 4096;   // steps kept (at dt 1/60 s: 68 s of simulated time)

struct ProbePoint {
  int id = -1;
  double x = 0, z = 0;  // metres on the water
};

class ProbeRecorder {
 public:
  // Places a probe at (x, z) (checked by the action table's row first); its id, or -1 with
  // `error` ("at most 8 probes at once; remove one first").
  int add(double x, double z, std::string& error);
  bool remove(int id);
  void clear();
  const std::vector<ProbePoint>& probes() const { return probes_; }
  // The water's grid changed (or the recording restarts): the cells planned again, the
  // recording emptied. Probes stay (they are in metres).
  void replan(int n, float size);
  void forget();  // the recording emptied (a reset: time starts again at 0)
  // After step `step`: asks `water` for the probes' corners, then takes what is ready.
  void record(WaterBackend& water, int step);
  // Takes the recorded rows that are ready (wait: all of them, blocking on the GPU).
  void collect(WaterBackend& water, bool wait);

  // The recording, oldest first: steps() the step numbers, heights(k) probe k's heights
  // (probes() order; NaN before the probe was placed or off the water).
  std::vector<int> steps() const;
  std::vector<float> heights(size_t k) const;
  // Probe k's latest recorded height (NaN: none yet).
  float latest(size_t k) const;
  int size() const { return count_; }

 private:
  // The probes' ids and cells under one layout (the probes as they were when a row was asked
  // for): the GPU's rows come a frame or two late, perhaps after the probes changed.
  struct Layout {
    int number = 0;
    std::vector<int> ids;
    LinePlan plan;
  };
  void push(int step, const Layout& layout, const std::vector<double>& values);
  std::vector<ProbePoint> probes_;
  std::vector<Layout> layouts_;  // the newest last; a few kept, none from before forget()
  LinePlan plan_;
  int n_ = 0;
  float size_ = 0.0f;
  int nextId_ = 0;
  // The ring: step numbers and one ring of heights per probe, kProbeWindow long.
  std::vector<int> ringSteps_ = std::vector<int>(kProbeWindow, 0);
  std::vector<std::vector<float>> ringHeights_;
  int head_ = 0, count_ = 0;
  int layout_ = 0;  // the newest layout's number
};

}  // namespace sumyeon
