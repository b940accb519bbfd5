// Test meshes with closed-form volumes (box, octahedron, UV sphere, capsule) and writers for
// the formats the importer reads (ASCII and binary STL, OBJ, glTF with a base64 buffer, GLB).
// The writers follow the format specifications directly; they share no code with the importer.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/mesh_import.h"
#include "core/sphere_fit.h"

namespace sumyeon::test {

constexpr double kPi = 3.14159265358979323846;

inline void tri(TriMesh& m, uint32_t a, uint32_t b, uint32_t c) { m.indices.insert(m.indices.end(), {a, b, c}); }

// An a x b x c box centred at the origin, outward triangles.
inline TriMesh box(float a, float b, float c) {
  TriMesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({(i & 1 ? 0.5f : -0.5f) * a, (i & 2 ? 0.5f : -0.5f) * b, (i & 4 ? 0.5f : -0.5f) * c});
  // Faces as quads (outward, counter-clockwise seen from outside).
  const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    tri(m, f[0], f[1], f[2]);
    tri(m, f[0], f[2], f[3]);
  }
  return m;
}

// The octahedron |x| + |y| + |z| <= r: volume 4/3 r^3.
inline TriMesh octahedron(float r) {
  TriMesh m;
  m.positions = {{r, 0, 0}, {-r, 0, 0}, {0, r, 0}, {0, -r, 0}, {0, 0, r}, {0, 0, -r}};
  for (int sx = 0; sx < 2; ++sx)
    for (int sy = 0; sy < 2; ++sy)
      for (int sz = 0; sz < 2; ++sz) {
        uint32_t a = static_cast<uint32_t>(sx), b = static_cast<uint32_t>(2 + sy), c = static_cast<uint32_t>(4 + sz);
        // Outward when the octant's sign product is positive, else reversed.
        if ((sx + sy + sz) % 2 == 0) tri(m, a, b, c); else tri(m, a, c, b);
      }
  return m;
}

// A body of revolution about x: rings of `segments` vertices at (x_i, radius_i), closed by the
// two end points (radius 0 there); outward. Its volume is the sum of the frusta between rings
// of the regular polygons: h/3 (A1 + A2 + sqrt(A1 A2)), A = segments/2 r^2 sin(2 pi/segments).
struct Profile {
  std::vector<double> x, r;  // r[0] = r[last] = 0 (the tips)
};

inline TriMesh revolve(const Profile& p, int segments) {
  TriMesh m;
  size_t n = p.x.size();
  m.positions.push_back({static_cast<float>(p.x[0]), 0, 0});
  for (size_t i = 1; i + 1 < n; ++i)
    for (int j = 0; j < segments; ++j) {
      double a = 2 * kPi * j / segments;
      m.positions.push_back({static_cast<float>(p.x[i]), static_cast<float>(p.r[i] * std::cos(a)),
                             static_cast<float>(p.r[i] * std::sin(a))});
    }
  uint32_t tip = static_cast<uint32_t>(m.positions.size());
  m.positions.push_back({static_cast<float>(p.x[n - 1]), 0, 0});
  auto ring = [&](size_t i, int j) { return static_cast<uint32_t>(1 + (i - 1) * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) tri(m, 0, ring(1, j + 1), ring(1, j));
  for (size_t i = 1; i + 2 < n; ++i)
    for (int j = 0; j < segments; ++j) {
      tri(m, ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
      tri(m, ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
    }
  for (int j = 0; j < segments; ++j) tri(m, tip, ring(n - 2, j), ring(n - 2, j + 1));
  return m;
}

inline double revolvedVolume(const Profile& p, int segments) {
  // With float positions as written (the mesh is float): recompute from the rounded values.
  double k = 0.5 * segments * std::sin(2 * kPi / segments), v = 0;
  for (size_t i = 0; i + 1 < p.x.size(); ++i) {
    double a1 = k * p.r[i] * p.r[i], a2 = k * p.r[i + 1] * p.r[i + 1];
    v += std::fabs(p.x[i + 1] - p.x[i]) / 3 * (a1 + a2 + std::sqrt(a1 * a2));
  }
  return v;
}

// A sphere of radius R: `rings` latitude bands, vertices exactly at distance R.
inline Profile sphereProfile(double R, int rings) {
  Profile p;
  for (int i = 0; i <= rings; ++i) {
    double t = kPi * (rings - i) / rings;
    p.x.push_back(R * std::cos(t));
    p.r.push_back(i == 0 || i == rings ? 0.0 : R * std::sin(t));
  }
  return p;
}

// A capsule along x: cylinder of radius r from -L/2 to L/2, hemispherical caps.
inline Profile capsuleProfile(double r, double L, int capRings) {
  Profile p;
  for (int i = 0; i <= capRings; ++i) {
    double t = 0.5 * kPi * (capRings - i) / capRings;  // pi/2 .. 0
    p.x.push_back(-0.5 * L - r * std::sin(t));
    p.r.push_back(i == 0 ? 0.0 : r * std::cos(t));
  }
  for (int i = capRings; i >= 0; --i) {
    double t = 0.5 * kPi * (capRings - i) / capRings;
    p.x.push_back(0.5 * L + r * std::sin(t));
    p.r.push_back(i == 0 ? 0.0 : r * std::cos(t));
  }
  return p;
}

// ---- writers ----

inline std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

inline std::string asciiStl(const TriMesh& m) {
  std::ostringstream o;
  o.precision(9);
  o << "solid test\n";
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    o << "  facet normal 0 0 0\n    outer loop\n";
    for (int k = 0; k < 3; ++k) {
      glm::vec3 p = m.positions[m.indices[t + static_cast<size_t>(k)]];
      o << "      vertex " << p.x << " " << p.y << " " << p.z << "\n";
    }
    o << "    endloop\n  endfacet\n";
  }
  o << "endsolid test\n";
  return o.str();
}

inline void put32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
inline void putF(std::vector<uint8_t>& out, float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  put32(out, u);
}

inline std::vector<uint8_t> binaryStl(const TriMesh& m) {
  std::vector<uint8_t> out(80, ' ');
  put32(out, static_cast<uint32_t>(m.indices.size() / 3));
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) putF(out, 0.0f);
    for (int k = 0; k < 3; ++k) {
      glm::vec3 p = m.positions[m.indices[t + static_cast<size_t>(k)]];
      putF(out, p.x); putF(out, p.y); putF(out, p.z);
    }
    out.push_back(0); out.push_back(0);
  }
  return out;
}

