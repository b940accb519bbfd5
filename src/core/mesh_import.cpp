// Mesh import (see mesh_import.h): the format readers, then one common clean-up.
#include "core/mesh_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <unordered_map>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>

#include "core/sphere_fit.h"

namespace sumyeon {
namespace {

const ParamSpec kMeshSize{ParamId::Count, "meshSize", "mesh-size", "m", 1, 0.01, 100, false, nullptr,
                          "an imported mesh's largest extent after scaling"};

std::string bytesText(size_t n) {
  if (n >= (1u << 20) && n % (1u << 20) == 0) return std::to_string(n >> 20) + " MiB";
  return std::to_string(n) + " bytes";
}

// A library's message as one printable line (their messages end in, or hold, newlines).
std::string oneLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r' || t.back() == ' ')) t.pop_back();
  std::string out;
  for (char c : t) out += c == '\n' ? std::string("; ") : std::string(1, c);
  out = printable(out);
  if (out.size() > 300) out = out.substr(0, 300) + "...";
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool startsWithWord(const uint8_t* d, size_t n, const char* word) {
  size_t i = 0;
  while (i < n && std::isspace(d[i])) ++i;
  size_t w = std::strlen(word);
  return n - i >= w && std::memcmp(d + i, word, w) == 0;
}

uint32_t readU32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
         static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24;
}

float readF32(const uint8_t* p) {
  uint32_t u = readU32(p);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

bool binaryStlSize(const uint8_t* d, size_t n) {
  return n >= 84 && (n - 84) / 50 == readU32(d + 80) && (n - 84) % 50 == 0;
}

// The raw triangles a reader produces (positions as the file has them, as doubles).
struct Soup {
  std::vector<glm::dvec3> positions;
  std::vector<uint32_t> indices;
  std::vector<std::string> warnings;
};

std::string tooMany(size_t n, size_t limit) {
  return "too many triangles: " + std::to_string(n) + " (the limit is " + std::to_string(limit) + ")";
}

std::string readBinaryStl(const uint8_t* d, size_t maxTriangles, Soup& out) {
  size_t count = readU32(d + 80);
  if (count > maxTriangles) return tooMany(count, maxTriangles);
  out.positions.reserve(count * 3);
  for (size_t t = 0; t < count; ++t) {
    const uint8_t* p = d + 84 + 50 * t + 12;  // after the normal
    for (int v = 0; v < 3; ++v) {
      out.positions.push_back({readF32(p + 12 * v), readF32(p + 12 * v + 4), readF32(p + 12 * v + 8)});
      out.indices.push_back(static_cast<uint32_t>(out.indices.size()));
    }
  }
  return "";
}

std::string readAsciiStl(const uint8_t* d, size_t n, size_t maxTriangles, Soup& out) {
  std::string text(reinterpret_cast<const char*>(d), n);  // NUL-terminated for strtod
  size_t line = 1, pos = 0, inFacet = 0;
  auto word = [&](std::string& w) {
    while (pos < text.size() && std::isspace(static_cast<unsigned char>(text[pos])))
      line += text[pos++] == '\n';
    size_t b = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
    w = text.substr(b, pos - b);
    return !w.empty();
  };
  std::string w;
  while (word(w)) {
    if (w == "facet") inFacet = 0;
    else if (w == "vertex") {
      glm::dvec3 v;
      for (int k = 0; k < 3; ++k) {
        std::string num;
        char* end = nullptr;
        if (!word(num) || (v[k] = std::strtod(num.c_str(), &end), *end != '\0'))
          return "STL line " + std::to_string(line) + ": a vertex needs three numbers, got '" +
                 printable(num.substr(0, 40)) + "'";
      }
      if (++inFacet > 3) return "STL line " + std::to_string(line) + ": a facet has more than three vertices";
      out.positions.push_back(v);
      out.indices.push_back(static_cast<uint32_t>(out.indices.size()));
      if (out.indices.size() / 3 > maxTriangles) return tooMany(out.indices.size() / 3, maxTriangles);
    } else if (w == "endfacet" && inFacet != 3)
      return "STL line " + std::to_string(line) + ": a facet has " + std::to_string(inFacet) +
             " vertices, not three";
  }
  if (out.indices.size() % 3) return "STL: the last facet is incomplete";
  return "";
}

// tinyobjloader reads a coordinate it cannot parse ("inf", "nan", "0x10", "1.0abc", a missing
// one) as 0 or as its leading digits, silently: each vertex line's three coordinates are
// checked here first, as decimal numbers (sign, digits, fraction, exponent) that are finite.
std::string checkObjVertices(const char* d, size_t n) {
  auto decimal = [](const std::string& w) {
    size_t i = 0, digits = 0;
    if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
    for (; i < w.size() && std::isdigit(static_cast<unsigned char>(w[i])); ++i) ++digits;
    if (i < w.size() && w[i] == '.')
      for (++i; i < w.size() && std::isdigit(static_cast<unsigned char>(w[i])); ++i) ++digits;
    if (digits == 0) return false;
    if (i < w.size() && (w[i] == 'e' || w[i] == 'E')) {
      ++i;
      if (i < w.size() && (w[i] == '+' || w[i] == '-')) ++i;
      size_t e = 0;
      for (; i < w.size() && std::isdigit(static_cast<unsigned char>(w[i])); ++i) ++e;
      if (e == 0) return false;
    }
    return i == w.size();
  };
  size_t line = 0, vertex = 0;
  for (size_t pos = 0; pos < n; ++line) {
    size_t end = pos;
    while (end < n && d[end] != '\n') ++end;
    std::string text(d + pos, end - pos);
    pos = end + 1;
    size_t i = text.find_first_not_of(" \t");
    if (i == std::string::npos || i + 1 >= text.size() || text[i] != 'v' || (text[i + 1] != ' ' && text[i + 1] != '\t'))
      continue;
    ++vertex;
    std::istringstream words(text.substr(i + 2));
    for (int k = 0; k < 3; ++k) {
      std::string w;
      words >> w;
      if (!decimal(w)) {
        char* stop = nullptr;
        double v = w.empty() ? 0.0 : std::strtod(w.c_str(), &stop);
        if (!w.empty() && *stop == '\0' && !std::isfinite(v))
          return "vertex " + std::to_string(vertex) + " has a coordinate that is not a finite number ('" +
                 printable(w.substr(0, 40)) + "', OBJ line " + std::to_string(line + 1) + ")";
        return "OBJ line " + std::to_string(line + 1) + ": a vertex needs three numbers, got '" +
               printable(w.substr(0, 40)) + "'";
      }
      if (!std::isfinite(std::strtod(w.c_str(), nullptr)))
        return "vertex " + std::to_string(vertex) + " has a coordinate that is not a finite number ('" +
               printable(w.substr(0, 40)) + "', OBJ line " + std::to_string(line + 1) + ")";
    }
  }
  return "";
}

std::string readObj(const uint8_t* d, size_t n, size_t maxTriangles, Soup& out) {
  if (std::string e = checkObjVertices(reinterpret_cast<const char*>(d), n); !e.empty()) return e;
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;
  // No .mtl: materials are not needed, and no file is opened.
  if (!reader.ParseFromString(std::string(reinterpret_cast<const char*>(d), n), "", config))
    return "OBJ: " + oneLine(reader.Error().empty() ? "tinyobjloader failed" : reader.Error());
  const tinyobj::attrib_t& a = reader.GetAttrib();
  size_t nv = a.vertices.size() / 3;
  for (size_t i = 0; i < nv; ++i)
    out.positions.push_back({a.vertices[3 * i], a.vertices[3 * i + 1], a.vertices[3 * i + 2]});
  for (const tinyobj::shape_t& s : reader.GetShapes()) {
    size_t offset = 0;
    for (size_t f = 0; f < s.mesh.num_face_vertices.size(); ++f) {
      size_t fv = s.mesh.num_face_vertices[f];
      if (fv == 3) {
        for (size_t k = 0; k < 3; ++k) {
          int vi = s.mesh.indices[offset + k].vertex_index;
          // A negative (relative) index that reaches before the first vertex comes back < 0.
          if (vi < 0)
            return "OBJ: face " + std::to_string(f + 1) + " of '" + printable(s.name) +
                   "' uses a relative index that reaches before the first vertex (of " + std::to_string(nv) + ")";
          if (static_cast<size_t>(vi) >= nv)
            return "OBJ: face " + std::to_string(f + 1) + " of '" + printable(s.name) +
                   "' uses vertex " + std::to_string(vi + 1) + " of " + std::to_string(nv);
          out.indices.push_back(static_cast<uint32_t>(vi));
        }
        if (out.indices.size() / 3 > maxTriangles) return tooMany(out.indices.size() / 3, maxTriangles);
      }
      offset += fv;
    }
  }
  // Material warnings are expected (no .mtl is read); others are passed on.
  std::string warn = reader.Warning();
  size_t pos = 0;
  while (pos < warn.size()) {
    size_t e = warn.find('\n', pos);
    if (e == std::string::npos) e = warn.size();
    std::string line = warn.substr(pos, e - pos);
    if (!line.empty() && line.find("aterial") == std::string::npos) out.warnings.push_back("OBJ: " + oneLine(line));
    pos = e + 1;
  }
  return "";
}

bool ignoreImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                 const unsigned char*, int, void*) {
  return true;  // images are not needed for a body
}

// One accessor's element i as doubles (float, or an integer type for indices).
struct AccessorView {
  const uint8_t* base = nullptr;
  size_t stride = 0, count = 0;
  int componentType = 0, components = 0;
  double get(size_t i, int c) const {
    const uint8_t* p = base + i * stride;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p + 4 * c, 4); return f; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[c];
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p + 2 * c, 2); return v; }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p + 4 * c, 4); return v; }
      default: return 0;
    }
  }
};

