// The mesh importer (mesh_import.h) on any bytes, under each file name it dispatches on (the
// first byte picks .stl, .obj, .gltf, .glb or no extension, so that sniffing runs too), and
// the sphere fit on what it accepts. A refusal is one printable line naming the file; an
// acceptance is a finite, centred mesh of the chosen size with valid indices and a positive
// volume, and its fitted spheres are finite with coverage and excess in [0, 1].
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/mesh_import.h"
#include "core/sphere_fit.h"
#include "fuzz_common.h"

using namespace sumyeon;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  static const char* kNames[] = {"f.stl", "f.obj", "f.gltf", "f.glb", "upload"};
  std::string name = kNames[data[0] % 5];
  MeshImportOptions o;
  o.size = 0.5 + (data[0] >> 4);  // 0.5 .. 15.5 m
  o.maxTriangles = 4000;           // keeps each run short; the limit's path is fuzzed too
  MeshImportResult r = importMesh(data + 1, size - 1, name, o);
  if (!r.ok()) {
    fuzz::requireMessage(r.error, name);
    for (unsigned char c : r.error) fuzz::require(c >= 0x20, "printable", r.error);
    return 0;
  }
  const TriMesh& m = r.mesh.mesh;
  fuzz::require(m.triangles() > 0 && m.triangles() <= o.maxTriangles, "triangle count in the limit", std::to_string(m.triangles()));
  fuzz::require(std::isfinite(r.mesh.volume) && r.mesh.volume > 0, "positive volume", formatNumber(r.mesh.volume));
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : m.positions) {
    fuzz::require(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z), "finite vertex", "");
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  for (uint32_t i : m.indices) fuzz::require(i < m.positions.size(), "index in range", std::to_string(i));
  float ext = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  fuzz::require(std::fabs(ext - static_cast<float>(o.size)) <= 1e-4f * static_cast<float>(o.size), "largest extent is the size",
                formatNumber(ext));
  for (int a = 0; a < 3; ++a)
    fuzz::require(std::fabs(lo[a] + hi[a]) <= 1e-4f * static_cast<float>(o.size), "centred", formatNumber(lo[a] + hi[a]));
  SphereFitOptions f;
  f.count = 1 + data[size - 1] % 8;
  f.resolution = 16;
  f.method = data[size - 1] & 0x80 ? "bisect" : "inscribed";
  SphereFit fit = fitSpheres(m, f);
  if (!fit.ok()) {
    fuzz::requireMessage(fit.error, "mesh");
    return 0;
  }
  fuzz::require(!fit.spheres.empty() && fit.spheres.size() <= static_cast<size_t>(f.count), "sphere count", std::to_string(fit.spheres.size()));
  for (const FitSphere& s : fit.spheres)
    fuzz::require(std::isfinite(s.centre.x) && std::isfinite(s.centre.y) && std::isfinite(s.centre.z) &&
                      std::isfinite(s.radius) && s.radius >= 0, "finite sphere", formatNumber(s.radius));
  const SphereSetQuality& q = fit.quality;
  fuzz::require(q.coverage >= 0 && q.coverage <= 1 && q.excess >= 0 && q.excess <= 1, "shares in [0, 1]",
                formatNumber(q.coverage) + " " + formatNumber(q.excess));
  return 0;
}
