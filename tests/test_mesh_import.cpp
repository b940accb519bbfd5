// Mesh import (issue 10): every format read back to the closed-form volume and extent of the
// mesh written, the topology checks, and each class of bad input refused with its message.
#include <gtest/gtest.h>

#include "core/mesh_import.h"
#include "core/sphere_fit.h"
#include "mesh_fixtures.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

// A message is one printable line.
void expectOneLine(const std::string& e) {
  EXPECT_FALSE(e.empty());
  for (unsigned char c : e) EXPECT_GE(c, 0x20) << "control character in: " << e;
}

MeshImportResult import(const std::vector<uint8_t>& d, const std::string& name, double size = 1.0,
                        size_t maxTriangles = 500000) {
  MeshImportOptions o;
  o.size = size;
  o.maxTriangles = maxTriangles;
  return importMesh(d.data(), d.size(), name, o);
}

// The five encodings of one mesh: name -> bytes.
std::vector<std::pair<std::string, std::vector<uint8_t>>> encodings(const TriMesh& m) {
  return {{"m.stl", bytes(asciiStl(m))}, {"m.STL", binaryStl(m)}, {"m.obj", bytes(obj(m))},
          {"m.gltf", bytes(gltf(m))}, {"m.glb", glb(m)}};
}

void expectExtent(const TriMesh& m, glm::dvec3 want, double tol) {
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const glm::vec3& p : m.positions) { lo = glm::min(lo, glm::dvec3(p)); hi = glm::max(hi, glm::dvec3(p)); }
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(hi[a] - lo[a], want[a], tol) << "axis " << a;
    EXPECT_NEAR(hi[a] + lo[a], 0.0, tol) << "axis " << a << ": centred on the bounding box";
  }
}

}  // namespace

TEST(MeshTopology, VolumesOfClosedFormShapes) {
  for (auto [a, b, c] : {std::array<float, 3>{1, 1, 1}, {2, 1, 0.5f}, {0.3f, 0.7f, 0.11f}}) {
    TriMesh m = box(a, b, c);
    EXPECT_NEAR(signedVolume(m), double(a) * b * c, 1e-6 * a * b * c);
    EXPECT_TRUE(isClosed(m));
  }
  for (float r : {1.0f, 0.25f}) EXPECT_NEAR(signedVolume(octahedron(r)), 4.0 / 3.0 * r * r * r, 1e-6);
  for (auto [rings, segs] : {std::pair<int, int>{6, 8}, {16, 24}, {40, 64}}) {
    Profile p = sphereProfile(0.5, rings);
    TriMesh m = revolve(p, segs);
    EXPECT_TRUE(isClosed(m));
    EXPECT_NEAR(signedVolume(m), revolvedVolume(p, segs), 1e-5 * revolvedVolume(p, segs)) << rings << "x" << segs;
  }
  Profile cap = capsuleProfile(0.1, 0.6, 8);
  EXPECT_NEAR(signedVolume(revolve(cap, 32)), revolvedVolume(cap, 32), 1e-5 * revolvedVolume(cap, 32));
}

TEST(MeshTopology, OpenOrInconsistentIsNotClosed) {
  TriMesh m = box(1, 1, 1);
  TriMesh hole = m;
  hole.indices.resize(hole.indices.size() - 3);
  EXPECT_FALSE(isClosed(hole));
  TriMesh flipped = m;
  std::swap(flipped.indices[1], flipped.indices[2]);  // one triangle against its neighbours
  EXPECT_FALSE(isClosed(flipped));
  TriMesh doubled = m;  // an edge used by four triangles
  doubled.indices.insert(doubled.indices.end(), m.indices.begin(), m.indices.end());
  EXPECT_FALSE(isClosed(doubled));
  EXPECT_FALSE(isClosed(TriMesh{}));
}

TEST(MeshTopology, WeldMergesSplitCornersAndDropsDegenerates) {
  // The box as a soup (each triangle its own corners, as STL stores it) welds back to 8 vertices.
  TriMesh m = box(1, 2, 3), soup;
  for (uint32_t i : m.indices) {
    soup.indices.push_back(static_cast<uint32_t>(soup.positions.size()));
    soup.positions.push_back(m.positions[i]);
  }
  soup.positions.push_back({0, 0, 0});  // a triangle with two equal corners
  soup.positions.push_back({0, 0, 0});
  soup.positions.push_back({1, 0, 0});
  tri(soup, 36, 37, 38);
  EXPECT_FALSE(isClosed(soup));
  TriMesh w = weld(soup);
  EXPECT_EQ(w.positions.size(), 8u);
  EXPECT_EQ(w.triangles(), 12u);
  EXPECT_TRUE(isClosed(w));
}

