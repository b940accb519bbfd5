// The paper's height field (section III.1) and its linear convolution (equations 1 and 2).
// Two time levels h[t-1], h[t]; step() computes h[t+1] for every vertex and rotates.
#pragma once

#include <vector>

#include "core/grid_coords.h"
#include "core/params.h"
#include "core/wave_lab.h"

namespace sumyeon {

struct StepOptions {
  Kernel kernel = Kernel::Eight;
  float damping = 0.99f;  // paper: Dp
  Boundary boundary = Boundary::Absorb;
  int sponge = 16;        // absorbing band width, cells
  // C(i,j) for the general kernels (iso, custom, iwave; filter.h); 4 and 8 use their own sums.
  FilterWeights weights = presetWeights(Kernel::Eight);
  // Threads for the rows (row_pool.h); the result does not depend on it.
  int threads = 1;
  // The wave lab (wave_lab.h): its speeds and walls on this grid, and its sources' drives this
  // step; nullptr for none (the paper's step).
  const LabField* lab = nullptr;
  const std::vector<SourceDrive>* drives = nullptr;
};

StepOptions stepOptionsFrom(const Params& params);

// Equation (2)'s output flush: a new height with |h[t+1]| < kFlushHeight is stored as exactly 0
// (issue 20). 2^-64 m is far below any visible height; without it a dying wave decays into
// subnormal floats, which never reach 0 and which x86 and WASM compute many times slower.
// With every stored height 0 or >= 2^-64 in magnitude the step's sums and products stay
// normal floats, so a GPU that flushes subnormals and a CPU that does not give the same bits.
// The same constant goes to convolve.glsl as SUMYEON_FLUSH_HEIGHT (gl_program.cpp).
constexpr float kFlushHeight = 0x1p-64f;

// The absorbing band is a friction layer, u_tt + sigma u_t = c^2 lap u, discretised as
//   h[t+1] = Dp * (b * temp - (2b - 1) * h[t-1]),   b = 1 / (1 + sigma / 2),
// which is exactly equation (2) where b = 1. Along one axis, at distance d < w cells from the
// border, sigma = kSpongeStrength * ((w - d) / w)^2; the profile holds b per index, and the
// friction at (x, y) is profile[x] * profile[y]. A smooth ramp of friction (rather than a
// multiplier on h) keeps the band itself from reflecting.
constexpr float kSpongeStrength = 0.5f;
std::vector<float> spongeProfile(int n, const StepOptions& options);

// Row-major N x N heights: index = row * N + col, row along world z, col along world x.
// Vertex (col, row) sits at x = -L/2 + col * L/(N-1), z = -L/2 + row * L/(N-1).
class HeightField {
 public:
  HeightField(int n, float size);

  int n() const { return n_; }
  float size() const { return size_; }
  float spacing() const { return gridSpacing(size_, n_); }
  float worldX(int col) const { return vertexAt(col, size_, spacing()); }
  float worldZ(int row) const { return worldX(row); }

  std::vector<float>& current() { return cur_; }    // h[t]
  std::vector<float>& previous() { return prev_; }  // h[t-1]
  const std::vector<float>& current() const { return cur_; }
  const std::vector<float>& previous() const { return prev_; }
  // The heap the fields hold, bytes (h[t-1], h[t], h[t+1] and the sponge profile).
  size_t heapBytes() const {
    return (prev_.capacity() + cur_.capacity() + next_.capacity() + profile_.capacity()) * sizeof(float);
  }
  float& at(int col, int row) { return cur_[static_cast<size_t>(row) * n_ + col]; }
  float at(int col, int row) const { return cur_[static_cast<size_t>(row) * n_ + col]; }

  // Equations (1) and (2) on every vertex, then h[t-1] <- h[t], h[t] <- h[t+1].
  void step(const StepOptions& options);
  void clear();

  // The discretised wave energy that (1)-(2) conserves when Dp = 1 (for a symmetric S):
  //   E = sum h^2 + sum h'^2 - sum h * (S h'),  h = h[t], h' = h[t-1], S = the 3x3 filter.
  // w: the weights, for a general kernel (not 4 or 8); unused by 4 and 8.
  double energy(Kernel kernel, const float* w = nullptr) const;

 private:
  int n_;
  float size_;
  std::vector<float> prev_, cur_, next_;
  std::vector<float> profile_;  // cached sponge profile
  StepOptions profileFor_{};
  bool profileValid_ = false;
};

// The energy above for any pair of fields (used where the fields came from a backend).
double waveEnergy(const std::vector<float>& cur, const std::vector<float>& prev, int n,
                  Kernel kernel, const float* w = nullptr);

// Equation (1) at one vertex with a clamped (mirrored-edge) border: temp(x, y). A general
// kernel (iso, custom, iwave) takes its nine weights w (filter.h); 4 and 8 ignore w.
float convolveAt(const float* field, int n, int col, int row, Kernel kernel,
                 const float* w = nullptr);

}  // namespace sumyeon
