// Mesh import (see mesh_import.h): the file read by its format's reader (mesh_formats.cpp),
// then one common clean-up: checked, centred and scaled, welded, closed or not, turned
// outward, its volume measured.
#include "core/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <unordered_map>

#include "core/mesh_formats.h"
#include "core/sphere_fit.h"

namespace sumyeon {
namespace {

const ParamSpec kMeshSize{ParamId::Count, "meshSize", "mesh-size", "m", 1, 0.01, 100, false, nullptr,
                          "an imported mesh's largest extent after scaling"};

std::string bytesText(size_t n) {
  if (n >= (1u << 20) && n % (1u << 20) == 0) return std::to_string(n >> 20) + " MiB";
  return std::to_string(n) + " bytes";
}

}  // namespace

const ParamSpec& meshSizeSpec() { return kMeshSize; }

TriMesh weld(const TriMesh& m) {
  struct Key {
    uint32_t x, y, z;
    bool operator==(const Key& o) const { return x == o.x && y == o.y && z == o.z; }
  };
  struct Hash {
    size_t operator()(const Key& k) const {
      uint64_t h = 1469598103934665603ull;
      for (uint32_t v : {k.x, k.y, k.z}) h = (h ^ v) * 1099511628211ull;
      return static_cast<size_t>(h);
    }
  };
  auto key = [](glm::vec3 p) {
    Key k;
    for (int a = 0; a < 3; ++a) p[a] = p[a] == 0.0f ? 0.0f : p[a];  // -0 and +0 are one position
    std::memcpy(&k.x, &p.x, 4); std::memcpy(&k.y, &p.y, 4); std::memcpy(&k.z, &p.z, 4);
    return k;
  };
  TriMesh out;
  std::unordered_map<Key, uint32_t, Hash> index;
  std::vector<uint32_t> remap(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    auto [it, added] = index.emplace(key(m.positions[i]), static_cast<uint32_t>(out.positions.size()));
    if (added) out.positions.push_back(m.positions[i]);
    remap[i] = it->second;
  }
  std::vector<bool> used(out.positions.size(), false);
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    uint32_t a = remap[m.indices[t]], b = remap[m.indices[t + 1]], c = remap[m.indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    out.indices.insert(out.indices.end(), {a, b, c});
    used[a] = used[b] = used[c] = true;
  }
  // Drop vertices no triangle uses (they would stretch the bounding box).
  std::vector<uint32_t> compact(out.positions.size());
  std::vector<glm::vec3> kept;
  for (size_t i = 0; i < out.positions.size(); ++i)
    if (used[i]) { compact[i] = static_cast<uint32_t>(kept.size()); kept.push_back(out.positions[i]); }
  for (uint32_t& i : out.indices) i = compact[i];
  out.positions = std::move(kept);
  return out;
}

double signedVolume(const TriMesh& m) {
  double v = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c));
  }
  return v / 6.0;
}

bool isClosed(const TriMesh& m) {
  if (m.indices.empty()) return false;
  // Each directed edge once, and its reverse once.
  std::unordered_map<uint64_t, int> directed;
  directed.reserve(m.indices.size());
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      uint64_t a = m.indices[t + static_cast<size_t>(k)], b = m.indices[t + static_cast<size_t>((k + 1) % 3)];
      if (++directed[a << 32 | b] > 1) return false;
    }
  for (const auto& [e, n] : directed)
    if (directed.find((e & 0xffffffffu) << 32 | e >> 32) == directed.end()) return false;
  return true;
}

