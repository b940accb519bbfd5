// The wave lab's time-averaged intensity (issue 22, item 4): the mean of h[t]^2 per cell over
// the steps after a chosen one, kept by the water's backend (WaterBackend::addSquares: the
// CPU sums in double in place, the GPU adds h^2 into a float target in a small pass and reads
// nothing back until asked), started through the action table (startIntensity) and read by
// water-sim --intensity, the page's intensity(), intensityLine() and its intensity view; and
// the lines of d sin(theta) = m lambda that view draws.
#pragma once

#include <string>
#include <vector>

#include "core/line_read.h"
#include "core/params.h"
#include "core/wave_lab.h"

namespace sumyeon {

// The samples of `field` (n x n, row-major: the mean of h^2) along `spec`, through the line
// read's own sampler (planLine, cornersFromField, finishLine): what line() gives of h[t].
std::vector<double> fieldLine(const std::vector<float>& field, const LineSpec& spec, int n, float size);

class Scene;
// The scene's mean of h^2 along `spec` (checked: lineWith) into `out`: "" or why not (the
// intensity not started: startIntensity).
std::string sceneIntensityLine(Scene& scene, const LineSpec& spec, std::vector<double>& out);

// One line of d sin(theta) = m lambda, a ray in metres on the water from the sources'
// midpoint (or the slits' centre) to the square's edge.
struct TheoryLine {
  int m = 0;
  double x0 = 0, z0 = 0, x1 = 0, z1 = 0;
};
// The maxima m = 0, +-1, +-2, ... (|m lambda / d| < 1) for the lab's first sine source's
// wavelength (sourceWavelength), where the lab has a barrier with 2 or more slits (d its
// slits' separation, the rays on the side away from the first source) or two point sources
// of one frequency in phase (d their distance, rays to both sides); none otherwise.
std::vector<TheoryLine> theoryLines(const std::vector<LabItem>& items, const Params& params);
// The mean of h^2 the intensity view calls strong: a^2 / 2 of the lab's strongest sine source
// (its own footprint's mean), or (1 cm)^2 / 2 without one.
double intensityReference(const std::vector<LabItem>& items);

}  // namespace sumyeon
