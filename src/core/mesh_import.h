// Imports a triangle mesh from bytes in memory (the page hands over an ArrayBuffer, the CLI
// reads a file) for a body of issue 10: binary or ASCII STL, Wavefront OBJ, glTF 2.0 (.gltf
// with its buffers embedded as base64 data URIs) and binary glTF (.glb). OBJ is parsed by
// tinyobjloader, glTF and GLB by tinygltf (Debian's libtinyobjloader-dev, libtinygltf-dev);
// STL has no packaged library and its format is two fixed layouts, so a small reader here
// does it (binary: 80-byte header, uint32 count, 50 bytes a triangle; ASCII: the `vertex`
// lines of each facet). No file is ever opened by the parsers: a glTF's external buffers and
// images are refused or ignored.
//
// The result is welded (vertices at bit-identical positions become one), degenerate
// triangles (two equal corners after welding) are dropped, then the mesh is centred on its
// bounding-box centre and scaled uniformly so that its largest extent is `size` metres, in the
// body frame of fish_mesh.h (+x forward, +y up; the file's axes are kept as they are).
//
// Closed: every edge is shared by exactly two triangles that use it in opposite directions.
// A closed mesh with a negative signed volume is inside out: its triangles are flipped (and a
// warning says so). An open mesh (holes, fins of zero thickness, a soup) is accepted with a
// warning: its inside is then the majority vote of six axis-aligned ray-parity tests
// (sphere_fit.h), and its volume is the volume that vote encloses on the sampling grid.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/params.h"

namespace sumyeon {

// Positions and triangles (three 32-bit indices each).
struct TriMesh {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  size_t triangles() const { return indices.size() / 3; }
};

const ParamSpec& meshSizeSpec();  // below; its default is every mesh option's size

struct MeshImportOptions {
  double size = meshSizeSpec().def;        // largest extent after scaling, metres (meshSizeSpec)
  size_t maxBytes = 32u << 20;             // the file's size limit (32 MiB)
  size_t maxTriangles = 500000;            // the triangle limit, counted before welding
};

struct ImportedMesh {
  TriMesh mesh;             // centred, scaled, outward-facing where closed
  std::string format;       // "stl", "obj", "gltf", "glb"
  double volume = 0;        // m^3 after scaling: signed-tetrahedra sum (closed) or sampled (open)
  bool closed = false;
  double scale = 1;         // the factor applied to the file's coordinates
  glm::dvec3 fileCentre{0}; // the bounding-box centre in the file's coordinates
  std::vector<std::string> warnings;  // one line each (open mesh, flipped, library warnings)
};

struct MeshImportResult {
  ImportedMesh mesh;        // valid when error is empty
  std::string error;        // one printable line naming the problem (and the limit)
  bool ok() const { return error.empty(); }
};

// The chosen size: largest extent in metres, [0.01, 100]. Its name in messages is "meshSize".
const ParamSpec& meshSizeSpec();

// "stl", "obj", "gltf", "glb" from the name's extension (case-insensitive), else sniffed from
// the bytes ("glTF" magic, a JSON object with "asset", binary STL's size rule, "solid ...
// facet", OBJ's "v " lines); "" when neither tells.
std::string meshFormat(std::string_view fileName, const uint8_t* data, size_t size);

MeshImportResult importMesh(const uint8_t* data, size_t size, std::string_view fileName,
                            const MeshImportOptions& options = {});
// Reads the file (refusing one over options.maxBytes before reading it) and imports it.
MeshImportResult importMeshFile(const std::string& path, const MeshImportOptions& options = {});

// Signed-tetrahedra sum (1/6) sum a . (b x c): the enclosed volume of a closed, outward mesh.
double signedVolume(const TriMesh& mesh);
// Every edge used by exactly two triangles, once in each direction.
bool isClosed(const TriMesh& mesh);
// Merges vertices at bit-identical positions, drops triangles with two equal corners.
TriMesh weld(const TriMesh& mesh);
// The connected parts (triangles sharing corners) that are closed and enclose a positive
// volume; the rest (open sheets, two-sided fins of no volume) is dropped.
TriMesh closedParts(const TriMesh& mesh);

}  // namespace sumyeon
