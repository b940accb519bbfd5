// Equations (1) and (2) of the paper, written so the compiler vectorises the interior rows.
#include "core/height_field.h"

#include "core/row_pool.h"
#include "core/step_isa.h"

#include <algorithm>
#include <cmath>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>  // clang's WebAssembly SIMD intrinsics
#endif

namespace sumyeon {
namespace {

// The row kernels below are inlined into one copy per vector width (stepRowsAvx2 and
// stepRowsAvx512 at the end), where the compiler vectorises them for that width.
#if defined(__GNUC__)
#define SUMYEON_ROW_INLINE inline __attribute__((always_inline))
#else
#define SUMYEON_ROW_INLINE inline
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__EMSCRIPTEN__)
#define SUMYEON_X86_WIDTHS 1
#else
#define SUMYEON_X86_WIDTHS 0
#endif
// NOTE: gcc vectorises an AVX-512 function 256 bits wide unless told otherwise; clang has no
// such option in the target attribute (it ignores the whole attribute if given one).
#if defined(__clang__)
#define SUMYEON_AVX512 __attribute__((target("avx512f,avx512vl")))
#else
#define SUMYEON_AVX512 __attribute__((target("avx512f,avx512vl,prefer-vector-width=512")))
#endif

// NOTE: the sums are written in one fixed order everywhere (here, convolveAt, the shader) so
// that every build rounds the same way; -ffp-contract=off keeps them from fusing.
inline float sum8(const float* up, const float* mid, const float* dn, int l, int x, int r) {
  return 0.25f * (((up[l] + up[x]) + up[r]) + (mid[l] + mid[r]) + ((dn[l] + dn[x]) + dn[r]));
}
inline float sum4(const float* up, const float* mid, const float* dn, int l, int x, int r) {
  return 0.5f * ((up[x] + dn[x]) + (mid[l] + mid[r]));
}

// Any 3x3 filter (filter.h): each row's three products added left to right, then the rows
// top to bottom, ((up + mid) + down). With the weights of 8 this is sum8 to the bit (a
// weight of 1/4 scales without rounding, and the centre's 0 adds nothing). convolve.glsl's
// general path adds in this order too.
inline float sumGeneral(const float* up, const float* mid, const float* dn, int l, int x, int r,
                        const float* w) {
  float u = (w[0] * up[l] + w[1] * up[x]) + w[2] * up[r];
  float m = (w[3] * mid[l] + w[4] * mid[x]) + w[5] * mid[r];
  float d = (w[6] * dn[l] + w[7] * dn[x]) + w[8] * dn[r];
  return (u + m) + d;
}

// K is Four, Eight (the presets' fast paths) or Custom (every general filter: iso, custom,
// iwave), whose weights are w.
template <Kernel K>
inline float temp(const float* up, const float* mid, const float* dn, int l, int x, int r,
                  const float* w) {
  if (K == Kernel::Eight) return sum8(up, mid, dn, l, x, r);
  if (K == Kernel::Four) return sum4(up, mid, dn, l, x, r);
  return sumGeneral(up, mid, dn, l, x, r, w);
}

// Equation (2)'s output flush (height_field.h): |h[t+1]| < 2^-64 is stored as exactly +0 (a
// -0 too), so heights never decay into subnormals. NaN stays NaN (the blow-up check sees it).
inline float flush(float v) { return std::fabs(v) < kFlushHeight ? 0.0f : v; }

// Equation (2) with the sponge's friction b (1 outside the band, so there it is exactly
// (temp - h[t-1]) * Dp):  h[t+1] = Dp * (b * temp - (2b - 1) * h[t-1]), flushed.
inline float update(float t, float p, float b, float damping) {
  return flush(damping * (b * t - (2.0f * b - 1.0f) * p));
}

// The wave lab's speed factor (wave_lab.h): with s^2 = speed[x] below 1, equation (1)'s spread
// about the centre is scaled, temp = 2 h + s^2 (temp - 2 h); a cell with s^2 = 1 keeps temp as
// it is (so a lab with no medium there gives the plain step's bits). Lab = false: no lab.
// spreadBy: at one s^2 < 1, as a run of cells that all have it takes it (LabField::rowSpeed2).
inline float spreadBy(float t, float h, float s2) {
  float two = 2.0f * h;
  return two + s2 * (t - two);
}
template <bool Lab>
inline float spread(float t, float h, const float* speed, int x) {
  if (!Lab) return t;
  float s2 = speed[x];
  return s2 == 1.0f ? t : spreadBy(t, h, s2);
}

// One output row; b = rowFriction * colFriction[x]. `band` columns at each side carry
// friction; between them, in a row without friction, b = 1 and equation (2) is used as is:
// the same numbers (b * t = t, 2b - 1 = 1 exactly), fewer operations.
// Columns [from, to) of a row, all with both neighbours (1 <= from, to <= n - 1).
template <Kernel K, bool Lab>
SUMYEON_ROW_INLINE void withFriction(const float* up, const float* mid, const float* dn, const float* prev,
                  float* out, int from, int to, float damping, float rowFriction,
                  const float* colFriction, const float* w, const float* speed) {
  for (int x = from; x < to; ++x)
    out[x] = update(spread<Lab>(temp<K>(up, mid, dn, x - 1, x, x + 1, w), mid[x], speed, x), prev[x],
                    rowFriction * colFriction[x], damping);
}

// Lab: speed holds each cell's s^2 (1: as no lab); Uniform: every cell of [from, to) has
// s^2 = s2 < 1, so it is not loaded per cell (a box, disc, lens or prism's row: no memory
// stream beside the field's, which at grid 512 made the WASM step 1.5x the uniform one).
template <Kernel K, bool Lab, bool Uniform = false>
SUMYEON_ROW_INLINE void plain(const float* up, const float* mid, const float* dn, const float* prev, float* out,
           int from, int to, float damping, const float* w, const float* speed, float s2 = 1.0f) {
  int x = from;
#if defined(__wasm_simd128__)
  if (K != Kernel::Custom) {
  // NOTE: under V8, clang's auto-vectorised form of this loop ran at 850 Mcells/s (grid 512)
  // against 1140 for this hand-written one; same operations, same order, same bits.
  const v128_t dp = wasm_f32x4_splat(damping);
  const v128_t tiny = wasm_f32x4_splat(kFlushHeight);
  const v128_t c = wasm_f32x4_splat(K == Kernel::Eight ? 0.25f : 0.5f);
  auto at = [](const float* p) { return wasm_v128_load(p); };
  for (; x + 4 <= to; x += 4) {
    v128_t t;
    if (K == Kernel::Eight) {
      v128_t u = wasm_f32x4_add(wasm_f32x4_add(at(up + x - 1), at(up + x)), at(up + x + 1));
      v128_t m = wasm_f32x4_add(at(mid + x - 1), at(mid + x + 1));
      v128_t d = wasm_f32x4_add(wasm_f32x4_add(at(dn + x - 1), at(dn + x)), at(dn + x + 1));
      t = wasm_f32x4_mul(c, wasm_f32x4_add(wasm_f32x4_add(u, m), d));
    } else {
      v128_t v = wasm_f32x4_add(at(up + x), at(dn + x));
      v128_t h = wasm_f32x4_add(at(mid + x - 1), at(mid + x + 1));
      t = wasm_f32x4_mul(c, wasm_f32x4_add(v, h));
    }
    if (Lab && Uniform) {  // spreadBy(): 2h + s^2 (temp - 2h), in its order
      v128_t two = wasm_f32x4_mul(wasm_f32x4_splat(2.0f), at(mid + x));
      t = wasm_f32x4_add(two, wasm_f32x4_mul(wasm_f32x4_splat(s2), wasm_f32x4_sub(t, two)));
    } else if (Lab) {  // spread(): 2h + s^2 (temp - 2h) where s^2 != 1, in its order
      v128_t s2x = at(speed + x), two = wasm_f32x4_mul(wasm_f32x4_splat(2.0f), at(mid + x));
      v128_t slowed = wasm_f32x4_add(two, wasm_f32x4_mul(s2x, wasm_f32x4_sub(t, two)));
      t = wasm_v128_bitselect(t, slowed, wasm_f32x4_eq(s2x, wasm_f32x4_splat(1.0f)));
    }
    v128_t next = wasm_f32x4_mul(dp, wasm_f32x4_sub(t, at(prev + x)));
    // flush(): the lanes with |h[t+1]| < 2^-64 cleared to +0.
    v128_t tinyLanes = wasm_f32x4_lt(wasm_f32x4_abs(next), tiny);
    // NOTE: the empty asm keeps clang from turning the and-not into a v128.bitselect, which
    // V8 runs as three instructions for andnot's one: with it the flush cost 18% of the step
    // (grid 512, Dp 1, node), with the and-not 7%.
    __asm__("" : "+r"(tinyLanes));
    wasm_v128_store(out + x, wasm_v128_andnot(next, tinyLanes));
  }
  }
#endif
  if (Lab && Uniform) {
    for (; x < to; ++x)
      out[x] = flush(damping * (spreadBy(temp<K>(up, mid, dn, x - 1, x, x + 1, w), mid[x], s2) - prev[x]));
    return;
  }
  for (; x < to; ++x)
    out[x] = flush(damping * (spread<Lab>(temp<K>(up, mid, dn, x - 1, x, x + 1, w), mid[x], speed, x) - prev[x]));
}

template <Kernel K, bool Lab>
SUMYEON_ROW_INLINE void stepRow(const float* up, const float* mid, const float* dn, const float* prev, float* out,
             int n, float damping, float rowFriction, const float* colFriction, int band,
             const float* w, const float* speed, int slowFrom = 0, int slowTo = 0, float rowSpeed2 = 0.0f) {
  int lo = std::max(band, 1), hi = std::min(n - band, n - 1);
  if (rowFriction != 1.0f) lo = hi = n - 1;  // a row of the band: friction everywhere
  withFriction<K, Lab>(up, mid, dn, prev, out, 1, lo, damping, rowFriction, colFriction, w, speed);
  if (Lab) {  // only the row's slowed columns [slowFrom, slowTo) take the lab's path
    int a = std::clamp(slowFrom, lo, std::max(hi, lo)), b = std::clamp(slowTo, a, std::max(hi, lo));
    plain<K, false>(up, mid, dn, prev, out, lo, a, damping, w, nullptr);
    if (rowSpeed2 > 0.0f)
      plain<K, true, true>(up, mid, dn, prev, out, a, b, damping, w, nullptr, rowSpeed2);
    else
      plain<K, true>(up, mid, dn, prev, out, a, b, damping, w, speed);
    plain<K, false>(up, mid, dn, prev, out, b, hi, damping, w, nullptr);
  } else {
    plain<K, Lab>(up, mid, dn, prev, out, lo, hi, damping, w, speed);
  }
  withFriction<K, Lab>(up, mid, dn, prev, out, std::max(hi, lo), n - 1, damping, rowFriction, colFriction, w, speed);
  // The two border columns clamp their missing neighbour (the reflecting edge).
  int e = n - 1;
  out[0] = update(spread<Lab>(temp<K>(up, mid, dn, 0, 0, 1, w), mid[0], speed, 0), prev[0],
                  rowFriction * colFriction[0], damping);
  out[e] = update(spread<Lab>(temp<K>(up, mid, dn, e - 1, e, e, w), mid[e], speed, e), prev[e],
                  rowFriction * colFriction[e], damping);
}

// lab: the wave lab's speeds (wave_lab.h: s^2 per cell, each row's slowed columns), or
// nullptr for the plain step. A row with no slowed cell takes the plain step.
template <Kernel K, bool Lab = false>
SUMYEON_ROW_INLINE void stepRows(const float* cur, const float* prev, float* next, int n, float damping,
              const float* profile, const float* w, int first, int last, const LabField* lab = nullptr) {
  int band = 0;
  while (band < n / 2 && profile[band] != 1.0f) ++band;
  for (int y = first; y < last; ++y) {
    const float* up = cur + static_cast<size_t>(std::max(y - 1, 0)) * n;
    const float* mid = cur + static_cast<size_t>(y) * n;
    const float* dn = cur + static_cast<size_t>(std::min(y + 1, n - 1)) * n;
    size_t row = static_cast<size_t>(y) * n;
    if (Lab && lab->slowFrom[y] < lab->slowTo[y])
      stepRow<K, true>(up, mid, dn, prev + row, next + row, n, damping, profile[y], profile, band, w,
                       lab->speed2.data() + row, lab->slowFrom[y], lab->slowTo[y], lab->rowSpeed2[y]);
    else
      stepRow<K, false>(up, mid, dn, prev + row, next + row, n, damping, profile[y], profile, band, w, nullptr);
  }
}

#if SUMYEON_X86_WIDTHS
// The same rows compiled for AVX2 (8 lanes) and AVX-512 (16 lanes); step_isa.h picks one.
template <Kernel K, bool Lab>
__attribute__((target("avx2"))) void stepRowsAvx2(const float* cur, const float* prev, float* next, int n,
                                                  float damping, const float* profile, const float* w,
                                                  int first, int last, const LabField* lab) {
  stepRows<K, Lab>(cur, prev, next, n, damping, profile, w, first, last, lab);
}
template <Kernel K, bool Lab>
SUMYEON_AVX512 void stepRowsAvx512(
    const float* cur, const float* prev, float* next, int n, float damping, const float* profile,
    const float* w, int first, int last, const LabField* lab) {
  stepRows<K, Lab>(cur, prev, next, n, damping, profile, w, first, last, lab);
}
#endif

template <Kernel K, bool Lab>
void stepRowsWith(StepIsa isa, const float* cur, const float* prev, float* next, int n, float damping,
                  const float* profile, const float* w, int first, int last, const LabField* lab) {
#if SUMYEON_X86_WIDTHS
  if (isa == StepIsa::Avx512) return stepRowsAvx512<K, Lab>(cur, prev, next, n, damping, profile, w, first, last, lab);
  if (isa == StepIsa::Avx2) return stepRowsAvx2<K, Lab>(cur, prev, next, n, damping, profile, w, first, last, lab);
#else
  (void)isa;
#endif
  stepRows<K, Lab>(cur, prev, next, n, damping, profile, w, first, last, lab);
}

// Every row, in bands over `threads` threads: each row reads only h[t] and h[t-1], so the
// bands are independent and give the same bits as one thread.
constexpr int kThreadedGrid = 256;

template <Kernel K, bool Lab>
void stepAll(const float* cur, const float* prev, float* next, int n, float damping,
             const float* profile, const float* w, int threads, const LabField* lab) {
  // NOTE: measured on 2 vCPUs (src/tools/README.md, Benchmarks): below 256 x 256 a step (tens of
  // microseconds) is too short for sharing it to pay.
  StepIsa isa = stepIsa();
  if (threads <= 1 || n < kThreadedGrid) { stepRowsWith<K, Lab>(isa, cur, prev, next, n, damping, profile, w, 0, n, lab); return; }
  forRowBands(n, threads, [&](int first, int last) {
    stepRowsWith<K, Lab>(isa, cur, prev, next, n, damping, profile, w, first, last, lab);
  });
}

template <Kernel K>
void stepKernel(const float* cur, const float* prev, float* next, int n, float damping,
                const float* profile, const float* w, int threads, const LabField* lab) {
  if (lab) stepAll<K, true>(cur, prev, next, n, damping, profile, w, threads, lab);
  else stepAll<K, false>(cur, prev, next, n, damping, profile, w, threads, nullptr);
}

}  // namespace

