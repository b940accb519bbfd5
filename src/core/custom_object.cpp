// "Your own object" (see custom_object.h).
#include "core/custom_object.h"

#include <cmath>

namespace sumyeon {

const ParamSpec& meshDensitySpec() {
  static const ParamSpec spec{ParamId::Count, "density", "mesh-density", "kg/m^3", 500, 10, 20000, false, nullptr,
                              "your own object's density (below 1000 it floats)"};
  return spec;
}

namespace {

// The centre of mass: of the closed mesh's solid (signed tetrahedra from the origin), else
// of its spheres by volume.
glm::vec3 centreOfMass(const ImportedMesh& m, const std::vector<FitSphere>& spheres) {
  glm::dvec3 com(0.0);
  double weight = 0.0;
  if (m.closed) {
    const auto& p = m.mesh.positions;
    for (size_t t = 0; t + 2 < m.mesh.indices.size(); t += 3) {
      glm::dvec3 a = p[m.mesh.indices[t]], b = p[m.mesh.indices[t + 1]], c = p[m.mesh.indices[t + 2]];
      double v = glm::dot(a, glm::cross(b, c)) / 6.0;
      com += v * (a + b + c) / 4.0;
      weight += v;
    }
  }
  if (!(std::fabs(weight) > 1e-12)) {
    com = glm::dvec3(0.0);
    weight = 0.0;
    for (const FitSphere& s : spheres) {
      double v = static_cast<double>(s.radius) * s.radius * s.radius;
      com += v * glm::dvec3(s.centre);
      weight += v;
    }
  }
  return glm::vec3(com / weight);
}

// Vertex normals, area-weighted over the triangles around each vertex.
void smoothNormals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
    glm::vec3 n = glm::cross(mesh.positions[j] - mesh.positions[i], mesh.positions[k] - mesh.positions[i]);
    mesh.normals[i] += n;
    mesh.normals[j] += n;
    mesh.normals[k] += n;  // area-weighted
  }
  for (glm::vec3& n : mesh.normals) n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0.0f, 1.0f, 0.0f);
}

}  // namespace

CustomObject makeCustomObject(const uint8_t* data, size_t size, const std::string& fileName,
                              const CustomObjectOptions& o) {
  CustomObject out;
  if (std::string e = checkRange("meshSize", o.size, meshSizeSpec()); !e.empty()) { out.error = e; return out; }
  if (std::string e = checkRange("density", o.density, meshDensitySpec()); !e.empty()) { out.error = e; return out; }
  if (std::string e = checkRange("sphereCount", o.spheres, sphereCountSpec()); !e.empty()) { out.error = e; return out; }
  MeshImportOptions io;
  io.size = o.size;
  MeshImportResult imported = importMesh(data, size, fileName, io);
  if (!imported.ok()) { out.error = imported.error; return out; }
  const ImportedMesh& m = imported.mesh;
  SphereFitOptions fo;
  fo.count = o.spheres;
  SphereFit fit = fitSpheres(m.mesh, fo);
  if (!fit.ok()) { out.error = fit.error; return out; }
  if (fit.spheres.empty()) { out.error = "mesh: no sphere fits inside it (is it flat?)"; return out; }
  glm::vec3 shift = centreOfMass(m, fit.spheres);
  out.mesh.positions.reserve(m.mesh.positions.size());
  for (const glm::vec3& p : m.mesh.positions) out.mesh.positions.push_back(p - shift);
  out.mesh.indices = m.mesh.indices;
  smoothNormals(out.mesh);
  for (const FitSphere& s : fit.spheres) out.spheres.push_back({s.centre - shift, s.radius});
  out.volume = m.volume;
  out.mass = static_cast<float>(o.density * m.volume);
  out.quality = fit.quality;
  out.format = m.format;
  out.triangles = m.mesh.triangles();
  out.closed = m.closed;
  out.warnings = m.warnings;
  if (!(out.mass > 0.0f)) out.error = "mesh: its volume is 0 at this size; nothing to weigh";
  return out;
}

}  // namespace sumyeon
