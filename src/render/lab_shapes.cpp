// The wave lab's solids and outlines (see lab_shapes.h).
#include "render/lab_shapes.h"

#include <algorithm>
#include <cmath>

#include "render/mesh_shapes.h"

namespace sumyeon {
namespace {

constexpr float kTwoPi = 6.28318531f;

std::vector<glm::vec2> circle(glm::vec2 c, float r, int segments = 40) {
  std::vector<glm::vec2> out;
  for (int i = 0; i < segments; ++i) {
    float a = kTwoPi * static_cast<float>(i) / static_cast<float>(segments);
    out.push_back(c + r * glm::vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

// The rectangle of half-width `half` about the segment a-b (from along u0 to u1 of it, 0..1).
std::vector<glm::vec2> band(glm::vec2 a, glm::vec2 b, float half, float u0 = 0.0f, float u1 = 1.0f) {
  glm::vec2 d = b - a, n = glm::normalize(glm::vec2(-d.y, d.x)) * half;
  glm::vec2 p = a + u0 * d, q = a + u1 * d;
  return {p - n, q - n, q + n, p + n};
}

// A biconvex lens on the x axis about c: aperture 2r, thickness w (wave_lab.cpp's shape).
std::vector<glm::vec2> lens(glm::vec2 c, float r, float w, int segments = 20) {
  float h = 0.5f * w, R = (r * r + h * h) / w, off = R - h, a = std::asin(std::min(1.0f, r / R));
  std::vector<glm::vec2> out;
  for (int side : {1, -1})  // the right arc's centre is on the left, and back
    for (int i = 0; i <= segments; ++i) {
      float t = -a + 2.0f * a * static_cast<float>(i) / static_cast<float>(segments);
      glm::vec2 centre = c - glm::vec2(side * off, 0.0f);
      out.push_back(centre + R * glm::vec2(side * std::cos(t), side * std::sin(t)));
    }
  return out;
}

std::vector<glm::vec2> mediumOutline(const LabItem& m) {
  glm::vec2 p0(m.x0, m.z0), p1(m.x1, m.z1), p2(m.x2, m.z2);
  switch (m.shape) {
    case MediumShape::Box: return {p0, {p1.x, p0.y}, p1, {p0.x, p1.y}};
    case MediumShape::Disc: return circle(p0, static_cast<float>(m.r));
    case MediumShape::Lens: return lens(p0, static_cast<float>(m.r), static_cast<float>(m.w));
    case MediumShape::Prism: return {p0, p1, p2};
    case MediumShape::Ramp: return {};
  }
  return {};
}

void addLoop(MeshData& m, const std::vector<glm::vec2>& loop, float y) {
  for (size_t i = 0; i < loop.size(); ++i) {
    glm::vec2 a = loop[i], b = loop[(i + 1) % loop.size()];
    m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
    m.positions.push_back({a.x, y, a.y});
    m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
    m.positions.push_back({b.x, y, b.y});
    m.normals.insert(m.normals.end(), {glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)});
  }
}

}  // namespace

MeshData makeExtrusion(const std::vector<glm::vec2>& poly, float y0, float y1) {
  MeshData m;
  // The winding made counter-clockwise seen from above (+y), so the normals point out.
  std::vector<glm::vec2> p = poly;
  float area = 0.0f;
  for (size_t i = 0; i < p.size(); ++i) area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
  if (area > 0.0f) std::reverse(p.begin(), p.end());  // x right, z toward the viewer: z-up maps flip
  auto vertex = [&](glm::vec2 q, float y, glm::vec3 n) {
    m.positions.push_back({q.x, y, q.y});
    m.normals.push_back(n);
    return static_cast<uint32_t>(m.positions.size() - 1);
  };
  for (float y : {y1, y0}) {  // top and bottom fans
    glm::vec3 n(0, y == y1 ? 1 : -1, 0);
    uint32_t first = static_cast<uint32_t>(m.positions.size());
    for (glm::vec2 q : p) vertex(q, y, n);
    for (uint32_t i = 1; i + 1 < p.size(); ++i) {
      if (y == y1) m.indices.insert(m.indices.end(), {first, first + i, first + i + 1});
      else m.indices.insert(m.indices.end(), {first, first + i + 1, first + i});
    }
  }
  for (size_t i = 0; i < p.size(); ++i) {  // the sides
    glm::vec2 a = p[i], b = p[(i + 1) % p.size()], d = b - a;
    glm::vec3 n = glm::normalize(glm::vec3(-d.y, 0.0f, d.x));
    uint32_t v0 = vertex(a, y0, n), v1 = vertex(b, y0, n), v2 = vertex(b, y1, n), v3 = vertex(a, y1, n);
    m.indices.insert(m.indices.end(), {v0, v2, v1, v0, v3, v2});
  }
  return m;
}

MeshData makeLabSolids(const std::vector<LabItem>& items, float spacing) {
  MeshData m;
  const float y0 = -kPoolDepth, y1 = kLabTop;
  for (const LabItem& it : items) {
    glm::vec2 a(it.x0, it.z0), b(it.x1, it.z1);
    float half = std::max(0.5f * static_cast<float>(it.t), static_cast<float>(kMinWallHalf) * spacing);
    switch (it.kind) {
      case LabKind::Wall: appendMesh(m, makeExtrusion(band(a, b, half), y0, y1)); break;
      case LabKind::Slits: {
        // The barrier's pieces between the gaps (wave_lab.cpp: centres d apart about the middle).
        float len = glm::length(b - a);
        std::vector<float> cuts{0.0f};
        for (int i = 0; i < it.n; ++i) {
          float c = 0.5f * len + (static_cast<float>(i) - 0.5f * static_cast<float>(it.n - 1)) * static_cast<float>(it.d);
          cuts.push_back(c - 0.5f * static_cast<float>(it.w));
          cuts.push_back(c + 0.5f * static_cast<float>(it.w));
        }
        cuts.push_back(len);
        for (size_t i = 0; i + 1 < cuts.size(); i += 2)
          if (cuts[i + 1] > cuts[i]) appendMesh(m, makeExtrusion(band(a, b, half, cuts[i] / len, cuts[i + 1] / len), y0, y1));
        break;
      }
      case LabKind::Block:
        appendMesh(m, makeBox({std::min(it.x0, it.x1), y0, std::min(it.z0, it.z1)},
                              {std::max(it.x0, it.x1), y1, std::max(it.z0, it.z1)}));
        break;
      case LabKind::Disc: appendMesh(m, makeExtrusion(circle(a, static_cast<float>(it.r)), y0, y1)); break;
      default: break;
    }
  }
  return m;
}

MeshData makeLabOutlines(const std::vector<LabItem>& items, float size, float y) {
  MeshData m;
  m.mode = GL_LINES;
  for (const LabItem& it : items) {
    if (it.kind != LabKind::Medium) continue;
    if (it.shape != MediumShape::Ramp) { addLoop(m, mediumOutline(it), y); continue; }
    // A ramp: its start and end lines, across the square (perpendicular to its segment).
    glm::vec2 a(it.x0, it.z0), b(it.x1, it.z1), d = glm::normalize(b - a), n(-d.y, d.x);
    float h = 0.5f * size;
    for (glm::vec2 p : {a, b}) {
      float lo = -1e9f, hi = 1e9f;  // p + u n inside the square
      for (int axis = 0; axis < 2; ++axis) {
        if (std::fabs(n[axis]) < 1e-6f) continue;
        float u0 = (-h - p[axis]) / n[axis], u1 = (h - p[axis]) / n[axis];
        lo = std::max(lo, std::min(u0, u1)), hi = std::min(hi, std::max(u0, u1));
      }
      if (lo >= hi) continue;
      for (float u : {lo, hi}) {
        m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
        m.positions.push_back({p.x + u * n.x, y, p.y + u * n.y});
        m.normals.push_back({0, 1, 0});
      }
    }
  }
  return m;
}

MeshData makeTheoryLines(const std::vector<TheoryLine>& lines, float y) {
  MeshData m;
  m.mode = GL_LINES;
  const double on = 0.4, period = 0.65;
  for (const TheoryLine& l : lines) {
    double len = std::hypot(l.x1 - l.x0, l.z1 - l.z0);
    for (double t = 0; t < len; t += period) {
      for (double u : {t, std::min(t + on, len)}) {
        double k = len > 0 ? u / len : 0;
        m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
        m.positions.push_back({static_cast<float>(l.x0 + k * (l.x1 - l.x0)), y, static_cast<float>(l.z0 + k * (l.z1 - l.z0))});
        m.normals.push_back({0, 1, 0});
      }
    }
  }
  return m;
}

}  // namespace sumyeon