std::string viewAccessor(const tinygltf::Model& m, int index, const char* what, AccessorView& v) {
  std::string name = std::string("glTF: ") + what + " accessor " + std::to_string(index);
  if (index < 0 || static_cast<size_t>(index) >= m.accessors.size()) return name + " does not exist";
  const tinygltf::Accessor& a = m.accessors[static_cast<size_t>(index)];
  if (a.sparse.isSparse) return name + " is sparse (not supported)";
  if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= m.bufferViews.size())
    return name + " has no buffer view";
  const tinygltf::BufferView& bv = m.bufferViews[static_cast<size_t>(a.bufferView)];
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= m.buffers.size()) return name + " has no buffer";
  const std::vector<unsigned char>& data = m.buffers[static_cast<size_t>(bv.buffer)].data;
  int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  int comps = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  if (size <= 0 || comps <= 0) return name + " has an unknown type";
  size_t elem = static_cast<size_t>(size) * static_cast<size_t>(comps);
  size_t stride = bv.byteStride ? bv.byteStride : elem;
  if (stride < elem) return name + ": its stride is smaller than its element";
  if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
    return name + ": its buffer view lies outside its buffer";
  if (a.byteOffset > bv.byteLength) return name + ": its offset lies outside its buffer view";
  size_t avail = bv.byteLength - a.byteOffset;
  if (a.count > 0 && (avail < elem || (a.count - 1) > (avail - elem) / stride))
    return name + ": its " + std::to_string(a.count) + " elements lie outside its buffer view";
  v.base = data.data() + bv.byteOffset + a.byteOffset;
  v.stride = stride;
  v.count = a.count;
  v.componentType = a.componentType;
  v.components = comps;
  return "";
}

