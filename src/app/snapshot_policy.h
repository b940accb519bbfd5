// The snapshot that survives a lost GL context (issues 4 and 11), App's policy for it: when
// the GPU water's state is read back (periodically, a band a frame behind fences; at once
// after a step or a dent asked for by the page), where the rows go, and what it costs. The CPU
// water needs none (its field lives in memory a lost context cannot take); where a CPU copy
// follows the GPU's steps (MirroredWater) a snapshot is a copy of that copy.
#pragma once

#include <chrono>

#include "core/mirrored_water.h"
#include "core/scene.h"

namespace sumyeon {

class GpuWater;

class SnapshotPolicy {
 public:
  using Clock = std::chrono::steady_clock;

  // The water it keeps: the scene and, when it runs on the GPU, its GpuWater (null on the
  // CPU) and the MirroredWater around it (null without a CPU copy). Again for every scene.
  void bind(Scene& scene, GpuWater* gpu, MirroredWater* mirror);
  // A water just made or reset is at rest: its snapshot needs no readback.
  void rest();
  // The state now, complete (a band read under way is dropped: this one is newer).
  void take();
  // After a frame's `steps`: a snapshot when one is due (a chunked one started on the GPU, a
  // copy of the mirror at once), and the mirror's time this frame counted.
  void afterFrame(int steps);
  // A snapshot in progress: its next band, at the frame's start (before the frame's passes).
  void readBand();
  // The mirror's time since the last count, ms (into the snapshot's cost).
  double countMirror();
  // The context came back: a band read under way went with it.
  void cancel() { snapshotting_ = false; }
  // The water left the GPU: no snapshot step holds for the CPU water.
  void forgetStep() { step_ = -1; }

  // The last complete snapshot (rows of two times while a band read fills it in place at grids
  // above kSeparateSnapshotGrid: restorable() is false then).
  FieldState& state() { return snapshot_; }
  const FieldState& state() const { return snapshot_; }
  bool restorable(int grid) const { return valid_ && snapshot_.n == grid; }
  // NOTE: for tests: the chunked snapshot's band, in cells (rounded to whole rows; 0: the default).
  void setBand(int cells) { band_ = cells; }

  // The periodic snapshot's interval, seconds (of wall or simulated time, whichever first).
  double interval() const;
  // What it costs: the bytes of the snapshot and its band copy (not the mirror's), the ms
  // spent (passes, reads, copies, the mirror's steps), the most one frame spent, since made.
  double bytes() const;
  double spentMs() const { return spentMs_; }
  double worstMs() const { return worstMs_; }
  double seconds() const { return std::chrono::duration<double>(Clock::now() - madeAt_).count(); }
  int count() const { return count_; }  // snapshots completed
  int step() const { return step_; }    // the step the last complete one holds (-1: none)

 private:
  bool staysFresh() const;  // a lost context must find a state under a second old
  void pump();              // the chunked snapshot's next band (GpuWater::pumpSnapshot)
  void start();             // a chunked snapshot: the packing pass and its first band
  const Params& params() const { return scene_->params(); }

  Scene* scene_ = nullptr;
  GpuWater* gpu_ = nullptr;
  MirroredWater* mirror_ = nullptr;
  FieldState snapshot_;
  FieldState pending_;  // the chunked snapshot's rows, while it goes on (grids up to 2048)
  bool valid_ = true, snapshotting_ = false;
  int pendingStep_ = -1;
  Clock::time_point pendingTime_;
  double spentMs_ = 0, worstMs_ = 0;
  int band_ = 0, aborts_ = 0, count_ = 0;
  int step_ = -1;
  Clock::time_point time_;  // when the last complete one was taken (the periodic clock)
  Clock::time_point madeAt_ = Clock::now();
};

}  // namespace sumyeon
