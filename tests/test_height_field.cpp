// Equations (1)-(2): damping, stability, symmetry, wave speed and the two borders
// (src/core/README.md, The method and its formulas).
#include <gtest/gtest.h>

#include <atomic>

#include "core/fixed_clock.h"
#include "core/fnv_hash.h"
#include "core/row_pool.h"
#include "core/step_isa.h"
#include "test_util.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

StepOptions options(Kernel k, float dp, Boundary b, int sponge = 16) { return {k, dp, b, sponge}; }

TEST(HeightField, DpZeroEmptiesTheFieldInOneStep) {
  for (Kernel k : {Kernel::Four, Kernel::Eight}) {
    HeightField f(64, 10.0f);
    cosineDent(f, 30, 33, 0.5f, 6.0f);
    f.current()[5] = 0.25f;  // and a level that differs from h[t-1]
    ASSERT_GT(maxAbs(f.current()), 0.4f);
    f.step(options(k, 0.0f, Boundary::Reflect));
    EXPECT_EQ(maxAbs(f.current()), 0.0f);
  }
}

TEST(HeightField, DampedDisturbanceDecaysBelowAMillionthOfItsPeak) {
  for (Kernel k : {Kernel::Four, Kernel::Eight})
    for (Boundary b : {Boundary::Reflect, Boundary::Absorb}) {
      HeightField f(64, 10.0f);
      cosineDent(f, 20, 40, 1.0f, 5.0f);
      float peak = maxAbs(f.current());
      int steps = 0;
      while (maxAbs(f.current()) >= 1e-6f * peak && steps < 5000) {
        f.step(options(k, 0.95f, b));
        ++steps;
      }
      // Every mode of (2) has |lambda| = sqrt(Dp) per step (lambda^2 - Dp S lambda + Dp = 0),
      // so 1e-6 takes at most ln(1e-6) / ln(sqrt(0.95)) = 539 steps; spreading helps.
      EXPECT_LT(maxAbs(f.current()), 1e-6f * peak);
      EXPECT_LE(steps, 540) << "kernel " << static_cast<int>(k) << " border " << static_cast<int>(b);
      std::printf("Dp 0.95 kernel %d border %d: below 1e-6 of peak after %d steps\n",
                  k == Kernel::Four ? 4 : 8, static_cast<int>(b), steps);
    }
}

