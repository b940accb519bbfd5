// The mesh formats mesh_import.cpp reads (see mesh_import.h for what each accepts): the
// format of a file, and its reader, which gives the raw triangles as the file has them.
// Inside the core only: the public entry is importMesh().
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh_import.h"

namespace sumyeon {

// The raw triangles a reader produces (positions as the file has them, as doubles).
struct MeshSoup {
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> indices;
  std::vector<std::string> warnings;
};

// The triangles of a file in `format` (meshFormat()), at most maxTriangles of them, into
// `soup`; "" or the problem, one printable line.
std::string readMeshSoup(const std::string& format, const uint8_t* data, size_t size, size_t maxTriangles,
                         MeshSoup& soup);

// "too many triangles: N (the limit is L)".
std::string tooManyTriangles(size_t n, size_t limit);

}  // namespace sumyeon
