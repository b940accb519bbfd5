// The filter lab: the 3x3 filter C(i,j) of equation (1) as nine weights, the named filters
// (4, 8, iso, iwave, custom), and what the filter does to equation (2): the range of its
// symbol, the largest growth per step, the weights' sum, and the wave speed by wavelength
// and direction (src/core/README.md, "The filter lab").
#pragma once

#include <array>
#include <string>

namespace sumyeon {

enum class Kernel;

// C(i,j) row-major as the grid reads: index (j + 1) * 3 + (i + 1), with i the column offset
// (world x) and j the row offset (world z), so weights[0] is C(-1,-1) and weights[4] C(0,0).
using FilterWeights = std::array<float, 9>;

// The presets' weights: 4: 1/2 on the axes; 8: 1/4 on all eight neighbours.
FilterWeights presetWeights(Kernel kernel);
// iso: C = 2 delta + c^2 L9, L9 = 1/6 (1 4 1; 4 -20 4; 1 4 1), c the long-wave speed in
// cells per step.
FilterWeights isoWeights(double speed);
// iwave: C = 2 delta - beta G, G the radius-1 vertical derivative (src/core/README.md, "iWave, radius 1"):
// the 3x3 zero-sum stencil whose symbol fits |k| best over the disc |k| <= pi.
FilterWeights iwaveWeights(double gain);
// The radius-1 vertical derivative's weights: centre, axis, diagonal.
constexpr double kIwaveCentre = 2.2732055580554285;
constexpr double kIwaveAxis = -0.40182110691675466;
constexpr double kIwaveDiagonal = -0.16648028259710243;

// The symbol S(k) = sum C(i,j) exp(-i (i kx + j ky)); real for a symmetric filter,
// S(k) = sum C(i,j) cos(i kx + j ky). Returns the real part, and the imaginary in *imag.
double filterSymbol(const FilterWeights& w, double kx, double ky, double* imag = nullptr);
// The largest |lambda| of lambda^2 - Dp S lambda + Dp = 0 (a mode's growth per step).
double growthPerStep(double symbolRe, double symbolIm, double damping);

struct FilterReport {
  FilterWeights weights{};
  double damping = 1.0;
  double sum = 0.0;                     // the weights' sum, S(0): 2 keeps the rest level
  double symbolMin = 0.0, symbolMax = 0.0;  // range of Re S(k) over all wave numbers
  double symbolMinKx = 0.0, symbolMinKy = 0.0;
  double imagMax = 0.0;                 // largest |Im S(k)| (0 for a symmetric filter)
  double growth = 0.0;                  // the largest growth factor per step over all k
  double growthKx = 0.0, growthKy = 0.0;  // the mode that grows most (rad/cell)
  bool stable = true;                   // Dp |S(k)| <= 1 + Dp for every k (to 1e-6)
  bool marginal = false;                // a mode sits on that bound (double root at |lambda| = 1)
  double speedAxis = 0.0, speedDiagonal = 0.0;  // long-wave speed, cells per step (0: none)
  // "" for a stable filter, else which mode grows and how fast.
  std::string problem;
};

// Scans all wave numbers in [-pi, pi]^2 (a grid refined around each extreme).
FilterReport analyzeFilter(const FilterWeights& weights, double damping);

// Wave speed for a wavelength (cells) along a direction (radians from +x): the root
// lambda = sqrt(Dp) e^{i omega} gives the phase speed omega / |k| cells per step, and the
// group speed d omega / d|k|. Zero where the mode does not oscillate (real roots).
struct WaveSpeed { double phase = 0.0, group = 0.0; };
WaveSpeed waveSpeed(const FilterWeights& weights, double damping, double wavelength,
                    double direction);

}  // namespace sumyeon
