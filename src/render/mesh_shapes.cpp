// Shapes for the renderer (see mesh_shapes.h).
#include "render/mesh_shapes.h"

#include <algorithm>
#include <cmath>

namespace sumyeon {
namespace {

constexpr float kTwoPi = 6.28318531f;

// One quad from four corners in counter-clockwise order seen from the side `normal` faces.
void addQuad(MeshData& m, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 normal) {
  uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (const glm::vec3& p : {a, b, c, d}) {
    m.positions.push_back(p);
    m.normals.push_back(normal);
  }
  m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void addCircle(MeshData& m, int segments, glm::vec3 u, glm::vec3 v) {
  uint32_t base = static_cast<uint32_t>(m.positions.size());
  for (int i = 0; i < segments; ++i) {
    float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    m.positions.push_back(std::cos(a) * u + std::sin(a) * v);
    m.normals.push_back(glm::vec3(0, 1, 0));
    m.indices.push_back(base + static_cast<uint32_t>(i));
    m.indices.push_back(base + static_cast<uint32_t>((i + 1) % segments));
  }
  m.mode = GL_LINES;
}

}  // namespace

void appendMesh(MeshData& to, const MeshData& from) {
  uint32_t base = static_cast<uint32_t>(to.positions.size());
  to.positions.insert(to.positions.end(), from.positions.begin(), from.positions.end());
  to.normals.insert(to.normals.end(), from.normals.begin(), from.normals.end());
  for (uint32_t i : from.indices) to.indices.push_back(base + i);
}

MeshData makeBox(const glm::vec3& lo, const glm::vec3& hi) {
  MeshData m;
  glm::vec3 p[8];
  for (int i = 0; i < 8; ++i) p[i] = {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z};
  addQuad(m, p[2], p[6], p[7], p[3], {0, 1, 0});   // top
  addQuad(m, p[0], p[1], p[5], p[4], {0, -1, 0});  // bottom
  addQuad(m, p[1], p[3], p[7], p[5], {1, 0, 0});
  addQuad(m, p[0], p[4], p[6], p[2], {-1, 0, 0});
  addQuad(m, p[4], p[5], p[7], p[6], {0, 0, 1});
  addQuad(m, p[0], p[2], p[3], p[1], {0, 0, -1});
  return m;
}

MeshData makeCylinder(float r0, float r1, float length, int segments) {
  MeshData m;
  float slope = (r0 - r1) / length;
  for (int i = 0; i <= segments; ++i) {
    float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    glm::vec3 radial(std::cos(a), std::sin(a), 0.0f);
    glm::vec3 normal = glm::normalize(radial + glm::vec3(0, 0, slope));
    m.positions.push_back(radial * r0);
    m.positions.push_back(radial * r1 + glm::vec3(0, 0, length));
    m.normals.insert(m.normals.end(), {normal, normal});
  }
  for (uint32_t i = 0; i < static_cast<uint32_t>(segments); ++i) {
    uint32_t a = 2 * i, b = a + 1, c = a + 2, d = a + 3;
    m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
  }
  for (int end = 0; end < 2; ++end) {
    float z = end ? length : 0.0f, r = end ? r1 : r0;
    glm::vec3 normal(0, 0, end ? 1.0f : -1.0f);
    uint32_t centre = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back({0, 0, z});
    m.normals.push_back(normal);
    for (int i = 0; i <= segments; ++i) {
      float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
      m.positions.push_back({std::cos(a) * r, std::sin(a) * r, z});
      m.normals.push_back(normal);
    }
    for (uint32_t i = 0; i < static_cast<uint32_t>(segments); ++i)
      if (end) m.indices.insert(m.indices.end(), {centre, centre + 1 + i, centre + 2 + i});
      else m.indices.insert(m.indices.end(), {centre, centre + 2 + i, centre + 1 + i});
  }
  return m;
}

MeshData makeGrid(int cells) {
  // NOTE: the order is for a software rasteriser's vertex cache (tests/web/bench/README.md,
  // Where a frame's time goes): SwiftShader keeps a vertex's result in a 64-entry direct-mapped cache
  // (slot = index mod 64) within a batch of 128 triangles. Row-major 256-vertex rows put a
  // vertex and the one below it in the same slot, so nearly every index was shaded again.
  // Here rows are kPitch apart (32 mod 64: two neighbouring rows never share a slot; the
  // padding vertices are never drawn), and the quads go in 8 x 8 patches of 128 triangles,
  // the full patches first so each fills one batch. The same triangles, each wound as before.
  constexpr uint32_t kPatch = 8;
  uint32_t side = static_cast<uint32_t>(cells) + 1;
  uint32_t pitch = side + (32u + 64u - side % 64u) % 64u;
  if (side <= 32) pitch = side;  // a small grid fits the cache anyway
  MeshData m;
  m.positions.assign(static_cast<size_t>(pitch) * side, glm::vec3(0.0f));
  for (uint32_t row = 0; row < side; ++row)
    for (uint32_t col = 0; col < side; ++col)
      m.positions[row * pitch + col] = {static_cast<float>(col) / cells, 0.0f, static_cast<float>(row) / cells};
  m.indices.reserve(static_cast<size_t>(cells) * cells * 6);
  uint32_t n = static_cast<uint32_t>(cells);
  auto patch = [&](uint32_t r0, uint32_t c0) {
    for (uint32_t row = r0; row < std::min(n, r0 + kPatch); ++row)
      for (uint32_t col = c0; col < std::min(n, c0 + kPatch); ++col) {
        uint32_t a = row * pitch + col, b = a + 1, c = a + pitch, d = c + 1;
        m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
      }
  };
  uint32_t full = n / kPatch * kPatch;
  for (uint32_t r0 = 0; r0 < full; r0 += kPatch)
    for (uint32_t c0 = 0; c0 < full; c0 += kPatch) patch(r0, c0);
  if (full < n) {
    for (uint32_t r0 = 0; r0 < full; r0 += kPatch) patch(r0, full);  // the last column of patches
    for (uint32_t c0 = 0; c0 < n; c0 += kPatch) patch(full, c0);     // the last row
  }
  return m;
}

MeshData makePool(float size) {
  MeshData m;
  float h = 0.5f * size, far = 6.0f * size, y = kDeckHeight, floor = -kPoolDepth;
  glm::vec3 up(0, 1, 0);
  // The deck: four slabs around the hole.
  addQuad(m, {-far, y, -far}, {-far, y, -h}, {far, y, -h}, {far, y, -far}, up);
  addQuad(m, {-far, y, h}, {-far, y, far}, {far, y, far}, {far, y, h}, up);
  addQuad(m, {-far, y, -h}, {-far, y, h}, {-h, y, h}, {-h, y, -h}, up);
  addQuad(m, {h, y, -h}, {h, y, h}, {far, y, h}, {far, y, -h}, up);
  // The pool's inner walls, facing the water.
  addQuad(m, {-h, floor, -h}, {-h, y, -h}, {h, y, -h}, {h, floor, -h}, {0, 0, 1});
  addQuad(m, {h, floor, h}, {h, y, h}, {-h, y, h}, {-h, floor, h}, {0, 0, -1});
  addQuad(m, {-h, floor, h}, {-h, y, h}, {-h, y, -h}, {-h, floor, -h}, {1, 0, 0});
  addQuad(m, {h, floor, -h}, {h, y, -h}, {h, y, h}, {h, floor, h}, {-1, 0, 0});
  // The cannon's platform, flush with the south wall.
  appendMesh(m, makeBox({-1.4f, y - 0.01f, -h - 2.6f}, {1.4f, kPlatformHeight, -h}));
  return m;
}

MeshData makePoolInterior(float size, float inset) {
  MeshData m;
  float h = 0.5f * size - inset, floor = -kPoolDepth + inset, y = 0.0f;
  addQuad(m, {-h, floor, -h}, {-h, floor, h}, {h, floor, h}, {h, floor, -h}, {0, 1, 0});
  addQuad(m, {-h, floor, -h}, {-h, y, -h}, {h, y, -h}, {h, floor, -h}, {0, 0, 1});
  addQuad(m, {h, floor, h}, {h, y, h}, {-h, y, h}, {-h, floor, h}, {0, 0, -1});
  addQuad(m, {-h, floor, h}, {-h, y, h}, {-h, y, -h}, {-h, floor, -h}, {1, 0, 0});
  addQuad(m, {h, floor, -h}, {h, y, -h}, {h, y, h}, {h, floor, h}, {-1, 0, 0});
  return m;
}

MeshData makeWireSphere(int segments) {
  MeshData m;
  addCircle(m, segments, {1, 0, 0}, {0, 1, 0});
  addCircle(m, segments, {0, 1, 0}, {0, 0, 1});
  addCircle(m, segments, {0, 0, 1}, {1, 0, 0});
  return m;
}

MeshData makeRing(int segments) {
  MeshData m;
  addCircle(m, segments, {1, 0, 0}, {0, 0, 1});
  return m;
}

}  // namespace sumyeon
