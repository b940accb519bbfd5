// The mesh importers against the formats' own rules (not the importer's code): a table of
// malformed files, each refused with a message naming its problem, the edges of the index
// ranges (OBJ 1-based with negative = relative, zero invalid: the Wavefront OBJ spec; glTF
// 0-based, every index < the accessor's count: glTF 2.0 spec 3.7.2.1), and the glTF node
// transforms (T * R * S, quaternion (x, y, z, w), column-major matrix: glTF 2.0 spec 3.5.2)
// checked vertex by vertex against rotations worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "core/mesh_import.h"
#include "mesh_fixtures.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

MeshImportResult import(const std::vector<uint8_t>& d, const std::string& name) {
  return importMesh(d.data(), d.size(), name, MeshImportOptions{});
}

std::string asciiTriangleStl(const std::string& a, const std::string& b, const std::string& c) {
  return "solid t\nfacet normal 0 0 0\nouter loop\nvertex " + a + "\nvertex " + b + "\nvertex " + c +
         "\nendloop\nendfacet\nendsolid t\n";
}

// The tetrahedron (0,0,0), (1,0,0), (0,2,0), (0,0,3), outward, volume 1: no two of its
// vertices are exchanged by a quarter turn, so a rotation's every sign shows.
TriMesh tetra() {
  TriMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  tri(m, 0, 2, 1);
  tri(m, 0, 1, 3);
  tri(m, 0, 3, 2);
  tri(m, 1, 2, 3);
  return m;
}

// An ASCII STL / OBJ of the tetrahedron with one coordinate text replaced.
std::string tetraObjWith(const std::string& coordinate) {
  return "v 0 0 0\nv " + coordinate + " 0 0\nv 0 2 0\nv 0 0 3\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
}

// The imported vertices back in the file's (world) coordinates: p / scale + fileCentre.
std::vector<glm::dvec3> fileVertices(const ImportedMesh& m) {
  std::vector<glm::dvec3> out;
  for (const glm::vec3& p : m.mesh.positions) out.push_back(glm::dvec3(p) / m.scale + m.fileCentre);
  return out;
}

// Each expected vertex is one of the imported ones (to tol), and the counts agree.
void expectVertices(const ImportedMesh& m, const std::vector<glm::dvec3>& want, const std::string& what) {
  std::vector<glm::dvec3> got = fileVertices(m);
  ASSERT_EQ(got.size(), want.size()) << what;
  for (const glm::dvec3& w : want) {
    double best = 1e300;
    for (const glm::dvec3& g : got) best = std::min(best, glm::length(g - w));
    EXPECT_LT(best, 1e-5) << what << ": no vertex at (" << w.x << ", " << w.y << ", " << w.z << ")";
  }
}

}  // namespace