TEST(MeshImport, EveryFormatReadsBackTheBox) {
  // A 2 x 1 x 0.5 box scaled to 1 m: 1 x 0.5 x 0.25, volume 0.125; and to 3 m.
  for (double size : {1.0, 3.0}) {
    double k = size / 2.0;
    for (auto& [name, data] : encodings(box(2, 1, 0.5f))) {
      MeshImportResult r = import(data, name, size);
      ASSERT_TRUE(r.ok()) << name << ": " << r.error;
      EXPECT_EQ(r.mesh.format, name == "m.STL" ? "stl" : name.substr(2));
      EXPECT_TRUE(r.mesh.closed) << name;
      EXPECT_EQ(r.mesh.mesh.triangles(), 12u) << name;
      EXPECT_EQ(r.mesh.mesh.positions.size(), 8u) << name;
      EXPECT_NEAR(r.mesh.volume, 1.0 * k * k * k, 1e-6 * size * size * size) << name;
      EXPECT_NEAR(r.mesh.scale, k, 1e-12) << name;
      expectExtent(r.mesh.mesh, {2 * k, k, 0.5 * k}, 1e-6 * size);
      EXPECT_TRUE(r.mesh.warnings.empty()) << name << ": " << r.mesh.warnings[0];
    }
  }
}

TEST(MeshImport, ATriangleWeldedAwayLeavesNoMarkOnTheBox) {
  // A 2 x 1 x 0.5 box and one more triangle out at x = 10 whose corners are equal: in the
  // file (the fuzzer's find), or only once scaled to floats (1e-9 apart). Neither is kept,
  // so the box alone is the size, centred, and scale and fileCentre still map the file to it.
  // The extra corners: two equal ones in the file; two 1e-9 apart, one float once scaled.
  for (const char* extra : {"v 10 0 0\nv 10 0 0\nv 0 0 0.1\n", "v 10 0 0\nv 10.000000001 0 0\nv 0 0 0.1\n"})
    for (double size : {1.0, 3.0}) {
      std::string text = obj(box(2, 1, 0.5f)) + extra + "f 9 10 11\n";
      MeshImportResult r = import(bytes(text), "m.obj", size);
      ASSERT_TRUE(r.ok()) << extra << r.error;
      double k = size / 2.0;
      EXPECT_EQ(r.mesh.mesh.triangles(), 12u);
      expectExtent(r.mesh.mesh, {2 * k, k, 0.5 * k}, 1e-6 * size);
      EXPECT_NEAR(r.mesh.scale, k, 1e-7 * k);  // refitted from the float corners
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(r.mesh.fileCentre[a], 0.0, 1e-7) << "axis " << a;
      EXPECT_NEAR(r.mesh.volume, k * k * k, 1e-6 * size * size * size);
    }
}

TEST(MeshImport, EveryFormatReadsBackTheSphereOffCentre) {
  Profile p = sphereProfile(2.0, 12);
  TriMesh m = revolve(p, 20);
  for (glm::vec3& v : m.positions) v += glm::vec3(5, -3, 1);  // the importer centres it
  double want = revolvedVolume(p, 20) * std::pow(0.5 / 4.0, 3);  // diameter 4 -> 0.5 m
  for (auto& [name, data] : encodings(m)) {
    MeshImportResult r = import(data, name, 0.5);
    ASSERT_TRUE(r.ok()) << name << ": " << r.error;
    EXPECT_NEAR(r.mesh.volume, want, 1e-5 * want) << name;
    EXPECT_NEAR(r.mesh.fileCentre.x, 5.0, 1e-5) << name;
    EXPECT_NEAR(r.mesh.fileCentre.y, -3.0, 1e-5) << name;
    expectExtent(r.mesh.mesh, {0.5, 0.5 * std::sin(kPi * 6 / 12) , 0.5 * std::sin(kPi * 6 / 12)}, 1e-5);
  }
}

TEST(MeshImport, FormatIsSniffedWithoutAnExtension) {
  for (auto& [name, data] : encodings(octahedron(1))) {
    MeshImportResult r = import(data, "upload");
    ASSERT_TRUE(r.ok()) << name << ": " << r.error;
    EXPECT_EQ(r.mesh.format, name == "m.STL" ? "stl" : name.substr(2)) << name;
    EXPECT_NEAR(r.mesh.volume, 4.0 / 3.0 / 8.0, 1e-6) << name;  // r 1 -> extent 2 -> size 1
  }
}

