// App's snapshot policy (see snapshot_policy.h): the intervals, the chunked read's bands and
// their patience, the mirror's copies, and the snapshot's cost.
#include "app/snapshot_policy.h"

#include <algorithm>
#include <utility>

#ifdef SUMYEON_HAVE_GPU
#include "gpu/gpu_water.h"
#endif

namespace sumyeon {
namespace {

using Clock = SnapshotPolicy::Clock;

// NOTE: issue 4 asks for a state at most one second old after a lost context: a snapshot
// every half second of wall time or of simulated time, whichever passes first (a slow page's
// clock catches up several steps a frame), so its cost stays a few readbacks a second.
// Issue 11: at large grids the interval grows with the cells (0.5 s per 2^20 cells: 8 s at
// grid 4096), and the state is read asynchronously a band of kSnapshotBandCells a frame, so the
// snapshot costs a few ms a second at any grid; the price is a state up to that old after a loss.
constexpr double kSnapshotSeconds = 0.5;
constexpr double kSnapshotCells = 1 << 20;
constexpr int kSnapshotBandCells = 1 << 20;
// Grids up to this keep the chunked snapshot's rows apart from the last complete one; above,
// the rows go into it in place (24 B a cell would not fit the 400 MiB budget at 4096) and a
// loss during those frames restarts the water at rest.
constexpr int kSeparateSnapshotGrid = 2048;
// NOTE: every periodic snapshot is read behind fences at a frame's start, never at once in
// the middle of a frame: a read waits for all the GPU work queued before it, which on a
// software rasteriser is a whole frame (30-60 ms on SwiftShader at grid 256, read twice a
// second: a frame in six lost). Where the interval is kSnapshotSeconds (grids up to 1024) a
// band waits for an idle GPU at most this long, of wall or simulated time (whichever passes
// first), and the next one is asked for a frame early (the last frame's steps ahead), so a
// lost context still finds a state at most 0.5 s and about two frames' steps old (0.77 s at
// 8 steps a frame, a slow machine's catch-up): issue 4's one second.
constexpr double kSnapshotPatienceSeconds = 0.1;

double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

void SnapshotPolicy::bind(Scene& scene, GpuWater* gpu, MirroredWater* mirror) {
  scene_ = &scene;
  gpu_ = gpu;
  mirror_ = mirror;
}

void SnapshotPolicy::rest() {
  snapshotting_ = false;
  if (!gpu_) return;
  size_t cells = static_cast<size_t>(params().grid()) * params().grid();
  snapshot_.n = params().grid();
  snapshot_.current.assign(cells, 0.0f);
  snapshot_.previous.assign(cells, 0.0f);
  snapshot_.fixHeight.assign(cells, 0.0f);
  valid_ = true;
  step_ = scene_->steps();
  time_ = Clock::now();
}

void SnapshotPolicy::take() {
  // The CPU backend's field lives in memory a lost context cannot take.
  if (!gpu_) return;
#ifdef SUMYEON_HAVE_GPU
  auto t0 = Clock::now();
  snapshotting_ = false;  // a band read under way is dropped: this one is complete and newer
  if (mirror_) mirror_->copyMirror(snapshot_);
  else gpu_->readStateInto(snapshot_);
  valid_ = true;
  spentMs_ += ms(t0, Clock::now());
  ++count_;
#endif
  scene_->checkRunaway(snapshot_.current);  // the GPU water's guard, from the snapshot it reads anyway
  step_ = scene_->steps();
  time_ = Clock::now();
}

void SnapshotPolicy::afterFrame(int steps) {
  double sinceSnapshot = std::chrono::duration<double>(Clock::now() - time_).count();
  // NOTE: wall time or simulated time, whichever passes half a second first: a slow page's
  // fixed-step clock catches up several steps a frame, so simulated time can run ahead.
  double simSince = (scene_->steps() - step_) * params().dt();
  double every = interval();
  // Where a lost context must find a fresh state (see kSnapshotPatienceSeconds): a frame early.
  if (staysFresh()) simSince += steps * params().dt();
  bool due = scene_->steps() != step_ && (sinceSnapshot >= every || simSince >= every);
  auto s0 = Clock::now();
  if (mirror_) {
    double frameMs = countMirror();  // the copy's steps this frame
    if (due) {
      take();  // a copy of the CPU copy: no GPU work, no wait
      frameMs += ms(s0, Clock::now());
    }
    worstMs_ = std::max(worstMs_, frameMs);
    return;
  }
  // A snapshot in progress reads its next band at the start of the frame (readBand).
  if (!snapshotting_ && gpu_ && due) start();
}

void SnapshotPolicy::start() {
#ifdef SUMYEON_HAVE_GPU
  auto s0 = Clock::now();
  bool separate = params().grid() <= kSeparateSnapshotGrid;
  if (!separate) { pending_ = FieldState(); valid_ = false; }
  gpu_->startSnapshot(separate ? pending_ : snapshot_);
  snapshotting_ = true;
  pendingStep_ = scene_->steps();
  pendingTime_ = Clock::now();
  pump();
  spentMs_ += ms(s0, Clock::now());
  worstMs_ = std::max(worstMs_, ms(s0, Clock::now()));
#endif
}

double SnapshotPolicy::countMirror() {
  if (!mirror_) return 0.0;
  double spent = mirror_->takeMirrorMs();
  spentMs_ += spent;
  return spent;
}

void SnapshotPolicy::readBand() {
  if (!snapshotting_) return;
  auto s0 = Clock::now();
  pump();
  spentMs_ += ms(s0, Clock::now());
  worstMs_ = std::max(worstMs_, ms(s0, Clock::now()));
}

bool SnapshotPolicy::staysFresh() const {
  // Issue 4's bound holds where the interval is not stretched for a large grid.
  return interval() <= kSnapshotSeconds;
}

double SnapshotPolicy::interval() const {
  double cells = static_cast<double>(params().grid()) * params().grid();
  return kSnapshotSeconds * std::max(1.0, cells / kSnapshotCells);
}

void SnapshotPolicy::pump() {
#ifdef SUMYEON_HAVE_GPU
  if (!gpu_ || !snapshotting_) return;
  bool separate = params().grid() <= kSeparateSnapshotGrid;
  FieldState& into = separate ? pending_ : snapshot_;
  int band = band_ > 0 ? band_ : kSnapshotBandCells;
  int rows = std::max(1, band / std::max(params().grid(), 1));
  bool now = false;
  if (staysFresh()) {
    double wall = std::chrono::duration<double>(Clock::now() - pendingTime_).count();
    double simulated = (scene_->steps() - pendingStep_) * params().dt();
    now = std::max(wall, simulated) >= kSnapshotPatienceSeconds;
  }
  int r = gpu_->pumpSnapshot(into, rows, now);
  if (r == 0) return;
  snapshotting_ = false;
  if (r < 0) {
    // An imprint wrote over the packed copy: again next frame. NOTE: a body that stays in
    // contact would keep it from ever finishing: the third failure in a row reads it now.
    if (++aborts_ >= 3) { aborts_ = 0; take(); return; }
    time_ = Clock::time_point{};
    return;
  }
  aborts_ = 0;
  if (separate) std::swap(snapshot_, pending_);
  valid_ = true;
  scene_->checkRunaway(snapshot_.current);  // the GPU water's guard, from the snapshot it reads anyway
  step_ = pendingStep_;
  time_ = pendingTime_;
  ++count_;
#endif
}

double SnapshotPolicy::bytes() const {
  auto of = [](const FieldState& s) {
    return 4.0 * static_cast<double>(s.current.capacity() + s.previous.capacity() + s.fixHeight.capacity());
  };
  return of(snapshot_) + of(pending_);
}

}  // namespace sumyeon