// A table of malformed files, each refused naming the file and the problem.
TEST(MeshRefusals, MalformedFilesAreRefusedNamingTheProblem) {
  struct Case {
    std::string name;
    std::vector<uint8_t> data;
    std::vector<std::string> expect;  // every piece must be in the message
  };
  TriMesh cube = box(1, 1, 1);
  // Binary STL (80-byte header, uint32 count, 50 bytes a triangle): 12 triangles = 684 bytes.
  std::vector<uint8_t> trailing = binaryStl(cube);
  trailing.push_back(0);  // one byte after the triangles
  std::vector<uint8_t> trailing50 = binaryStl(cube);
  trailing50.insert(trailing50.end(), 50, 0);  // a whole triangle's worth the count does not cover
  std::vector<uint8_t> countHigh = binaryStl(cube);
  countHigh[80] = 13;  // says 13, holds 12
  std::vector<uint8_t> countLow = binaryStl(cube);
  countLow[80] = 11;  // says 11, holds 12
  std::vector<uint8_t> countHuge = binaryStl(cube);
  countHuge[80] = countHuge[81] = countHuge[82] = countHuge[83] = 0xff;
  std::vector<uint8_t> nanBinary = binaryStl(cube);
  std::memcpy(nanBinary.data() + 84 + 12 + 4, "\x00\x00\xc0\x7f", 4);  // NaN as the first y
  std::vector<uint8_t> bigBinary = binaryStl(cube);
  float big = 1e31f;
  std::memcpy(bigBinary.data() + 84 + 12 + 8, &big, 4);  // 1e31 as the first z
  // glTF: a position of +inf in the buffer (the JSON's min/max stay the finite cube's).
  TriMesh infCube = cube;
  infCube.positions[3].y = INFINITY;
  std::string infGltf = gltfJson(cube, "data:application/octet-stream;base64," + base64(gltfBuffer(infCube)));
  std::vector<uint8_t> infGlb = glb(cube);
  {
    // GLB: 12-byte header, JSON chunk (8 + length), BIN chunk (8 + data); positions first.
    uint32_t jsonLength = static_cast<uint32_t>(infGlb[12]) | infGlb[13] << 8 | infGlb[14] << 16 | infGlb[15] << 24;
    float inf = INFINITY;
    std::memcpy(infGlb.data() + 12 + 8 + jsonLength + 8 + 3 * 12 + 4, &inf, 4);
  }
  std::vector<Case> cases = {
      {"t.stl", trailing, {"binary STL of 12 triangles needs 684 bytes", "the file has 685"}},
      {"t.stl", trailing50, {"binary STL of 12 triangles needs 684 bytes", "the file has 734"}},
      {"t.stl", countHigh, {"binary STL of 13 triangles needs 734 bytes", "the file has 684"}},
      {"t.stl", countLow, {"binary STL of 11 triangles needs 634 bytes", "the file has 684"}},
      {"t.stl", countHuge, {"binary STL of 4294967295 triangles needs 214748364834 bytes"}},
      {"t.stl", nanBinary, {"not a finite number"}},
      {"t.stl", bigBinary, {"beyond 1e30"}},
      // ASCII STL numbers: a word with trailing junk is not a number (the whole word is quoted).
      {"a.stl", bytes(asciiTriangleStl("1.0abc 0 0", "0 1 0", "0 0 1")), {"STL line 4", "needs three numbers", "'1.0abc'"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "0 1.5e", "0 0 1")), {"STL line 5", "'1.5e'"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "0 1 0", "0 0 1,")), {"STL line 6", "'1,'"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "0 1 0", "0 0")), {"needs three numbers"}},
      {"a.stl", bytes(asciiTriangleStl("1e30 0 0", "0 1 0", "0 0 1e31")), {"beyond 1e30"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "inf 1 0", "0 0 1")), {"not a finite number"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "0 -inf 0", "0 0 1")), {"not a finite number"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "0 1 0", "0 0 nan")), {"not a finite number"}},
      {"a.stl", bytes(asciiTriangleStl("1 0 0", "0 1 0", "0 0 1e999")), {"not a finite number"}},
      // OBJ coordinates out of range.
      {"c.obj", bytes(tetraObjWith("1e31")), {"vertex 2", "beyond 1e30"}},  // 1e31 is a float
      {"c.obj", bytes(tetraObjWith("-1e38")), {"vertex 2", "beyond 1e30"}},
      {"c.obj", bytes(tetraObjWith("inf")), {"vertex 2", "not a finite number"}},
      {"c.obj", bytes(tetraObjWith("nan")), {"vertex 2", "not a finite number"}},
      {"c.obj", bytes(tetraObjWith("1e999")), {"vertex 2", "not a finite number"}},
      // OBJ numbers with trailing junk, hex, or one missing (tinyobjloader alone reads these
      // as 1, 0 and 0 without a word).
      {"c.obj", bytes(tetraObjWith("1.0abc")), {"OBJ line 2", "needs three numbers", "'1.0abc'"}},
      {"c.obj", bytes(tetraObjWith("0x10")), {"OBJ line 2", "'0x10'"}},
      {"c.obj", bytes("v 0 0 0\nv 1 0\nv 0 2 0\nv 0 0 3\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"), {"OBJ line 2", "got ''"}},
      // glTF: a non-finite position in the buffer.
      {"c.gltf", bytes(infGltf), {"vertex 4", "not a finite number"}},
      {"c.glb", infGlb, {"vertex 4", "not a finite number"}},
  };
  size_t i = 0;
  for (const Case& c : cases) {
    MeshImportResult r = import(c.data, c.name);
    ASSERT_FALSE(r.ok()) << "case " << i << " (" << c.name << ") was accepted";
    EXPECT_EQ(r.error.rfind(c.name + ": ", 0), 0u) << "case " << i << ": " << r.error;
    for (const std::string& piece : c.expect)
      EXPECT_NE(r.error.find(piece), std::string::npos) << "case " << i << ": wanted '" << piece << "' in: " << r.error;
    for (unsigned char ch : r.error) EXPECT_GE(ch, 0x20) << r.error;
    ++i;
  }
  // Controls: the same files well formed are accepted (so the refusals are about the fault).
  EXPECT_TRUE(import(binaryStl(cube), "t.stl").ok());
  // A single triangle has no volume: refused, but not for its numbers "1.0", "1.5e0".
  std::string e = import(bytes(asciiTriangleStl("1.0 0 0", "0 1.5e0 0", "0 0 1")), "a.stl").error;
  EXPECT_NE(e.find("encloses no volume"), std::string::npos) << e;
  EXPECT_TRUE(import(bytes(tetraObjWith("1.5e1")), "c.obj").ok());
  EXPECT_TRUE(import(bytes(tetraObjWith("-.5")), "c.obj").ok());
  EXPECT_TRUE(import(bytes(gltf(cube)), "c.gltf").ok());
}