TEST(MeshImport, ObjPolygonsAreTriangulated) {
  // The unit cube as six quads: 12 triangles, volume 1 (size 1).
  std::string cube =
      "v -0.5 -0.5 -0.5\nv 0.5 -0.5 -0.5\nv -0.5 0.5 -0.5\nv 0.5 0.5 -0.5\n"
      "v -0.5 -0.5 0.5\nv 0.5 -0.5 0.5\nv -0.5 0.5 0.5\nv 0.5 0.5 0.5\n"
      "vn 0 0 1\nusemtl nothing\n"
      "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  MeshImportResult r = import(bytes(cube), "cube.obj");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_EQ(r.mesh.mesh.triangles(), 12u);
  EXPECT_TRUE(r.mesh.closed);
  EXPECT_NEAR(r.mesh.volume, 1.0, 1e-6);
}

TEST(MeshImport, GltfNodeTransformsAreApplied) {
  // A 1 x 1 x 1 cube, node scale (3, 1, 1) then a rotation of 90 degrees about z (the
  // quaternion (0, 0, sin 45, cos 45)): extents (1, 3, 1); size 3 keeps the scale 1.
  TriMesh cube = box(1, 1, 1);
  std::string node = "\"scale\": [3, 1, 1], \"rotation\": [0, 0, 0.70710678, 0.70710678], \"translation\": [10, 0, 0]";
  for (bool binary : {false, true}) {
    std::vector<uint8_t> d = binary ? glb(cube, node) : bytes(gltf(cube, node));
    MeshImportResult r = import(d, binary ? "c.glb" : "c.gltf", 3.0);
    ASSERT_TRUE(r.ok()) << r.error;
    expectExtent(r.mesh.mesh, {1, 3, 1}, 1e-5);
    EXPECT_NEAR(r.mesh.volume, 3.0, 1e-5);
    EXPECT_NEAR(r.mesh.fileCentre.x, 10.0, 1e-5);
    EXPECT_TRUE(r.mesh.warnings.empty());
  }
  // A mirroring scale keeps the triangles outward (the importer swaps their order back).
  MeshImportResult r = import(bytes(gltf(cube, "\"scale\": [-2, 1, 1]")), "m.gltf", 2.0);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.mesh.volume, 2.0, 1e-5);
  EXPECT_TRUE(r.mesh.warnings.empty());
  // A matrix node: uniform scale 2 (column-major).
  r = import(bytes(gltf(box(1, 2, 1), "\"matrix\": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]")), "m.gltf", 4.0);
  ASSERT_TRUE(r.ok()) << r.error;
  expectExtent(r.mesh.mesh, {2, 4, 2}, 1e-5);
}

TEST(MeshImport, InsideOutIsFlippedWithAWarning) {
  TriMesh m = box(1, 1, 1);
  for (size_t t = 0; t < m.indices.size(); t += 3) std::swap(m.indices[t + 1], m.indices[t + 2]);
  EXPECT_LT(signedVolume(m), 0);
  MeshImportResult r = import(bytes(obj(m)), "inv.obj");
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.mesh.volume, 1.0, 1e-6);
  EXPECT_GT(signedVolume(r.mesh.mesh), 0);
  ASSERT_EQ(r.mesh.warnings.size(), 1u);
  EXPECT_NE(r.mesh.warnings[0].find("flipped"), std::string::npos);
}

TEST(MeshImport, OpenMeshIsAcceptedWithAWarningAndASampledVolume) {
  // A cube missing one face's two triangles: its vote-closed inside is still the cube.
  for (float a : {1.0f, 0.5f}) {
    TriMesh m = box(a, 1, 1);
    m.indices.resize(m.indices.size() - 6);
    MeshImportResult r = import(bytes(obj(m)), "open.obj");
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_FALSE(r.mesh.closed);
    ASSERT_FALSE(r.mesh.warnings.empty());
    EXPECT_NE(r.mesh.warnings.back().find("not closed"), std::string::npos);
    // Size 1: a x 1 x 1 -> volume a; the 64-cell grid resolves the box's faces to a cell.
    EXPECT_NEAR(r.mesh.volume, a, 3.0 / 64 * a) << a;
  }
}

