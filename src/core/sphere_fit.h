// Sphere sets for a closed triangle mesh (issue 10, the paper's future work: bounding spheres
// for complex shapes by spatial partitioning), and the measure of any set against its mesh.
//
// The mesh's volume is sampled on a deterministic grid of cubic cells (samples at the cell
// centres; no random numbers). Inside is ray parity along the grid's rows: each row is a ray
// along x, every triangle crossing it is found in the (y, z) projection with a watertight
// edge test (a point exactly on an edge or a vertex is counted for exactly one of the
// triangles around it: the tie-break is that of a fixed infinitesimal shift of the point), so a
// closed mesh gives exact parity. An open mesh takes the majority of six votes (rays along
// +x, -x, +y, -y, +z, -z), after Nooruddin and Turk's volumetric repair.
//
// Methods (fitSpheres, by name; src/core/README.md, "Sphere sets from meshes", has the measurements behind
// the default: on the fish at 8 and 16 spheres the inscribed sets misplace far less volume,
// (1 - coverage) + excess x union / mesh, and make a wave nearer the hand-placed set's):
//   "inscribed" (default)  a greedy medial-axis set: spheres inside the mesh, centred on its
//       medial ridge (samples at a local maximum of the distance to the outside along some
//       axis), each chosen (lazy greedy) to cover the most samples no earlier sphere covers,
//       its radius the exact distance from its centre to the surface. Excess is 0 up to the
//       float rounding; coverage grows with N, and the set for N is the first N of N + 1.
//   "bisect"  recursive bisection, an octree that splits only where needed: start
//       with one cell holding the whole mesh; repeatedly take the cell whose sphere has the
//       most volume beyond the mesh volume it holds, split it at the middle of its longest
//       axis, until N cells. Each cell's sphere bounds what of the mesh the cell holds (its
//       inside samples and the mesh vertices in it): centre at the middle of their bounding
//       box, radius the largest distance to them. Coverage is therefore 1 on the fit's own
//       samples for every N; excess falls as N grows.
#pragma once

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh_import.h"

namespace sumyeon {

// Convertible to bodies.h's BoundingSphere: BoundingSphere{s.centre, s.radius}.
struct FitSphere {
  glm::vec3 centre;
  float radius;
};

struct SphereSetQuality {
  double coverage = 0;      // share of the mesh's volume inside the union of the spheres
  double excess = 0;        // share of the union's volume outside the mesh
  double meshVolume = 0;    // sampled, m^3
  double unionVolume = 0;   // sampled, m^3
};

const ParamSpec& sphereCountSpec();  // below; its default is every sphere fit's count

struct SphereFitOptions {
  int count = static_cast<int>(sphereCountSpec().def);  // 1..64 (sphereCountSpec)
  std::string method = "inscribed"; // sphereFitMethods()
  int resolution = 64;              // sample cells along the mesh's largest extent, 8..256
};

struct SphereFit {
  std::vector<FitSphere> spheres;   // at most count (fewer where the mesh cannot be split further)
  SphereSetQuality quality;         // measured at the options' resolution
  std::string error;                // one line naming the problem; empty on success
  bool ok() const { return error.empty(); }
};

// The sphere count: an integer in [1, 64]; "sphereCount" in messages.
const ParamSpec& sphereCountSpec();
// "inscribed|bisect"; the first is the default.
const char* sphereFitMethods();

// Fits in the mesh's own frame (no centring or scaling).
SphereFit fitSpheres(const TriMesh& mesh, const SphereFitOptions& options = {});

// Coverage and excess of any set (fitted, hand-placed) against the mesh, sampled on a grid
// over the mesh's and the spheres' bounding box together, `resolution` cells along the mesh's
// largest extent.
SphereSetQuality measureSpheres(const TriMesh& mesh, const std::vector<FitSphere>& spheres,
                                int resolution = 96);

// The volume inside the mesh on a grid of `resolution` cells along its largest extent
// (closed: parity along x; open: the six-ray vote).
double sampledVolume(const TriMesh& mesh, bool closed, int resolution);

// The inside test on its own, for tests and tools: one answer a point, same rule as above
// (the points are treated as samples of a grid; use it for a few points, not for volumes).
std::vector<bool> insidePoints(const TriMesh& mesh, const std::vector<glm::vec3>& points, bool closed);

// The renderer's fish (fish_mesh.h) as a TriMesh, welded. Welded it is closed: the body is a
// closed tube with caps and the fins are two-sided sheets whose faces share their corners
// (zero volume, no sphere goes there).
TriMesh fishTriMesh();
// Generated sets for the fish, the default method, resolution 96, n in [1, 64] (clamped);
// computed once per n. As BoundingSphere: {s.centre, s.radius} (the fish mesh is in the body frame).
const std::vector<FitSphere>& fishSphereSet(int n);

}  // namespace sumyeon
