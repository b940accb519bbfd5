// The mesh formats (see mesh_formats.h): which format a file is, and its reader: binary and
// ASCII STL (a small reader here), Wavefront OBJ (tinyobjloader, its coordinates checked
// first) and glTF / GLB (tinygltf, no file opened: external buffers refused, images ignored).
// Each gives the raw triangles; mesh_import.cpp cleans them up.
#include "core/mesh_formats.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>

#define TINYGLTF_IMPLEMENTATION
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#define TINYGLTF_NO_FS
#include <tiny_gltf.h>

#include "core/params.h"

namespace sumyeon {
namespace {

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

std::string readBinaryStl(const uint8_t* d, size_t maxTriangles, MeshSoup& out) {
  size_t count = readU32(d + 80);
  if (count > maxTriangles) return tooManyTriangles(count, maxTriangles);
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

std::string readAsciiStl(const uint8_t* d, size_t n, size_t maxTriangles, MeshSoup& out) {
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
      if (out.indices.size() / 3 > maxTriangles) return tooManyTriangles(out.indices.size() / 3, maxTriangles);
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

std::string readObj(const uint8_t* d, size_t n, size_t maxTriangles, MeshSoup& out) {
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
        if (out.indices.size() / 3 > maxTriangles) return tooManyTriangles(out.indices.size() / 3, maxTriangles);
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
                        size_t maxTriangles, MeshSoup& out) {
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
    if (out.indices.size() / 3 + n / 3 > maxTriangles) return tooManyTriangles(out.indices.size() / 3 + n / 3, maxTriangles);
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

std::string readGltf(const uint8_t* d, size_t n, bool binary, size_t maxTriangles, MeshSoup& out) {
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

std::string tooManyTriangles(size_t n, size_t limit) {
  return "too many triangles: " + std::to_string(n) + " (the limit is " + std::to_string(limit) + ")";
}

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

std::string readMeshSoup(const std::string& format, const uint8_t* data, size_t size, size_t maxTriangles,
                         MeshSoup& soup) {
  if (format == "obj") return readObj(data, size, maxTriangles, soup);
  if (format != "stl") return readGltf(data, size, format == "glb", maxTriangles, soup);
  if (binaryStlSize(data, size)) return readBinaryStl(data, maxTriangles, soup);
  if (startsWithWord(data, size, "solid")) return readAsciiStl(data, size, maxTriangles, soup);
  if (size < 84) return "STL: " + std::to_string(size) + " bytes is neither ASCII STL nor binary STL (84 bytes or more)";
  return "STL: binary STL of " + std::to_string(readU32(data + 80)) + " triangles needs " +
         std::to_string(84 + 50 * static_cast<uint64_t>(readU32(data + 80))) + " bytes, the file has " +
         std::to_string(size);
}

}  // namespace sumyeon