glm::dmat4 nodeMatrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = n.matrix[static_cast<size_t>(4 * c + r)];
    return m;
  }
  glm::dmat4 t(1.0), r(1.0), s(1.0);
  if (n.translation.size() == 3) t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
  if (n.rotation.size() == 4) {
    double x = n.rotation[0], y = n.rotation[1], z = n.rotation[2], w = n.rotation[3];
    double len = std::sqrt(x * x + y * y + z * z + w * w);
    if (len > 0) { x /= len; y /= len; z /= len; w /= len; }
    r = glm::dmat4(glm::dvec4(1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w), 0),
                   glm::dvec4(2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w), 0),
                   glm::dvec4(2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y), 0),
                   glm::dvec4(0, 0, 0, 1));
  }
  if (n.scale.size() == 3) s = glm::dmat4(glm::dvec4(n.scale[0], 0, 0, 0), glm::dvec4(0, n.scale[1], 0, 0),
                                          glm::dvec4(0, 0, n.scale[2], 0), glm::dvec4(0, 0, 0, 1));
  return t * r * s;
}

std::string addGltfMesh(const tinygltf::Model& m, int meshIndex, const glm::dmat4& world,
                        size_t maxTriangles, Soup& out) {
  if (meshIndex < 0 || static_cast<size_t>(meshIndex) >= m.meshes.size())
    return "glTF: mesh " + std::to_string(meshIndex) + " does not exist";
  // A mirroring transform turns the triangles inside out: their order is swapped back.
  bool mirrored = glm::determinant(glm::dmat3(world)) < 0;
  for (const tinygltf::Primitive& p : m.meshes[static_cast<size_t>(meshIndex)].primitives) {
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1) {
      out.warnings.push_back("glTF: a primitive of mode " + std::to_string(p.mode) + " (not triangles) is skipped");
      continue;
    }
    auto it = p.attributes.find("POSITION");
    if (it == p.attributes.end()) return "glTF: a triangle primitive has no POSITION";
    AccessorView pos, idx;
    if (std::string e = viewAccessor(m, it->second, "POSITION", pos); !e.empty()) return e;
    if (pos.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT || pos.components != 3)
      return "glTF: POSITION must be float VEC3 (quantized positions are not supported)";
    size_t base = out.positions.size();
    size_t n = pos.count;
    if (p.indices >= 0) {
      if (std::string e = viewAccessor(m, p.indices, "indices", idx); !e.empty()) return e;
      if (idx.components != 1 || idx.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        return "glTF: indices must be unsigned integer scalars";
      n = idx.count;
    }
    if (n % 3) return "glTF: a triangle primitive has " + std::to_string(n) + " indices, not a multiple of 3";
    if (out.indices.size() / 3 + n / 3 > maxTriangles) return tooMany(out.indices.size() / 3 + n / 3, maxTriangles);
    for (size_t i = 0; i < pos.count; ++i) {
      glm::dvec4 v = world * glm::dvec4(pos.get(i, 0), pos.get(i, 1), pos.get(i, 2), 1.0);
      out.positions.push_back(glm::dvec3(v));
    }
    for (size_t t = 0; t < n; t += 3) {
      uint32_t c[3];
      for (int k = 0; k < 3; ++k) {
        double vi = p.indices >= 0 ? idx.get(t + static_cast<size_t>(k), 0) : static_cast<double>(t + static_cast<size_t>(k));
        if (vi >= static_cast<double>(pos.count))
          return "glTF: index " + formatNumber(vi) + " is past the " + std::to_string(pos.count) + " positions";
        c[k] = static_cast<uint32_t>(base + static_cast<size_t>(vi));
      }
      if (mirrored) std::swap(c[1], c[2]);
      out.indices.insert(out.indices.end(), c, c + 3);
    }
  }
  return "";
}