// OBJ indices (Wavefront spec): 1-based; a negative index counts back from the vertices read
// so far (-1 the latest); 0 is not an index. With 4 vertices, 4 is the last valid index and
// 5 the first past it; -4 is the first vertex and -5 before it.
TEST(MeshRefusals, ObjIndexEdges) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 2 0\nv 0 0 3\n";
  auto withFaces = [&](const std::string& faces) { return bytes(v + faces); };
  // Accepted: positive, and the same faces by relative indices; both give volume 1 (file units)
  // and the same vertices.
  MeshImportResult pos = import(withFaces("f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"), "p.obj");
  ASSERT_TRUE(pos.ok()) << pos.error;
  MeshImportResult rel = import(withFaces("f -4 -2 -3\nf -4 -3 -1\nf -4 -1 -2\nf -3 -2 -1\n"), "r.obj");
  ASSERT_TRUE(rel.ok()) << rel.error;
  EXPECT_TRUE(rel.mesh.closed);
  EXPECT_NEAR(rel.mesh.volume / std::pow(rel.mesh.scale, 3), 1.0, 1e-5);
  expectVertices(rel.mesh, {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}}, "relative indices");
  // Relative indices count from where the face is: a vertex after the face is not in reach.
  MeshImportResult mid = import(bytes("v 0 0 0\nv 1 0 0\nv 0 2 0\nf -3 -1 -2\nv 0 0 3\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"), "m.obj");
  ASSERT_TRUE(mid.ok()) << mid.error;
  EXPECT_TRUE(mid.mesh.closed) << "-3 -1 -2 read after three vertices is 1 3 2";
  struct Bad {
    std::string faces;
    std::vector<std::string> expect;
  };
  const Bad bad[] = {
      {"f 1 2 5\n", {"face 1", "vertex 5 of 4"}},          // one past the count
      {"f 1 2 3\nf 1 6 2\n", {"face 2", "vertex 6 of 4"}},  // further past
      {"f 4 2 400\n", {"vertex 400 of 4"}},
      {"f 0 1 2\n", {"zero value"}},                         // 0 is not an index
      {"f 1 2 0\n", {"zero value"}},
      {"f -5 1 2\n", {"face 1", "before the first vertex"}},  // before the first vertex
      {"f 1 2 3\nf 1 2 -9\n", {"face 2", "before the first vertex"}},
  };
  for (const Bad& b : bad) {
    MeshImportResult r = import(withFaces(b.faces), "b.obj");
    ASSERT_FALSE(r.ok()) << b.faces;
    for (const std::string& piece : b.expect)
      EXPECT_NE(r.error.find(piece), std::string::npos) << "'" << b.faces << "': " << r.error;
  }
  // The last valid index is accepted.
  EXPECT_TRUE(import(withFaces("f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"), "ok.obj").ok());
}

// glTF indices are 0-based and must be below the POSITION accessor's count: with 8
// positions, 7 is the last and 8 the first past it.
TEST(MeshRefusals, GltfIndexEdges) {
  for (bool binary : {false, true}) {
    for (uint32_t index : {8u, 9u, 1000u}) {
      TriMesh m = box(1, 1, 1);
      m.indices[4] = index;
      MeshImportResult r = binary ? import(glb(m), "i.glb") : import(bytes(gltf(m)), "i.gltf");
      ASSERT_FALSE(r.ok()) << index;
      EXPECT_NE(r.error.find("index " + std::to_string(index) + " is past the 8 positions"), std::string::npos) << r.error;
    }
    TriMesh m = box(1, 1, 1);
    uint32_t top = 0;
    for (uint32_t i : m.indices) top = std::max(top, i);
    ASSERT_EQ(top, 7u);
    EXPECT_TRUE((binary ? import(glb(m), "i.glb") : import(bytes(gltf(m)), "i.gltf")).ok());
  }
}

