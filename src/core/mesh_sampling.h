// The sampled mesh behind sphere_fit.cpp's fits (see sphere_fit.h for the method): a grid of
// cubic cells, its inside samples, and the distances to the surface and to the outside.
// Inside the core only; mesh_sampling.cpp also holds sphere_fit.h's sampled measures
// (sampledVolume, insidePoints, measureSpheres).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh_import.h"

namespace sumyeon {
namespace sampling {

constexpr double kPi = 3.14159265358979323846;

// Cubic cells of side h from origin; samples at the cell centres.
struct Grid {
  glm::dvec3 origin{0};
  double h = 1;
  std::array<int, 3> n{1, 1, 1};
  size_t size() const { return static_cast<size_t>(n[0]) * n[1] * n[2]; }
  size_t index(int i, int j, int k) const { return static_cast<size_t>(i) + static_cast<size_t>(n[0]) * (static_cast<size_t>(j) + static_cast<size_t>(n[1]) * k); }
  double coord(int axis, int i) const { return origin[axis] + (i + 0.5) * h; }
  glm::dvec3 centre(int i, int j, int k) const { return {coord(0, i), coord(1, j), coord(2, k)}; }
};

struct Samples {
  Grid grid;
  std::vector<uint8_t> inside;
  std::vector<glm::dvec3> points;   // the inside samples
  std::vector<size_t> cells;        // their grid index
};

// The inside samples of a grid over the mesh, `resolution` cells along its largest extent:
// parity along x (closed), or the six-ray majority (open).
Samples sampleMesh(const TriMesh& m, bool closed, int resolution);
// The largest extent of the mesh's bounding box.
double largestExtent(const TriMesh& m);
inline double sphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }
// The exact distance from p to the mesh's surface.
double distanceToSurface(const TriMesh& m, const glm::dvec3& p);
// Squared distance, in cells, from each sample to the nearest outside sample (the grid's
// outside border counts as outside).
std::vector<double> distanceToOutside(const Grid& g, const std::vector<uint8_t>& inside);

}  // namespace sampling
}  // namespace sumyeon