TEST(HeightField, UndampedEightNeighbourEnergyStaysBoundedFor100kSteps) {
  HeightField f(48, 10.0f);
  cosineDent(f, 20, 25, 1.0f, 5.0f);
  // Start off rest too: h[t-1] differs from h[t] so every mode moves. NOTE: the uniform mode
  // (S = 2, a double root) drifts linearly if its two levels differ, so both are zero-mean.
  for (size_t i = 0; i < f.previous().size(); ++i) f.previous()[i] *= 0.9f;
  for (auto* level : {&f.current(), &f.previous()}) {
    double mean = 0.0;
    for (float v : *level) mean += v;
    mean /= static_cast<double>(level->size());
    for (float& v : *level) v -= static_cast<float>(mean);
  }
  const double e0 = f.energy(Kernel::Eight);
  ASSERT_GT(e0, 0.0);
  double lo = e0, hi = e0;
  for (int s = 0; s < 100000; ++s) {
    f.step(options(Kernel::Eight, 1.0f, Boundary::Reflect));
    if (s % 100 == 0) {
      double e = f.energy(Kernel::Eight);
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  std::printf("energy over 100000 steps: [%.6f, %.6f] x E0\n", lo / e0, hi / e0);
  EXPECT_GT(lo, 0.999 * e0);
  EXPECT_LT(hi, 1.001 * e0);
  EXPECT_LT(maxAbs(f.current()), 10.0f);
}

// The field under one of the square's 8 symmetries (odd n: the centre is a vertex).
float symmetric(const std::vector<float>& h, int n, int x, int y, int s) {
  int a = (s & 1) ? n - 1 - x : x, b = (s & 2) ? n - 1 - y : y;
  if (s & 4) std::swap(a, b);
  return h[static_cast<size_t>(b) * n + a];
}

TEST(HeightField, CentralDropKeepsTheSquaresEightSymmetries) {
  for (Kernel k : {Kernel::Four, Kernel::Eight})
    for (Boundary b : {Boundary::Reflect, Boundary::Absorb}) {
      const int n = 65;
      HeightField f(n, 10.0f);
      cosineDent(f, 32, 32, 1.0f, 7.0f);
      for (int s = 0; s < 150; ++s) f.step(options(k, 0.999f, b));  // the ring hits the border
      const std::vector<float>& h = f.current();
      float peak = maxAbs(h), worst = 0.0f;
      for (int s = 1; s < 8; ++s)
        for (int y = 0; y < n; ++y)
          for (int x = 0; x < n; ++x)
            worst = std::max(worst, std::fabs(h[static_cast<size_t>(y) * n + x] - symmetric(h, n, x, y, s)));
      ASSERT_GT(peak, 1e-3f);
      EXPECT_LE(worst, 1e-5f * peak) << "largest asymmetry " << worst << " of peak " << peak;
    }
}

// Radius (cells) of the ring's outermost crest: the last local maximum of the radially
// averaged |h| above a tenth of its largest value.
double ringRadius(const HeightField& f, int cx, int cy) {
  int n = f.n();
  std::vector<double> sum(n, 0.0), count(n, 0.0);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      int r = static_cast<int>(std::lround(std::hypot(x - cx, y - cy)));
      if (r >= n) continue;
      sum[r] += std::fabs(f.current()[static_cast<size_t>(y) * n + x]);
      count[r] += 1;
    }
  double top = 0;
  for (int r = 0; r < n; ++r) if (count[r] > 0) { sum[r] /= count[r]; top = std::max(top, sum[r]); }
  for (int r = n - 2; r > 0; --r)
    if (sum[r] > 0.1 * top && sum[r] >= sum[r - 1] && sum[r] >= sum[r + 1]) return r;
  return 0;
}

TEST(HeightField, RingFrontTravelsAtTheLongWaveSpeed) {
  struct Case { Kernel k; double c; };
  for (Case c : {Case{Kernel::Four, std::sqrt(0.5)}, Case{Kernel::Eight, std::sqrt(3.0) / 2.0}}) {
    const int n = 201, steps = 60;
    HeightField f(n, 20.0f);
    cosineDent(f, 100, 100, 1.0f, 4.0f);
    for (int s = 0; s < steps; ++s) f.step(options(c.k, 1.0f, Boundary::Reflect));
    double r = ringRadius(f, 100, 100);
    std::printf("kernel %d: ring at %.1f cells after %d steps, c*n = %.1f\n",
                c.k == Kernel::Four ? 4 : 8, r, steps, c.c * steps);
    EXPECT_NEAR(r, c.c * steps, 2.0);
  }
}

// Energy-like measure over the interior (outside the sponge band): sum of h^2 + h'^2.
double interiorMeasure(const std::vector<float>& h, const std::vector<float>& hp, int n, int margin,
                       int offset = 0, int stride = 0) {
  if (stride == 0) stride = n;
  double e = 0.0;
  for (int y = margin; y < n - margin; ++y)
    for (int x = margin; x < n - margin; ++x) {
      size_t i = static_cast<size_t>(y + offset) * stride + (x + offset);
      e += static_cast<double>(h[i]) * h[i] + static_cast<double>(hp[i]) * hp[i];
    }
  return e;
}

// The part of the small domain's field that differs from a domain 3x as large (where no
// wave has reached the edge yet): the reflection from the small domain's border.
double reflectedFraction(Boundary border, Kernel kernel) {
  const int n = 121, big = 3 * n, off = n, sponge = 16;  // the default band
  HeightField small(n, 12.0f), large(big, 36.0f);
  cosineDent(small, 60, 60, 1.0f, 4.0f);
  cosineDent(large, 60 + off, 60 + off, 1.0f, 4.0f);
  StepOptions so = options(kernel, 1.0f, border, sponge);
  StepOptions lo = options(kernel, 1.0f, Boundary::Reflect);
  // At step 40 the ring is wholly inside and outgoing: its measure is the reference.
  for (int s = 0; s < 40; ++s) { small.step(so); large.step(lo); }
  // The reflecting border has no band: all of its domain is interior.
  int margin = border == Boundary::Absorb ? sponge : 0;
  double ring = interiorMeasure(small.current(), small.previous(), n, margin);
  // By step 150 the ring has crossed the border and any echo is back inside.
  for (int s = 40; s < 150; ++s) { small.step(so); large.step(lo); }
  std::vector<float> dh(n * n), dp(n * n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      size_t i = static_cast<size_t>(y) * n + x, j = static_cast<size_t>(y + off) * big + (x + off);
      dh[i] = small.current()[i] - large.current()[j];
      dp[i] = small.previous()[i] - large.previous()[j];
    }
  return interiorMeasure(dh, dp, n, margin) / ring;
}

TEST(HeightField, AbsorbingBorderReflectsUnderFivePercentReflectingKeepsIt) {
  for (Kernel k : {Kernel::Four, Kernel::Eight}) {
    double absorbed = reflectedFraction(Boundary::Absorb, k);
    double reflected = reflectedFraction(Boundary::Reflect, k);
    std::printf("kernel %d: reflected energy fraction absorb %.4f, reflect %.4f\n",
                k == Kernel::Four ? 4 : 8, absorbed, reflected);
    EXPECT_LT(absorbed, 0.05);
    EXPECT_GT(reflected, 0.8);
  }
  // And the reflecting border loses nothing: with Dp = 1 the conserved energy stays.
  HeightField f(64, 10.0f);
  cosineDent(f, 20, 40, 1.0f, 5.0f);
  double e0 = f.energy(Kernel::Eight);
  for (int s = 0; s < 2000; ++s) f.step(options(Kernel::Eight, 1.0f, Boundary::Reflect));
  EXPECT_NEAR(f.energy(Kernel::Eight) / e0, 1.0, 1e-3);
}

TEST(FixedClock, ThirtySixtyAnd144FpsGiveIdenticalFieldsAfterOneSecond) {
  std::vector<std::string> hashes;
  for (int fps : {30, 60, 144}) {
    Params p = ParamsBuilder().set(ParamId::Grid, 96).build();
    Scene scene(p);
    scene.addDent(2.0f, -1.0f, 0.3f, 1.5f);
    scene.fire();
    int steps = 0;
    for (int frame = 0; frame < fps; ++frame) steps += scene.advanceFrame(1.0 / fps);
    EXPECT_EQ(steps, 60) << fps << " fps";
    std::vector<float> h;
    scene.heights(h);
    ASSERT_GT(maxAbs(h), 0.0f);
    hashes.push_back(hex16(fnv1a64(h.data(), h.size() * 4)));
    ASSERT_FALSE(scene.bodies().empty());
  }
  EXPECT_EQ(hashes[0], hashes[1]);
  EXPECT_EQ(hashes[1], hashes[2]);
}

TEST(FixedClock, CapsStepsPerFrameAndDropsTheBacklog) {
  FixedClock clock(1.0 / 60.0, 8);
  EXPECT_EQ(clock.advance(1.0), 8);       // a one-second hitch: 8 steps, not 60
  EXPECT_EQ(clock.advance(1.0 / 60.0), 1);
  EXPECT_EQ(clock.advance(0.0), 0);
  EXPECT_EQ(clock.advance(std::nan("")), 0);
  EXPECT_EQ(clock.advance(-1.0), 0);
}

}  // namespace