TEST(MeshImport, BadInputIsRefusedWithItsMessage) {
  struct Case {
    std::string name;
    std::vector<uint8_t> data;
    std::string expect;
  };
  TriMesh cube = box(1, 1, 1);
  std::vector<uint8_t> badBinary = binaryStl(cube);
  badBinary.resize(badBinary.size() - 7);
  badBinary[0] = 'x';
  std::vector<uint8_t> infStl = binaryStl(cube);
  std::memcpy(infStl.data() + 84 + 12, "\x00\x00\x80\x7f", 4);  // +inf as the first x
  std::string flat = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 1 3 2\nf 2 4 3\nf 2 3 4\n";
  std::string gltfText = gltf(cube);
  std::string outside = gltfText;
  outside.replace(outside.find("\"count\": 8"), 10, "\"count\": 80");
  std::string external = gltfJson(cube, "cube.bin");
  std::vector<uint8_t> glbCut = glb(cube);
  glbCut.resize(glbCut.size() / 2);
  std::vector<Case> cases = {
      {"e.stl", {}, "the file is empty"},
      {"x.txt", bytes("hello, no mesh here\n"), "unknown mesh format"},
      {"x.stl", badBinary, "binary STL of 12 triangles needs 684 bytes, the file has 677"},
      {"x.stl", bytes("solid a\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\nendfacet\nendsolid\n"),
       "a facet has 2 vertices, not three"},
      {"x.stl", bytes("solid a\nfacet\nouter loop\nvertex 0 zero 0\n"), "STL line 4: a vertex needs three numbers"},
      {"n.stl", bytes("solid a\nfacet\nouter loop\nvertex nan 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid\n"),
       "not a finite number"},
      {"i.stl", infStl, "not a finite number"},
      {"v.obj", bytes("v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "the file holds no triangles"},
      {"p.obj", bytes("v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n"), "all vertices are at one point"},
      {"f.obj", bytes(flat), "encloses no volume"},
      {"r.obj", bytes("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "uses vertex 9 of 3"},
      {"j.gltf", bytes("{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [\n{]"), "glTF: "},
      {"o.gltf", bytes(outside), "lie outside its buffer view"},
      {"x.gltf", bytes(external), "glTF: the file refers to an external file"},
      {"c.glb", glbCut, "GLB: "},
      {"n.gltf", bytes("{\"asset\": {\"version\": \"2.0\"}}"), "the file holds no triangles"},
  };
  size_t i = 0;
  for (const Case& c : cases) {
    MeshImportResult r = import(c.data, c.name);
    ASSERT_FALSE(r.ok()) << "case " << i << " (" << c.name << ") was accepted";
    expectOneLine(r.error);
    EXPECT_NE(r.error.find(c.expect), std::string::npos) << "case " << i << ": " << r.error;
    EXPECT_EQ(r.error.rfind(c.name + ": ", 0), 0u) << "names the file: " << r.error;
    EXPECT_TRUE(r.mesh.mesh.positions.empty());
    ++i;
  }
}

TEST(MeshImport, LimitsNameTheLimit) {
  // The triangle limit in every format (12 triangles, limit 11 and 5), accepted at 12.
  for (auto& [name, data] : encodings(box(1, 1, 1))) {
    for (size_t limit : {size_t{11}, size_t{5}}) {
      MeshImportResult r = import(data, name, 1.0, limit);
      ASSERT_FALSE(r.ok()) << name;
      EXPECT_NE(r.error.find("too many triangles"), std::string::npos) << r.error;
      EXPECT_NE(r.error.find("(the limit is " + std::to_string(limit) + ")"), std::string::npos) << r.error;
    }
    EXPECT_TRUE(import(data, name, 1.0, 12).ok()) << name;
  }
  // The size limit: 32 MiB by default, and a smaller one.
  std::vector<uint8_t> big((32u << 20) + 1, ' ');
  MeshImportResult r = importMesh(big.data(), big.size(), "big.obj");
  EXPECT_NE(r.error.find("over the limit of 32 MiB"), std::string::npos) << r.error;
  MeshImportOptions o;
  o.maxBytes = 100;
  std::vector<uint8_t> cube = binaryStl(box(1, 1, 1));
  r = importMesh(cube.data(), cube.size(), "c.stl", o);
  EXPECT_NE(r.error.find("the file is 684 bytes, over the limit of 100 bytes"), std::string::npos) << r.error;
  // The chosen size: its parameter and range.
  for (double size : {0.0, -1.0, 1000.0, std::nan("")}) {
    r = import(cube, "c.stl", size);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error.find("meshSize"), std::string::npos) << r.error;
    EXPECT_NE(r.error.find("[0.01, 100] m"), std::string::npos) << r.error;
  }
  // A file name with a newline is quoted on one line.
  r = import({}, "evil\nname.stl");
  expectOneLine(r.error);
  EXPECT_NE(r.error.find("evil\\nname.stl"), std::string::npos) << r.error;
}

TEST(MeshImport, ReadsAFile) {
  std::string path = ::testing::TempDir() + "sumyeon_cube.stl";
  std::vector<uint8_t> d = binaryStl(box(1, 2, 4));
  FILE* f = std::fopen(path.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  std::fwrite(d.data(), 1, d.size(), f);
  std::fclose(f);
  MeshImportResult r = importMeshFile(path);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.mesh.volume, 1.0 * 2 * 4 / 64.0, 1e-6);  // scaled by 1/4
  EXPECT_NE(importMeshFile(path + ".missing").error.find("cannot open"), std::string::npos);
  std::remove(path.c_str());
}
