// The page's mesh worker (issue 24 item 4): the worker runs makeCustomObject and posts the
// object back flat (custom_object.h flattenCustomObject); the page's core adopts it
// (adoptCustomObject, SceneActionHost/AppActionHost::adoptMesh) without computing anything
// again. Adopted, it must be the object loadMesh makes from the same file: the same drawn mesh,
// the same spheres and the same mass on a placed body; a broken flat form changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/action_table.h"
#include "core/custom_object.h"
#include "core/scene_actions.h"
#include "mesh_fixtures.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

Params smallParams() {
  Params p;
  p.setText(ParamId::Grid, "64");
  p.setText(ParamId::Size, "10");
  return p;
}

// What the worker does: loadMesh's checks, then the object, flat.
FlatCustomObject inWorker(const std::string& file, const std::string& name, const ActionValues& values) {
  CustomObjectOptions o;
  std::string e = meshOptionsWith(Params{}, values, o);
  EXPECT_EQ(e, "");
  CustomObject obj = makeCustomObject(reinterpret_cast<const uint8_t*>(file.data()), file.size(), name, o);
  EXPECT_EQ(obj.error, "");
  return flattenCustomObject(obj);
}

const Body& placed(Scene& scene, SceneActionHost& host, const Params& p) {
  ActionResult r = runAction("add", host, p, ActionInput{{{"x", 1}}, "mesh", ""});
  EXPECT_EQ(r.error, "");
  return scene.bodies().back();
}

void expectSameObject(const std::string& file, const std::string& name, const ActionValues& values) {
  SCOPED_TRACE(name);
  Params p = smallParams();
  Scene loaded(p), adopted(p);
  SceneActionHost loadHost(loaded), adoptHost(adopted);
  ASSERT_EQ(runAction("loadMesh", loadHost, p, ActionInput{values, name, file}).error, "");
  FlatCustomObject flat = inWorker(file, name, values);
  CustomObject back = adoptCustomObject(flat);
  ASSERT_EQ(back.error, "");
  ASSERT_EQ(adoptHost.adoptMesh(back), "");
  const Mesh &a = loaded.customMesh(), &b = adopted.customMesh();
  ASSERT_GT(a.indices.size(), 0u);
  EXPECT_EQ(a.indices, b.indices);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  for (size_t i = 0; i < a.positions.size(); ++i) {
    EXPECT_EQ(a.positions[i], b.positions[i]) << i;
    EXPECT_EQ(a.normals[i], b.normals[i]) << i;
  }
  const Body &x = placed(loaded, loadHost, p), &y = placed(adopted, adoptHost, p);
  EXPECT_EQ(x.mass, y.mass);
  ASSERT_EQ(x.spheres.size(), y.spheres.size());
  for (size_t s = 0; s < x.spheres.size(); ++s) {
    EXPECT_EQ(x.spheres[s].offset, y.spheres[s].offset) << s;
    EXPECT_EQ(x.spheres[s].radius, y.spheres[s].radius) << s;
  }
  // The report travels whole: what the page's p.loadMesh() resolves to.
  CustomObjectOptions o;
  ASSERT_EQ(meshOptionsWith(Params{}, values, o), "");
  CustomObject made = makeCustomObject(reinterpret_cast<const uint8_t*>(file.data()), file.size(), name, o);
  EXPECT_EQ(back.mass, made.mass);
  EXPECT_EQ(back.volume, made.volume);
  EXPECT_EQ(back.quality.coverage, made.quality.coverage);
  EXPECT_EQ(back.quality.excess, made.quality.excess);
  EXPECT_EQ(back.triangles, made.triangles);
  EXPECT_EQ(back.closed, made.closed);
  EXPECT_EQ(back.format, made.format);
  EXPECT_EQ(back.warnings, made.warnings);
  EXPECT_EQ(back.spheres.size(), made.spheres.size());
}

}  // namespace

TEST(MeshAdopt, AdoptedIsWhatLoadMeshMakes) {
  expectSameObject(obj(box(1, 0.5f, 0.25f)), "box.obj", {});
  std::vector<uint8_t> stl = binaryStl(revolve(sphereProfile(0.5, 24), 32));
  expectSameObject(std::string(stl.begin(), stl.end()), "ball.stl", {{"spheres", 12}, {"density", 300}});
  // Off centre and lopsided: a capsule far from the origin with a box beside it, in one file.
  TriMesh lop = revolve(capsuleProfile(0.2, 0.8, 8), 16);
  for (glm::vec3& v : lop.positions) v += glm::vec3(5, 3, -2);
  TriMesh side = box(0.3f, 0.3f, 0.3f);
  uint32_t first = static_cast<uint32_t>(lop.positions.size());
  for (glm::vec3 v : side.positions) lop.positions.push_back(v + glm::vec3(5.8f, 3, -2));
  for (uint32_t i : side.indices) lop.indices.push_back(first + i);
  expectSameObject(gltf(lop), "lopsided.gltf", {{"size", 2}, {"spheres", 5}});
}

TEST(MeshAdopt, ABrokenFlatFormIsRefusedAndChangesNothing) {
  std::string file = obj(box(1, 1, 1));
  FlatCustomObject good = inWorker(file, "box.obj", {});
  ASSERT_EQ(adoptCustomObject(good).error, "");
  auto refused = [&](FlatCustomObject f, const char* what) {
    SCOPED_TRACE(what);
    CustomObject o = adoptCustomObject(f);
    EXPECT_EQ(o.error.rfind("mesh: the worker's result ", 0), 0u) << o.error;
    Params p = smallParams();
    Scene scene(p);
    SceneActionHost host(scene);
    EXPECT_EQ(host.adoptMesh(o), o.error);
    EXPECT_FALSE(scene.hasCustomObject());
    EXPECT_EQ(scene.customVersion(), 0);
  };
  FlatCustomObject f = good;
  f.indices.back() = static_cast<uint32_t>(f.positions.size() / 3);
  refused(f, "an index past the vertices");
  f = good;
  f.positions.pop_back();
  refused(f, "a short positions array");
  f = good;
  f.normals.clear();
  refused(f, "no normals");
  f = good;
  f.spheres.clear();
  refused(f, "no spheres");
  f = good;
  f.spheres[3] = 0;
  refused(f, "a sphere of no radius");
  f = good;
  f.positions[4] = std::numeric_limits<float>::quiet_NaN();
  refused(f, "a NaN");
  f = good;
  f.object.mass = 0;
  refused(f, "no mass");
  f = good;
  f.object.triangles += 1;
  refused(f, "a triangle count that is not the indices'");
}