TEST(HeightField, RowBandsOnSeveralThreadsGiveTheSameBits) {
  // Issue 11: the native step runs row bands on every core; each row depends only on h[t]
  // and h[t-1], so any number of bands must give one thread's field bit for bit.
  for (int n : {1024, 1031})
    for (Kernel k : {Kernel::Four, Kernel::Eight, Kernel::Custom})
      for (Boundary b : {Boundary::Absorb, Boundary::Reflect}) {
        HeightField one(n, 20.0f);
        cosineDent(one, n / 3, n / 2, 0.5f, 6.0f);
        cosineDent(one, 2, n - 3, 0.3f, 5.0f);  // at the border rows too
        HeightField many = one, odd = one;
        StepOptions o = options(k, 0.99f, b);
        if (k == Kernel::Custom) o.weights = {0.2f, 0.3f, 0.2f, 0.3f, 0.0f, 0.3f, 0.2f, 0.3f, 0.2f};
        for (int s = 0; s < 12; ++s) {
          o.threads = 1;
          one.step(o);
          o.threads = 4;
          many.step(o);
          o.threads = 3;
          odd.step(o);
        }
        ASSERT_GT(maxAbs(one.current()), 1e-3f);
        EXPECT_EQ(one.current(), many.current()) << "n " << n;
        EXPECT_EQ(one.current(), odd.current()) << "n " << n;
        EXPECT_EQ(one.previous(), many.previous());
      }
}