std::string readGltf(const uint8_t* d, size_t n, bool binary, size_t maxTriangles, Soup& out) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&ignoreImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, d, static_cast<unsigned int>(n), "")
                   : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(d),
                                                static_cast<unsigned int>(n), "");
  const char* label = binary ? "GLB: " : "glTF: ";
  if (!ok) {
    // Without a file system (none is ever opened) tinygltf says "FS callback[s] not set".
    if (err.find("FS callback") != std::string::npos)
      return std::string(label) + "the file refers to an external file (a buffer or image by URI); only embedded data "
                     "(base64 data URIs, or a .glb) can be read";
    return label + oneLine(err.empty() ? "tinygltf failed" : err);
  }
  if (!warn.empty()) out.warnings.push_back(label + oneLine(warn));
  // The default scene's nodes with their transforms; without scenes, every root node.
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    size_t s = model.defaultScene >= 0 && static_cast<size_t>(model.defaultScene) < model.scenes.size()
                   ? static_cast<size_t>(model.defaultScene) : 0;
    roots = model.scenes[s].nodes;
  } else {
    std::vector<bool> child(model.nodes.size(), false);
    for (const tinygltf::Node& nd : model.nodes)
      for (int c : nd.children)
        if (c >= 0 && static_cast<size_t>(c) < child.size()) child[static_cast<size_t>(c)] = true;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!child[i]) roots.push_back(static_cast<int>(i));
  }
  std::vector<bool> visited(model.nodes.size(), false);
  std::string error;
  std::function<void(int, const glm::dmat4&, int)> visit = [&](int i, const glm::dmat4& parent, int depth) {
    if (!error.empty()) return;
    if (i < 0 || static_cast<size_t>(i) >= model.nodes.size()) { error = "glTF: node " + std::to_string(i) + " does not exist"; return; }
    if (visited[static_cast<size_t>(i)] || depth > 64) { error = "glTF: the node hierarchy has a cycle or is deeper than 64"; return; }
    visited[static_cast<size_t>(i)] = true;
    const tinygltf::Node& nd = model.nodes[static_cast<size_t>(i)];
    glm::dmat4 world = parent * nodeMatrix(nd);
    if (nd.mesh >= 0) error = addGltfMesh(model, nd.mesh, world, maxTriangles, out);
    for (int c : nd.children) visit(c, world, depth + 1);
  };
  for (int r : roots) visit(r, glm::dmat4(1.0), 0);
  // A file with meshes but no nodes: its meshes as they are.
  if (error.empty() && model.nodes.empty())
    for (size_t i = 0; i < model.meshes.size() && error.empty(); ++i)
      error = addGltfMesh(model, static_cast<int>(i), glm::dmat4(1.0), maxTriangles, out);
  return error;
}

}  // namespace

