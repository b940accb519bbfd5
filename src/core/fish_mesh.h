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
  std::vector<uint16_t> indices;  // triangles
};

Mesh makeFishMesh();
// A unit sphere (for shells and the sphere-wireframe view): rings x segments.
Mesh makeSphereMesh(int rings, int segments);

}  // namespace sumyeon