TEST(HeightField, EveryVectorWidthGivesTheSameBits) {
  // Issue 11: the native step is compiled for SSE2, AVX2 and AVX-512 and runs the widest the
  // CPU has. Lanes do the same operations in the same order (no FMA), so every width must give
  // the base build's field bit for bit, at sizes whose rows end in every kind of remainder.
  std::vector<StepIsa> widths;
  const StepIsa chosen = stepIsa();
  for (StepIsa isa : {StepIsa::Avx2, StepIsa::Avx512}) {
    if (stepIsaSupported(isa)) widths.push_back(isa);
    else EXPECT_FALSE(setStepIsa(isa)) << stepIsaName(isa) << ": a width this CPU lacks is refused";
  }
  EXPECT_EQ(stepIsa(), chosen);
  // NOTE: on a CPU with the base width only, nothing below has a width to compare; there the
  // refusals above hold, and Reference.SceneStepsMatchTheReference... meets every width,
  // the base included, against an independent step.
  for (int n : {8, 23, 64, 100, 257, 1031})
    for (Kernel k : {Kernel::Four, Kernel::Eight, Kernel::Custom})
      for (Boundary b : {Boundary::Absorb, Boundary::Reflect}) {
        HeightField start(n, 10.0f);
        unsigned seed = 12345u + static_cast<unsigned>(n);
        for (std::vector<float>* f : {&start.current(), &start.previous()})
          for (float& h : *f) {  // every cell distinct, so a lane mix-up shows
            seed = seed * 1664525u + 1013904223u;
            h = static_cast<float>(seed >> 8) / 16777216.0f - 0.5f;
          }
        StepOptions o = options(k, 0.99f, b, std::min(16, n / 3));
        if (k == Kernel::Custom) o.weights = {0.1f, 0.2f, 0.15f, 0.25f, 0.05f, 0.2f, 0.12f, 0.22f, 0.1f};
        o.threads = n > 1000 ? 2 : 1;
        HeightField base = start;
        ASSERT_TRUE(setStepIsa(StepIsa::Base));
        for (int s = 0; s < 6; ++s) base.step(o);
        for (StepIsa isa : widths) {
          HeightField wide = start;
          ASSERT_TRUE(setStepIsa(isa));
          for (int s = 0; s < 6; ++s) wide.step(o);
          EXPECT_EQ(base.current(), wide.current()) << stepIsaName(isa) << " n " << n;
          EXPECT_EQ(base.previous(), wide.previous()) << stepIsaName(isa) << " n " << n;
        }
        ASSERT_GT(maxAbs(base.current()), 1e-3f);
      }
  setStepIsa(chosen);
}

// Issue 20: equation (2)'s output flush. Without it a dying wave decays into subnormal floats
// that never reach 0 (59k of 65.5k cells near 1e-44 on a 256 grid at Dp 0.95), and the step
// runs many times slower; with it every stored height is 0 or at least 2^-64 in magnitude.
constexpr float kTwoToMinus64 = 5.42101086242752217e-20f;  // 2^-64, written out (not the core's)

// Every value of both time levels is 0 or a normal float of magnitude >= 2^-64.
int tinyCells(const HeightField& f) {
  int bad = 0;
  for (const std::vector<float>* level : {&f.current(), &f.previous()})
    for (float v : *level)
      bad += std::fpclassify(v) == FP_SUBNORMAL || (v != 0.0f && !(std::fabs(v) >= kTwoToMinus64));
  return bad;
}