TriMesh closedParts(const TriMesh& m) {
  std::vector<uint32_t> parent(m.positions.size());
  for (uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  std::function<uint32_t(uint32_t)> root = [&](uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3)
    for (int k = 1; k < 3; ++k) parent[root(m.indices[t + static_cast<size_t>(k)])] = root(m.indices[t]);
  std::unordered_map<uint32_t, TriMesh> parts;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    TriMesh& p = parts[root(m.indices[t])];
    p.indices.insert(p.indices.end(), m.indices.begin() + static_cast<std::ptrdiff_t>(t),
                     m.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  TriMesh out;
  out.positions = m.positions;
  std::vector<uint32_t> keys;
  for (const auto& [k, p] : parts) keys.push_back(k);
  std::sort(keys.begin(), keys.end());  // deterministic order
  for (uint32_t k : keys) {
    TriMesh& p = parts[k];
    p.positions = m.positions;
    if (isClosed(p) && signedVolume(p) > 0) out.indices.insert(out.indices.end(), p.indices.begin(), p.indices.end());
  }
  return weld(out);  // drops the unused vertices
}

namespace {

// The soup's bounding box over the vertices its triangles use, in `lo`, `hi`; "" or the first
// vertex that is not a finite number (or beyond 1e30).
std::string soupBounds(const MeshSoup& soup, glm::dvec3& lo, glm::dvec3& hi) {
  lo = glm::dvec3(INFINITY);
  hi = glm::dvec3(-INFINITY);
  std::vector<bool> used(soup.positions.size(), false);
  for (uint32_t i : soup.indices) used[i] = true;
  for (size_t i = 0; i < soup.positions.size(); ++i) {
    if (!used[i]) continue;
    const glm::dvec3& p = soup.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        std::fabs(p.x) > 1e30 || std::fabs(p.y) > 1e30 || std::fabs(p.z) > 1e30)
      return "vertex " + std::to_string(i + 1) + " has a coordinate that is not a finite number (or beyond 1e30)";
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return "";
}

// The welded mesh's inside and volume into `out`: a closed one turned outward (its signed
// volume), an open one by the ray-parity vote (its sampled volume), each with its warning.
void orientAndMeasure(TriMesh& m, ImportedMesh& out) {
  out.closed = isClosed(m);
  if (out.closed) {
    double v = signedVolume(m);
    if (v < 0) {
      for (size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
      v = -v;
      out.warnings.push_back("the triangles faced inward: they were flipped");
    }
    out.volume = v;
  } else {
    out.volume = sampledVolume(m, false, 64);
    out.warnings.push_back("the mesh is not closed (an edge is not shared by exactly two triangles in opposite "
                           "directions): its inside is the ray-parity vote, its volume sampled");
  }
}

// Scales and centres the welded mesh again where welding changed its box: a triangle dropped
// for two equal corners (in the file, or once its corners round to one float) may have held
// the box's extreme vertex. `out`'s scale and file centre follow, so they still map the file.
void refitBox(TriMesh& m, double size, ImportedMesh& out) {
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const glm::vec3& p : m.positions) {
    lo = glm::min(lo, glm::dvec3(p));
    hi = glm::max(hi, glm::dvec3(p));
  }
  double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  glm::dvec3 centre = 0.5 * (lo + hi);
  double off = std::max({std::fabs(centre.x), std::fabs(centre.y), std::fabs(centre.z)});
  if (std::fabs(extent - size) <= 1e-6 * size && off <= 1e-6 * size) return;
  double s = size / extent;
  for (glm::vec3& p : m.positions) p = glm::vec3((glm::dvec3(p) - centre) * s);
  out.fileCentre += centre / out.scale;
  out.scale *= s;
}

}  // namespace

MeshImportResult importMesh(const uint8_t* data, size_t size, std::string_view fileName,
                            const MeshImportOptions& options) {
  MeshImportResult r;
  std::string file = printable(fileName.substr(0, 200));
  auto fail = [&](const std::string& e) {
    r.error = (file.empty() ? std::string("mesh") : file) + ": " + e;
    r.mesh = ImportedMesh{};
    return r;
  };
  if (std::string e = checkRange(kMeshSize.name, options.size, kMeshSize); !e.empty()) {
    r.error = e;
    return r;
  }
  if (size > options.maxBytes)
    return fail("the file is " + bytesText(size) + ", over the limit of " + bytesText(options.maxBytes));
  if (size == 0 || data == nullptr) return fail("the file is empty");
  std::string format = meshFormat(fileName, data, size);
  if (format.empty()) return fail("unknown mesh format (expected .stl, .obj, .gltf or .glb)");
  MeshSoup soup;
  if (std::string e = readMeshSoup(format, data, size, options.maxTriangles, soup); !e.empty()) return fail(e);
  r.mesh.format = format;
  r.mesh.warnings = soup.warnings;
  if (soup.indices.empty()) return fail("the file holds no triangles");
  if (soup.indices.size() / 3 > options.maxTriangles)
    return fail(tooManyTriangles(soup.indices.size() / 3, options.maxTriangles));
  glm::dvec3 lo, hi;
  if (std::string e = soupBounds(soup, lo, hi); !e.empty()) return fail(e);
  double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  if (!(extent > 0)) return fail("degenerate: all vertices are at one point");
  r.mesh.fileCentre = 0.5 * (lo + hi);
  r.mesh.scale = options.size / extent;
  TriMesh raw;
  raw.positions.reserve(soup.positions.size());
  for (const glm::dvec3& p : soup.positions)
    raw.positions.push_back(glm::vec3((p - r.mesh.fileCentre) * r.mesh.scale));
  raw.indices = std::move(soup.indices);
  TriMesh m = weld(raw);
  if (m.indices.empty()) return fail("degenerate: every triangle has two equal corners");
  refitBox(m, options.size, r.mesh);
  orientAndMeasure(m, r.mesh);
  double cube = options.size * options.size * options.size;
  if (!(r.mesh.volume > 1e-9 * cube))
    return fail("degenerate: the mesh encloses no volume (" + formatNumber(r.mesh.volume) + " m^3 at size " +
                formatNumber(options.size) + " m)");
  r.mesh.mesh = std::move(m);
  return r;
}

MeshImportResult importMeshFile(const std::string& path, const MeshImportOptions& options) {
  MeshImportResult r;
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) {
    r.error = printable(path) + ": cannot open the file";
    return r;
  }
  std::streamoff n = in.tellg();
  if (n < 0) {
    r.error = printable(path) + ": cannot read the file";
    return r;
  }
  if (static_cast<uint64_t>(n) > options.maxBytes) {
    r.error = printable(path) + ": the file is " + bytesText(static_cast<size_t>(n)) + ", over the limit of " +
              bytesText(options.maxBytes);
    return r;
  }
  std::vector<uint8_t> bytes(static_cast<size_t>(n));
  in.seekg(0);
  if (n > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), n)) {
    r.error = printable(path) + ": cannot read the file";
    return r;
  }
  return importMesh(bytes.data(), bytes.size(), path, options);
}

}  // namespace sumyeon