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

FlatCustomObject flattenCustomObject(const CustomObject& o) {
  FlatCustomObject flat;
  for (const glm::vec3& p : o.mesh.positions) flat.positions.insert(flat.positions.end(), {p.x, p.y, p.z});
  for (const glm::vec3& n : o.mesh.normals) flat.normals.insert(flat.normals.end(), {n.x, n.y, n.z});
  flat.indices = o.mesh.indices;
  for (const BoundingSphere& b : o.spheres) flat.spheres.insert(flat.spheres.end(), {b.offset.x, b.offset.y, b.offset.z, b.radius});
  flat.object = o;
  flat.object.mesh = Mesh{};
  flat.object.spheres.clear();
  return flat;
}

CustomObject adoptCustomObject(const FlatCustomObject& flat) {
  CustomObject out = flat.object;
  out.mesh = Mesh{};
  out.spheres.clear();
  const size_t vertices = flat.positions.size() / 3, count = flat.spheres.size() / 4;
  auto finite = [](const std::vector<float>& v) {
    for (float x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  if (!out.error.empty()) return out;
  if (flat.positions.size() % 3 || flat.normals.size() != flat.positions.size() || flat.indices.size() % 3 ||
      flat.indices.empty() || flat.spheres.size() % 4 || out.triangles != flat.indices.size() / 3) {
    out.error = "mesh: the worker's result does not fit together (array lengths)";
  } else if (count < 1 || count > 64 || !finite(flat.positions) || !finite(flat.normals) || !finite(flat.spheres)) {
    out.error = "mesh: the worker's result has no spheres or a value that is not finite";
  } else if (!(out.mass > 0.0f) || !std::isfinite(out.mass) || !(out.volume > 0.0)) {
    out.error = "mesh: the worker's result has no mass";
  }
  for (uint32_t i : flat.indices)
    if (out.error.empty() && i >= vertices) out.error = "mesh: the worker's result has an index past its vertices";
  for (size_t s = 0; s < count && out.error.empty(); ++s)
    if (!(flat.spheres[4 * s + 3] > 0.0f)) out.error = "mesh: the worker's result has a sphere of no radius";
  if (!out.error.empty()) return out;
  out.mesh.positions.resize(vertices);
  out.mesh.normals.resize(vertices);
  for (size_t v = 0; v < vertices; ++v) {
    out.mesh.positions[v] = glm::vec3(flat.positions[3 * v], flat.positions[3 * v + 1], flat.positions[3 * v + 2]);
    out.mesh.normals[v] = glm::vec3(flat.normals[3 * v], flat.normals[3 * v + 1], flat.normals[3 * v + 2]);
  }
  out.mesh.indices = flat.indices;
  for (size_t s = 0; s < count; ++s)
    out.spheres.push_back({glm::vec3(flat.spheres[4 * s], flat.spheres[4 * s + 1], flat.spheres[4 * s + 2]), flat.spheres[4 * s + 3]});
  return out;
}

}  // namespace sumyeon
