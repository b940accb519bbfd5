// The fish of the paper's second experiment as plain data: a tapered body of revolution and
// a tail, in the body frame (+x forward, +y up), about 1 m long. Renderers draw it; the core
// only needs its bounding spheres (bodies.cpp).
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace sumyeon {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<uint32_t> indices;  // triangles
};

Mesh makeFishMesh();
// A unit sphere (for shells and the sphere-wireframe view): rings x segments.
Mesh makeSphereMesh(int rings, int segments);
// Primitives for the floaters' shapes (body_kinds.cpp): an ellipsoid of semi-axes `radii`
// around `centre`; a closed cylinder of radius r along +y from y0 to y1 at (x, z); a box.
Mesh makeEllipsoidMesh(glm::vec3 centre, glm::vec3 radii, int rings, int segments);
Mesh makeCylinderMesh(glm::vec3 base, float radius, float height, int segments);
Mesh makeBoxMesh(glm::vec3 centre, glm::vec3 half);

}  // namespace sumyeon
