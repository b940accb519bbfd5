// "Your own object" (issue 10): an imported mesh (mesh_import.h) made into a body of kind
// `mesh`: its sphere set fitted (sphere_fit.h), its mass from a density and its volume, and
// mesh and spheres moved so that the body frame's origin is its centre of mass.
#pragma once

#include <string>
#include <vector>

#include "core/body_kinds.h"
#include "core/mesh_import.h"
#include "core/sphere_fit.h"

namespace sumyeon {

// The density: [10, 20000] kg/m^3; "density" in messages.
const ParamSpec& meshDensitySpec();

// The defaults are the specs' (the one source: loadMesh's and --mesh's defaults, their docs
// checked against them by tests/test_grid_coords.cpp and tests/web/one_source.test.mjs).
struct CustomObjectOptions {
  double size = meshSizeSpec().def;                            // largest extent, metres (meshSizeSpec)
  double density = meshDensitySpec().def;                      // kg/m^3 (meshDensitySpec): below 1000 it floats
  int spheres = static_cast<int>(sphereCountSpec().def);       // 1..64 (sphereCountSpec)
};

struct CustomObject {
  Mesh mesh;                          // drawn: centre of mass at the origin, smooth normals
  std::vector<BoundingSphere> spheres;
  float mass = 0.0f;                  // kg
  double volume = 0.0;                // m^3
  SphereSetQuality quality;           // the fitted set's coverage and excess
  std::string format;
  size_t triangles = 0;
  bool closed = false;
  std::vector<std::string> warnings;
  std::string error;                  // one line naming the problem; "" on success
};

// Imports, checks the options (the message names the option and its range), fits, weighs.
// A bad or huge file gives the importer's message and nothing else.
CustomObject makeCustomObject(const uint8_t* data, size_t size, const std::string& fileName,
                              const CustomObjectOptions& options);

// The object as flat arrays, for the page's mesh worker (web/sumyeon_mesh_worker.js): the
// worker runs makeCustomObject and posts this back; the page's core adopts it as it is,
// computing nothing again. `object` carries the report (mass, volume, quality, format,
// triangles, closed, warnings); its mesh and spheres travel in the arrays.
struct FlatCustomObject {
  std::vector<float> positions;   // x, y, z a vertex (body frame)
  std::vector<float> normals;     // x, y, z a vertex
  std::vector<uint32_t> indices;  // three a triangle
  std::vector<float> spheres;     // x, y, z, radius a sphere
  CustomObject object;            // mesh and spheres empty
};
FlatCustomObject flattenCustomObject(const CustomObject& object);
// The object back from its flat form, checked (array lengths, indices in range, finite
// values, 1..64 spheres of positive radius, a positive mass): error names what is wrong.
CustomObject adoptCustomObject(const FlatCustomObject& flat);

}  // namespace sumyeon