// Node transforms: M = T * R * S (glTF 2.0, 3.5.2), the rotation a unit quaternion
// (x, y, z, w). Each case's vertices are worked out here by hand:
//   90 deg about y, q = (0, s, 0, s), s = sqrt(1/2): (x, y, z) -> (z, y, -x); (1,0,0) -> (0,0,-1).
//   90 deg about x, q = (s, 0, 0, s): (x, y, z) -> (x, -z, y).
//   90 deg about z, q = (0, 0, s, s): (x, y, z) -> (-y, x, z).
//   -90 deg about y, q = (0, -s, 0, s): (x, y, z) -> (-z, y, x).
//   120 deg about (1,1,1)/sqrt(3), q = (1/2, 1/2, 1/2, 1/2): x -> y -> z -> x, (x, y, z) -> (z, x, y).
//   180 deg about (1,1,0)/sqrt(2), q = (s, s, 0, 0): (x, y, z) -> (y, x, -z) (a proper rotation).
//   scale (2, 1, 1), then 90 deg about z, then translation (10, 0, 0):
//     (x, y, z) -> (2x, y, z) -> (-y, 2x, z) -> (10 - y, 2x, z).
//   matrix, column-major: the -90 deg about y rotation's columns R e_x = (0,0,1), R e_y =
//     (0,1,0), R e_z = (-1,0,0), and translation (5, 6, 7) in elements 12..14.
TEST(MeshRefusals, GltfNodeTransformsMatchHandWorkedMatrices) {
  const std::string s = "0.7071067811865476";
  struct Case {
    std::string what, node;
    glm::dvec3 (*f)(glm::dvec3);
  };
  const Case cases[] = {
      {"90 about y", "\"rotation\": [0, " + s + ", 0, " + s + "]", [](glm::dvec3 p) { return glm::dvec3(p.z, p.y, -p.x); }},
      {"90 about x", "\"rotation\": [" + s + ", 0, 0, " + s + "]", [](glm::dvec3 p) { return glm::dvec3(p.x, -p.z, p.y); }},
      {"90 about z", "\"rotation\": [0, 0, " + s + ", " + s + "]", [](glm::dvec3 p) { return glm::dvec3(-p.y, p.x, p.z); }},
      {"-90 about y", "\"rotation\": [0, -" + s + ", 0, " + s + "]", [](glm::dvec3 p) { return glm::dvec3(-p.z, p.y, p.x); }},
      {"120 about (1,1,1)", "\"rotation\": [0.5, 0.5, 0.5, 0.5]", [](glm::dvec3 p) { return glm::dvec3(p.z, p.x, p.y); }},
      {"180 about (1,1,0)", "\"rotation\": [" + s + ", " + s + ", 0, 0]", [](glm::dvec3 p) { return glm::dvec3(p.y, p.x, -p.z); }},
      {"T R S", "\"translation\": [10, 0, 0], \"scale\": [2, 1, 1], \"rotation\": [0, 0, " + s + ", " + s + "]",
       [](glm::dvec3 p) { return glm::dvec3(10 - p.y, 2 * p.x, p.z); }},
      {"matrix", "\"matrix\": [0,0,1,0, 0,1,0,0, -1,0,0,0, 5,6,7,1]",
       [](glm::dvec3 p) { return glm::dvec3(-p.z + 5, p.y + 6, p.x + 7); }},
  };
  TriMesh t = tetra();
  for (const Case& c : cases)
    for (bool binary : {false, true}) {
      MeshImportResult r = binary ? import(glb(t, c.node), "t.glb") : import(bytes(gltf(t, c.node)), "t.gltf");
      ASSERT_TRUE(r.ok()) << c.what << ": " << r.error;
      std::vector<glm::dvec3> want;
      for (const glm::vec3& p : t.positions) want.push_back(c.f(glm::dvec3(p)));
      expectVertices(r.mesh, want, c.what + (binary ? " (glb)" : " (gltf)"));
      // A rotation keeps the volume (1, in file units, times the scale's determinant).
      double det = c.what == "T R S" ? 2.0 : 1.0;
      EXPECT_NEAR(r.mesh.volume / std::pow(r.mesh.scale, 3), det, 1e-5) << c.what;
      EXPECT_TRUE(r.mesh.warnings.empty()) << c.what << ": " << r.mesh.warnings[0];
    }
  // A child's transform comes after its parent's: world = parent * child. Parent translation
  // (1, 0, 0), child 90 deg about y: (1,0,0) -> (0,0,-1) -> (1,0,-1).
  std::string json = gltf(t);
  const std::string one = "\"nodes\": [{\"mesh\": 0}]";
  size_t at = json.find(one);
  ASSERT_NE(at, std::string::npos);
  json.replace(at, one.size(), "\"nodes\": [{\"children\": [1], \"translation\": [1, 0, 0]}, {\"mesh\": 0, \"rotation\": [0, " +
                                   s + ", 0, " + s + "]}]");
  MeshImportResult r = import(bytes(json), "h.gltf");
  ASSERT_TRUE(r.ok()) << r.error;
  expectVertices(r.mesh, {{1, 0, 0}, {1, 0, -1}, {1, 2, 0}, {4, 0, 0}}, "parent * child");
}
