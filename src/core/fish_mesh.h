// The bodies' meshes as plain data, in the body frame (+x forward, +y up): the fish of the
// paper's second experiment (a tapered body of revolution and a tail, about 1 m long), the
// sphere, and the primitives of the floaters' shapes. Renderers draw them; of the fish the
// core also fits sphere sets to its mesh (sphere_fit.cpp, fishSphereSet).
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
// around `centre`; a closed cylinder of `radius` along +y from `base` up `height`; a box.
Mesh makeEllipsoidMesh(glm::vec3 centre, glm::vec3 radii, int rings, int segments);
Mesh makeCylinderMesh(glm::vec3 base, float radius, float height, int segments);
Mesh makeBoxMesh(glm::vec3 centre, glm::vec3 half);

}  // namespace sumyeon