StepOptions stepOptionsFrom(const Params& p) {
  StepOptions o{p.kernel(), p.damping(), p.boundary(), p.sponge(), p.filterWeights()};
  o.threads = stepThreads();
  return o;
}

std::vector<float> spongeProfile(int n, const StepOptions& o) {
  std::vector<float> profile(static_cast<size_t>(n), 1.0f);
  if (o.boundary != Boundary::Absorb) return profile;
  int w = std::min(o.sponge, n / 2);
  for (int d = 0; d < w; ++d) {
    float u = static_cast<float>(w - d) / static_cast<float>(w);
    float sigma = kSpongeStrength * (u * u);
    float s = 1.0f / (1.0f + 0.5f * sigma);
    profile[static_cast<size_t>(d)] = s;
    profile[static_cast<size_t>(n - 1 - d)] = s;
  }
  return profile;
}

HeightField::HeightField(int n, float size)
    : n_(n), size_(size),
      prev_(static_cast<size_t>(n) * n, 0.0f),
      cur_(static_cast<size_t>(n) * n, 0.0f),
      next_(static_cast<size_t>(n) * n, 0.0f) {}

void HeightField::step(const StepOptions& o) {
  bool same = profileValid_ && o.boundary == profileFor_.boundary && o.sponge == profileFor_.sponge;
  if (!same) {
    profile_ = spongeProfile(n_, o);
    profileFor_ = o;
    profileValid_ = true;
  }
  const float* w = o.weights.data();
  bool lab = o.lab && o.lab->n == n_;
  const LabField* speed = lab && !o.lab->speed2.empty() ? o.lab : nullptr;
  if (o.kernel == Kernel::Eight)
    stepKernel<Kernel::Eight>(cur_.data(), prev_.data(), next_.data(), n_, o.damping, profile_.data(), w, o.threads, speed);
  else if (o.kernel == Kernel::Four)
    stepKernel<Kernel::Four>(cur_.data(), prev_.data(), next_.data(), n_, o.damping, profile_.data(), w, o.threads, speed);
  else
    stepKernel<Kernel::Custom>(cur_.data(), prev_.data(), next_.data(), n_, o.damping, profile_.data(), w, o.threads, speed);
  // The lab's walls hold the water at rest; then its sources drive their footprints.
  if (lab && !o.lab->wall.empty())
    for (size_t i = 0; i < next_.size(); ++i)
      if (o.lab->wall[i]) next_[i] = 0.0f;
  if (o.drives) applyDrives(next_.data(), n_, *o.drives);
  // "Update the height field after all vertices are done": rotate the three buffers.
  std::swap(prev_, cur_);
  std::swap(cur_, next_);
}

