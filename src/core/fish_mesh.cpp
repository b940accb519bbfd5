// Procedural meshes of the core's bodies (see fish_mesh.h).
#include "core/fish_mesh.h"

#include <cmath>
#include <utility>

#include "core/det_math.h"

namespace sumyeon {
namespace {

constexpr int kRings = 11;     // along the body
constexpr int kSegments = 12;  // around it
constexpr float kHalfLength = 0.5f;

// Radius of the body at u in [0, 1] (0 = tail root, 1 = nose): a blunt head, a thin tail.
float bodyRadius(float u) {
  float s = static_cast<float>(det::sin(det::kPi * (0.15 + 0.85 * u)));
  return 0.13f * std::sqrt(s > 0.0f ? s : 0.0f) + 0.012f;
}

void addTriangle(Mesh& m, int a, int b, int c) {
  m.indices.push_back(static_cast<uint32_t>(a));
  m.indices.push_back(static_cast<uint32_t>(b));
  m.indices.push_back(static_cast<uint32_t>(c));
}

int addVertex(Mesh& m, glm::vec3 p, glm::vec3 n) {
  m.positions.push_back(p);
  m.normals.push_back(glm::normalize(n));
  return static_cast<int>(m.positions.size()) - 1;
}

void addBody(Mesh& m) {
  for (int i = 0; i <= kRings; ++i) {
    float u = static_cast<float>(i) / kRings;
    float x = -kHalfLength + u * 2.0f * kHalfLength, r = bodyRadius(u);
    for (int j = 0; j < kSegments; ++j) {
      double a = 2.0 * det::kPi * j / kSegments;
      float cy = static_cast<float>(det::cos(a)), cz = static_cast<float>(det::sin(a));
      // Laterally flattened like a real fish.
      addVertex(m, {x, r * cy, 0.7f * r * cz}, {0.0f, cy, cz / 0.7f});
    }
  }
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSegments; ++j) {
      int a = i * kSegments + j, b = i * kSegments + (j + 1) % kSegments;
      addTriangle(m, a, b, a + kSegments);
      addTriangle(m, b, b + kSegments, a + kSegments);
    }
  // Caps close the nose and the tail root.
  int tail = addVertex(m, {-kHalfLength - 0.01f, 0, 0}, {-1, 0, 0});
  int nose = addVertex(m, {kHalfLength + 0.03f, 0, 0}, {1, 0, 0});
  int last = kRings * kSegments;
  for (int j = 0; j < kSegments; ++j) {
    int j1 = (j + 1) % kSegments;
    addTriangle(m, tail, j1, j);
    addTriangle(m, nose, last + j, last + j1);
  }
}

void addTail(Mesh& m) {
  // A forked caudal fin in the vertical plane, both faces.
  glm::vec3 root(-kHalfLength, 0, 0), top(-0.78f, 0.2f, 0), notch(-0.68f, 0, 0),
      bottom(-0.78f, -0.2f, 0), dorsal0(-0.05f, 0.12f, 0), dorsalTip(-0.16f, 0.24f, 0),
      dorsal1(-0.25f, 0.1f, 0);
  for (float side : {1.0f, -1.0f}) {
    glm::vec3 n(0, 0, side);
    int a = addVertex(m, root, n), b = addVertex(m, top, n), c = addVertex(m, notch, n),
        d = addVertex(m, bottom, n);
    int e = addVertex(m, dorsal0, n), f = addVertex(m, dorsalTip, n), g = addVertex(m, dorsal1, n);
    if (side > 0) {
      addTriangle(m, a, b, c); addTriangle(m, a, c, d); addTriangle(m, e, f, g);
    } else {
      addTriangle(m, a, c, b); addTriangle(m, a, d, c); addTriangle(m, e, g, f);
    }
  }
}

}  // namespace

Mesh makeFishMesh() {
  Mesh m;
  addBody(m);
  addTail(m);
  return m;
}

Mesh makeSphereMesh(int rings, int segments) {
  Mesh m;
  for (int i = 0; i <= rings; ++i) {
    double theta = det::kPi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      double phi = 2.0 * det::kPi * j / segments;
      glm::vec3 p(static_cast<float>(det::sin(theta) * det::cos(phi)),
                  static_cast<float>(det::cos(theta)),
                  static_cast<float>(det::sin(theta) * det::sin(phi)));
      addVertex(m, p, p);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      int a = i * (segments + 1) + j, b = a + segments + 1;
      addTriangle(m, a, b, a + 1);
      addTriangle(m, a + 1, b, b + 1);
    }
  return m;
}

Mesh makeEllipsoidMesh(glm::vec3 centre, glm::vec3 radii, int rings, int segments) {
  Mesh m = makeSphereMesh(rings, segments);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    glm::vec3 p = m.positions[i];
    m.positions[i] = centre + p * radii;
    m.normals[i] = glm::normalize(p / radii);
  }
  return m;
}

Mesh makeCylinderMesh(glm::vec3 base, float radius, float height, int segments) {
  Mesh m;
  for (int j = 0; j < segments; ++j) {
    double a = 2.0 * det::kPi * j / segments;
    glm::vec3 d(static_cast<float>(det::cos(a)), 0.0f, static_cast<float>(det::sin(a)));
    addVertex(m, base + radius * d, d);
    addVertex(m, base + radius * d + glm::vec3(0.0f, height, 0.0f), d);
  }
  for (int j = 0; j < segments; ++j) {
    int a = 2 * j, b = 2 * ((j + 1) % segments);
    addTriangle(m, a, a + 1, b);
    addTriangle(m, b, a + 1, b + 1);
  }
  for (int cap = 0; cap < 2; ++cap) {
    glm::vec3 n(0.0f, cap ? 1.0f : -1.0f, 0.0f);
    int c = addVertex(m, base + glm::vec3(0.0f, cap ? height : 0.0f, 0.0f), n);
    int first = static_cast<int>(m.positions.size());
    for (int j = 0; j < segments; ++j) addVertex(m, m.positions[static_cast<size_t>(2 * j + cap)], n);
    for (int j = 0; j < segments; ++j) {
      int a = first + j, b = first + (j + 1) % segments;
      if (cap) addTriangle(m, c, b, a); else addTriangle(m, c, a, b);
    }
  }
  return m;
}

Mesh makeBoxMesh(glm::vec3 centre, glm::vec3 half) {
  Mesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (float side : {-1.0f, 1.0f}) {
      glm::vec3 n(0.0f);
      n[axis] = side;
      glm::vec3 u(0.0f), v(0.0f);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      int first = static_cast<int>(m.positions.size());
      for (auto [a, b] : {std::pair<float, float>{-1, -1}, {1, -1}, {1, 1}, {-1, 1}})
        addVertex(m, centre + half * (n + a * u + b * v), n);
      if (side > 0) { addTriangle(m, first, first + 1, first + 2); addTriangle(m, first, first + 2, first + 3); }
      else { addTriangle(m, first, first + 2, first + 1); addTriangle(m, first, first + 3, first + 2); }
    }
  return m;
}

}  // namespace sumyeon