const ParamSpec& meshSizeSpec() { return kMeshSize; }

std::string meshFormat(std::string_view fileName, const uint8_t* d, size_t n) {
  std::string name = lower(fileName);
  size_t dot = name.rfind('.');
  if (dot != std::string::npos) {
    std::string ext = name.substr(dot + 1);
    if (ext == "stl" || ext == "obj" || ext == "gltf" || ext == "glb") return ext;
  }
  if (n >= 4 && std::memcmp(d, "glTF", 4) == 0) return "glb";
  if (binaryStlSize(d, n) && !startsWithWord(d, n, "{")) return "stl";
  std::string head(reinterpret_cast<const char*>(d), std::min<size_t>(n, 4096));
  if (startsWithWord(d, n, "{") && head.find("\"asset\"") != std::string::npos) return "gltf";
  if (startsWithWord(d, n, "solid") && head.find("facet") != std::string::npos) return "stl";
  for (size_t p = 0; p + 2 < head.size(); ++p)
    if ((p == 0 || head[p - 1] == '\n') && head[p] == 'v' && head[p + 1] == ' ') return "obj";
  return "";
}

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
  Soup soup;
  std::string e;
  if (format == "stl") {
    if (binaryStlSize(data, size)) e = readBinaryStl(data, options.maxTriangles, soup);
    else if (startsWithWord(data, size, "solid")) e = readAsciiStl(data, size, options.maxTriangles, soup);
    else if (size < 84) e = "STL: " + std::to_string(size) + " bytes is neither ASCII STL nor binary STL (84 bytes or more)";
    else
      e = "STL: binary STL of " + std::to_string(readU32(data + 80)) + " triangles needs " +
          std::to_string(84 + 50 * static_cast<uint64_t>(readU32(data + 80))) + " bytes, the file has " +
          std::to_string(size);
  } else if (format == "obj") e = readObj(data, size, options.maxTriangles, soup);
  else e = readGltf(data, size, format == "glb", options.maxTriangles, soup);
  if (!e.empty()) return fail(e);
  r.mesh.format = format;
  r.mesh.warnings = soup.warnings;
  if (soup.indices.empty()) return fail("the file holds no triangles");
  if (soup.indices.size() / 3 > options.maxTriangles) return fail(tooMany(soup.indices.size() / 3, options.maxTriangles));
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  std::vector<bool> used(soup.positions.size(), false);
  for (uint32_t i : soup.indices) used[i] = true;
  for (size_t i = 0; i < soup.positions.size(); ++i) {
    if (!used[i]) continue;
    const glm::dvec3& p = soup.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
        std::fabs(p.x) > 1e30 || std::fabs(p.y) > 1e30 || std::fabs(p.z) > 1e30)
      return fail("vertex " + std::to_string(i + 1) + " has a coordinate that is not a finite number (or beyond 1e30)");
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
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
  r.mesh.closed = isClosed(m);
  double cube = options.size * options.size * options.size;
  if (r.mesh.closed) {
    double v = signedVolume(m);
    if (v < 0) {
      for (size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
      v = -v;
      r.mesh.warnings.push_back("the triangles faced inward: they were flipped");
    }
    r.mesh.volume = v;
  } else {
    r.mesh.volume = sampledVolume(m, false, 64);
    r.mesh.warnings.push_back("the mesh is not closed (an edge is not shared by exactly two triangles in opposite "
                              "directions): its inside is the ray-parity vote, its volume sampled");
  }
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