inline std::string obj(const TriMesh& m) {
  std::ostringstream o;
  o.precision(9);
  o << "# test\no shape\n";
  for (const glm::vec3& p : m.positions) o << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (size_t t = 0; t < m.indices.size(); t += 3)
    o << "f " << m.indices[t] + 1 << " " << m.indices[t + 1] + 1 << " " << m.indices[t + 2] + 1 << "\n";
  return o.str();
}

inline std::string base64(const std::vector<uint8_t>& d) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < d.size(); i += 3) {
    uint32_t v = static_cast<uint32_t>(d[i]) << 16 | (i + 1 < d.size() ? d[i + 1] << 8 : 0) | (i + 2 < d.size() ? d[i + 2] : 0);
    out += k[v >> 18 & 63];
    out += k[v >> 12 & 63];
    out += i + 1 < d.size() ? k[v >> 6 & 63] : '=';
    out += i + 2 < d.size() ? k[v & 63] : '=';
  }
  return out;
}

// The mesh's binary buffer: positions (float VEC3), then indices (uint32).
inline std::vector<uint8_t> gltfBuffer(const TriMesh& m) {
  std::vector<uint8_t> b;
  for (const glm::vec3& p : m.positions) { putF(b, p.x); putF(b, p.y); putF(b, p.z); }
  for (uint32_t i : m.indices) put32(b, i);
  return b;
}

// The glTF JSON; `uri` empty for GLB (the buffer is the BIN chunk). `node` is extra JSON for
// the node ("\"translation\": [1,2,3]", ...).
inline std::string gltfJson(const TriMesh& m, const std::string& uri, const std::string& node = "") {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const glm::vec3& p : m.positions) { lo = glm::min(lo, p); hi = glm::max(hi, p); }
  size_t posBytes = m.positions.size() * 12, idxBytes = m.indices.size() * 4;
  std::ostringstream o;
  o.precision(9);
  o << "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [0]}],"
    << "\"nodes\": [{\"mesh\": 0" << (node.empty() ? "" : ", " + node) << "}],"
    << "\"meshes\": [{\"primitives\": [{\"attributes\": {\"POSITION\": 0}, \"indices\": 1, \"mode\": 4}]}],"
    << "\"buffers\": [{\"byteLength\": " << posBytes + idxBytes << (uri.empty() ? "" : ", \"uri\": \"" + uri + "\"") << "}],"
    << "\"bufferViews\": [{\"buffer\": 0, \"byteOffset\": 0, \"byteLength\": " << posBytes << "},"
    << "{\"buffer\": 0, \"byteOffset\": " << posBytes << ", \"byteLength\": " << idxBytes << "}],"
    << "\"accessors\": [{\"bufferView\": 0, \"componentType\": 5126, \"count\": " << m.positions.size()
    << ", \"type\": \"VEC3\", \"min\": [" << lo.x << "," << lo.y << "," << lo.z << "], \"max\": [" << hi.x << ","
    << hi.y << "," << hi.z << "]},"
    << "{\"bufferView\": 1, \"componentType\": 5125, \"count\": " << m.indices.size() << ", \"type\": \"SCALAR\"}]}";
  return o.str();
}

inline std::string gltf(const TriMesh& m, const std::string& node = "") {
  return gltfJson(m, "data:application/octet-stream;base64," + base64(gltfBuffer(m)), node);
}

inline std::vector<uint8_t> glb(const TriMesh& m, const std::string& node = "") {
  std::string json = gltfJson(m, "", node);
  while (json.size() % 4) json += ' ';
  std::vector<uint8_t> bin = gltfBuffer(m);
  while (bin.size() % 4) bin.push_back(0);
  std::vector<uint8_t> out;
  put32(out, 0x46546C67);  // "glTF"
  put32(out, 2);
  put32(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  put32(out, static_cast<uint32_t>(json.size()));
  put32(out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  put32(out, static_cast<uint32_t>(bin.size()));
  put32(out, 0x004E4942);  // "BIN\0"
  out.insert(out.end(), bin.begin(), bin.end());
  return out;
}

// The spheres `method` fits to `m` (count, voxel resolution), expecting it to succeed.
inline SphereFit fitWith(const TriMesh& m, int count, const char* method, int resolution = 64) {
  SphereFitOptions o;
  o.count = count;
  o.method = method;
  o.resolution = resolution;
  SphereFit f = fitSpheres(m, o);
  EXPECT_TRUE(f.ok()) << f.error;
  return f;
}

}  // namespace sumyeon::test