TEST(HeightField, DyingWavesEndInZerosNeverInSubnormals) {
  static_assert(kTwoToMinus64 == 0x1p-64f, "the test's own 2^-64");
  std::vector<StepIsa> widths = {StepIsa::Base};
  for (StepIsa isa : {StepIsa::Avx2, StepIsa::Avx512})
    if (stepIsaSupported(isa)) widths.push_back(isa);
  const StepIsa chosen = stepIsa();
  struct Filter {
    Kernel kernel;
    FilterWeights w;
    const char* name;
  };
  const Filter filters[] = {{Kernel::Four, presetWeights(Kernel::Four), "4"},
                            {Kernel::Eight, presetWeights(Kernel::Eight), "8"},
                            {Kernel::Iso, isoWeights(0.7), "iso"},
                            {Kernel::Custom, {0.1f, 0.3f, 0.2f, 0.35f, 0.1f, 0.35f, 0.2f, 0.3f, 0.1f}, "custom"}};
  const int n = 128;
  for (const Filter& filter : filters)
    for (Boundary b : {Boundary::Reflect, Boundary::Absorb}) {
      StepOptions o = options(filter.kernel, 0.95f, b);
      o.weights = filter.w;
      HeightField start(n, 10.0f);
      cosineDent(start, 50, 70, 0.5f, 6.0f);
      cosineDent(start, 2, n - 2, 0.3f, 4.0f);  // the border columns and rows too
      std::vector<float> first;
      for (StepIsa isa : widths) {
        ASSERT_TRUE(setStepIsa(isa));
        HeightField f = start;
        int bad = 0, steps = 0;
        // |lambda| = sqrt(0.95) a step for every mode: 0.5 m falls below 2^-64 within
        // ln(0.5 / 2^-64) / ln(1 / sqrt(0.95)) = 1700 steps, spreading and the sponge help.
        for (; steps < 2500; ++steps) {
          f.step(o);
          if (steps % 10 == 0) bad += tinyCells(f);
        }
        std::string where = std::string("kernel ") + filter.name + (b == Boundary::Absorb ? " absorb " : " reflect ") +
                            stepIsaName(isa);
        EXPECT_EQ(bad + tinyCells(f), 0) << where << ": cells below 2^-64 that are not 0";
        // NOTE: kernel 4 keeps a dozen cells at about 2^-63 for ever (seen to 4000 steps): the
        // flush is not linear, and there it gives back what Dp takes (iso at c 0.5 with the
        // sponge too, test_gpu_convolve.cpp). 8, iso 0.7 and this custom filter end at exactly
        // 0, in about 1750 steps.
        float rest = std::max(maxAbs(f.current()), maxAbs(f.previous()));
        if (filter.kernel == Kernel::Four) EXPECT_LT(rest, 4.0f * kTwoToMinus64) << where;
        else EXPECT_EQ(rest, 0.0f) << where << ": the waves have died out to exactly 0";
        // Every width the same bits on the way (the flush is one rule, not per width).
        HeightField g = start;
        for (int k = 0; k < 600; ++k) g.step(o);
        if (first.empty()) first = g.current();
        EXPECT_EQ(g.current(), first) << where;
      }
    }
  setStepIsa(chosen);
}

