// A fixed-step clock: the display's frame times go in, a whole number of simulation steps
// comes out, so one simulated second is the same at 30, 60 or 144 fps.
#pragma once

namespace sumyeon {

class FixedClock {
 public:
  FixedClock(double dt, int maxStepsPerFrame) : dt_(dt), maxSteps_(maxStepsPerFrame) {}

  // Returns how many fixed steps this frame owes. A frame that owes more than the cap drops
  // the backlog (the simulation slows down rather than spiralling).
  int advance(double frameSeconds) {
    if (!(frameSeconds > 0.0)) return 0;  // also rejects NaN
    acc_ += frameSeconds;
    int steps = 0;
    // NOTE: the tolerance lets 144 frames of 1/144 s count as exactly 60 steps of 1/60 s.
    while (acc_ >= dt_ * (1.0 - 1e-6) && steps < maxSteps_) {
      acc_ -= dt_;
      ++steps;
    }
    if (acc_ >= dt_) acc_ = 0.0;
    if (acc_ < 0.0) acc_ = 0.0;
    return steps;
  }

  void reset() { acc_ = 0.0; }
  double dt() const { return dt_; }

 private:
  double dt_;
  int maxSteps_;
  double acc_ = 0.0;
};

}  // namespace sumyeon