void HeightField::clear() {
  std::fill(prev_.begin(), prev_.end(), 0.0f);
  std::fill(cur_.begin(), cur_.end(), 0.0f);
}

float convolveAt(const float* f, int n, int col, int row, Kernel kernel, const float* w) {
  const float* up = f + static_cast<size_t>(std::max(row - 1, 0)) * n;
  const float* mid = f + static_cast<size_t>(row) * n;
  const float* dn = f + static_cast<size_t>(std::min(row + 1, n - 1)) * n;
  int l = std::max(col - 1, 0), r = std::min(col + 1, n - 1);
  if (kernel == Kernel::Eight) return sum8(up, mid, dn, l, col, r);
  if (kernel == Kernel::Four) return sum4(up, mid, dn, l, col, r);
  return sumGeneral(up, mid, dn, l, col, r, w);
}

double waveEnergy(const std::vector<float>& cur, const std::vector<float>& prev, int n,
                  Kernel kernel, const float* w) {
  double e = 0.0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      size_t i = static_cast<size_t>(y) * n + x;
      double h = cur[i], hp = prev[i];
      e += h * h + hp * hp - h * convolveAt(prev.data(), n, x, y, kernel, w);
    }
  return e;
}

double HeightField::energy(Kernel kernel, const float* w) const {
  return waveEnergy(cur_, prev_, n_, kernel, w);
}

}  // namespace sumyeon