// A height just below 2^-64 becomes 0 in one step, 2^-64 itself and just above stay. The
// arithmetic of each case is exact, so h[t+1] before the flush is the value put in:
//  - the centre-only filter (C(0,0) = 1, all else 0), h[t-1] = 0, Dp 1: h[t+1] = h[t];
//  - 4 and 8 on a level field, h[t] = h[t-1] = v (reflecting border, so every neighbour is v):
//    temp = 2v (sums of v with small integer multiples and a power-of-two weight, exact for v
//    with few mantissa bits), h[t+1] = 2v - v = v.
TEST(HeightField, TheFlushTakesWhatIsBelowTwoToTheMinus64AndKeepsTheRest) {
  const float below = std::nextafter(kTwoToMinus64, 0.0f), above = std::nextafter(kTwoToMinus64, 1.0f);
  // Every lane of a vector sees a mix: values below, at and above, of both signs, and 0.
  const float mix[] = {below, kTwoToMinus64, above, -below, -kTwoToMinus64, -above, 0.0f, 1.0f};
  for (int n : {8, 21, 64}) {
    StepOptions o = options(Kernel::Custom, 1.0f, Boundary::Reflect);
    o.weights = {0, 0, 0, 0, 1, 0, 0, 0, 0};
    HeightField f(n, 10.0f);
    for (size_t i = 0; i < f.current().size(); ++i) f.current()[i] = mix[(i * 5 + i / n) % 8];
    std::vector<float> start = f.current();
    f.step(o);
    for (size_t i = 0; i < start.size(); ++i) {
      float want = std::fabs(start[i]) < kTwoToMinus64 ? 0.0f : start[i];
      EXPECT_EQ(f.current()[i], want) << "n " << n << " cell " << i << " from " << start[i];
      EXPECT_FALSE(std::signbit(f.current()[i]) && f.current()[i] == 0.0f) << "a flushed -0 is +0";
    }
  }
  // 4 and 8: v = 2^-64 (1 -+ 2^-10) has 11 significant bits, so 2v .. 8v and 2v - v are exact.
  const float lo = kTwoToMinus64 * (1.0f - 1.0f / 1024.0f), hi = kTwoToMinus64 * (1.0f + 1.0f / 1024.0f);
  for (Kernel k : {Kernel::Four, Kernel::Eight})
    for (int n : {8, 21, 64})
      for (float v : {lo, -lo, hi, -hi, kTwoToMinus64}) {
        HeightField f(n, 10.0f);
        std::fill(f.current().begin(), f.current().end(), v);
        std::fill(f.previous().begin(), f.previous().end(), v);
        f.step(options(k, 1.0f, Boundary::Reflect));
        float want = std::fabs(v) < kTwoToMinus64 ? 0.0f : v;
        for (size_t i = 0; i < f.current().size(); ++i)
          ASSERT_EQ(f.current()[i], want) << "kernel " << (k == Kernel::Four ? 4 : 8) << " n " << n << " v " << v
                                          << " cell " << i;
      }
  // The sponge's friction (b < 1 in the band) rounds: b * 2v - (2b - 1) v is v within a few
  // parts in 2^24, far inside the 2^-10 margin, so lo still goes and hi still stays.
  for (Kernel k : {Kernel::Four, Kernel::Eight})
    for (float v : {lo, hi}) {
      const int n = 48;
      HeightField f(n, 10.0f);
      std::fill(f.current().begin(), f.current().end(), v);
      std::fill(f.previous().begin(), f.previous().end(), v);
      f.step(options(k, 1.0f, Boundary::Absorb, 8));
      for (size_t i = 0; i < f.current().size(); ++i) {
        float h = f.current()[i];
        if (v == lo) ASSERT_EQ(h, 0.0f) << "cell " << i;
        else ASSERT_NEAR(h, v, 1e-5 * v) << "cell " << i;
      }
    }
}

TEST(HeightField, VectorWidthNamesAndTheMachinesChoice) {
  StepIsa isa = StepIsa::Base;
  EXPECT_TRUE(stepIsaByName("avx2", isa));
  EXPECT_EQ(isa, StepIsa::Avx2);
  EXPECT_TRUE(stepIsaByName("avx512", isa));
  EXPECT_EQ(isa, StepIsa::Avx512);
  EXPECT_FALSE(stepIsaByName("avx1024", isa));
  EXPECT_TRUE(stepIsaSupported(StepIsa::Base));
  EXPECT_TRUE(stepIsaSupported(bestStepIsa()));
  EXPECT_EQ(stepIsa(), bestStepIsa());  // nothing in this test binary set it before
  // AVX-512 implies AVX2 on every x86 CPU, so the best width is the widest supported one.
  if (stepIsaSupported(StepIsa::Avx512)) {
    EXPECT_EQ(bestStepIsa(), StepIsa::Avx512);
  } else if (stepIsaSupported(StepIsa::Avx2)) {
    EXPECT_EQ(bestStepIsa(), StepIsa::Avx2);
  }
}

TEST(RowPool, EveryRowOnceInEveryJobOfALongRun) {
  // The pool hands out chunks of rows to whichever thread is free; a job must run each row
  // exactly once, also when jobs follow each other faster than a worker wakes.
  for (int rows : {2, 17, 300, 1031})
    for (int threads : {2, 3, 8}) {
      std::vector<std::atomic<int>> visits(static_cast<size_t>(rows));
      int bad = 0;
      for (int job = 0; job < 400; ++job) {
        for (auto& v : visits) v.store(0);
        forRowBands(rows, threads, [&](int first, int last) {
          for (int r = first; r < last; ++r) visits[static_cast<size_t>(r)].fetch_add(1);
        });
        for (auto& v : visits) bad += v.load() != 1;
      }
      EXPECT_EQ(bad, 0) << rows << " rows, " << threads << " threads";
    }
}
