// One source for each rule (issue 21 item 3): where a grid vertex sits (core/grid_coords.h),
// and the imported mesh's defaults (the ParamSpecs of mesh_import.h, custom_object.h,
// sphere_fit.h). Each copy that is left is checked against the one source here.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "core/action_table.h"
#include "core/custom_object.h"
#include "core/det_math.h"
#include "core/grid_coords.h"
#include "core/height_field.h"
#include "core/line_read.h"
#include "core/scene.h"
#include "core/water_backend.h"
#include "test_util.h"
#include "tools/sim_cli.h"

namespace sumyeon {
namespace {

struct Grid {
  int n;
  float size;
};
// Grids whose spacing is not a short binary fraction (so roundings differ where formulas do).
const Grid kGrids[] = {{64, 12.0f}, {97, 7.3f}, {128, 10.0f}, {200, 30.0f}, {255, 9.9f}};

std::string readSource(const std::string& path) {
  std::ifstream in(std::string(SUMYEON_SOURCE_DIR) + "/" + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GridCoords, VerticesSpanTheSquareAndTheInversesFindThem) {
  for (const Grid& g : kGrids) {
    float s = gridSpacing(g.size, g.n);
    EXPECT_EQ(vertexAt(0, g.size, s), -0.5f * g.size);
    EXPECT_NEAR(vertexAt(g.n - 1, g.size, s), 0.5f * g.size, 1e-5f * g.size);
    for (int i = 0; i < g.n; ++i) {
      float x = vertexAt(i, g.size, s);
      EXPECT_NEAR(gridCoord(x, g.size, s), static_cast<float>(i), 1e-3f) << g.n << " " << i;
      EXPECT_NEAR(gridCoordLine(x, g.size, g.n), i, 1e-3) << g.n << " " << i;
      EXPECT_NEAR(vertexAt<double>(i, g.size, gridSpacing<double>(g.size, g.n)), x, 1e-5 * g.size);
    }
  }
}

TEST(GridCoords, TheFieldAndTheSceneUseTheOneRule) {
  for (const Grid& g : kGrids) {
    HeightField field(g.n, g.size);
    Params p = test::ParamsBuilder().set(ParamId::Grid, g.n).set(ParamId::Size, g.size).p;
    Scene scene(p);
    float s = gridSpacing(g.size, g.n);
    EXPECT_EQ(field.spacing(), s);
    for (int i = 0; i < g.n; ++i) {
      EXPECT_EQ(field.worldX(i), vertexAt(i, g.size, s)) << g.n << " " << i;
      EXPECT_EQ(scene.worldOf(i), vertexAt(i, g.size, s)) << g.n << " " << i;
    }
  }
}

// A dent's heights are measured from the field's own vertex positions: each vertex gets
// -depth * (1 + cos(pi d / R)) / 2 (core/README.md), d from where the field puts it.
TEST(GridCoords, ADentIsMeasuredFromTheFieldsVertices) {
  for (const Grid& g : kGrids) {
    Params p = test::ParamsBuilder().set(ParamId::Grid, g.n).set(ParamId::Size, g.size).p;
    Scene scene(p);
    const float x = 0.137f * g.size, z = -0.071f * g.size, depth = 0.25f, radius = 0.23f * g.size;
    scene.addDent(x, z, depth, radius);
    std::vector<float> h;
    scene.heights(h);
    HeightField field(g.n, g.size);
    int inside = 0, wrong = 0;
    for (int row = 0; row < g.n; ++row)
      for (int col = 0; col < g.n; ++col) {
        float dx = field.worldX(col) - x, dz = field.worldZ(row) - z, d2 = dx * dx + dz * dz, want = 0.0f;
        if (d2 < radius * radius) {
          float shape = 0.5f * (1.0f + static_cast<float>(det::cos(det::kPi * std::sqrt(d2) / radius)));
          want = 0.0f - depth * shape;
          ++inside;
        }
        wrong += h[static_cast<size_t>(row) * g.n + col] != want ? 1 : 0;
      }
    EXPECT_GT(inside, 20) << g.n;
    EXPECT_EQ(wrong, 0) << "grid " << g.n << ": " << wrong << " of " << inside << " vertices";
  }
}

// The floaters' sampler and the line read at a vertex give that vertex's height.
TEST(GridCoords, TheSamplersReadAVertexAtItsPosition) {
  for (const Grid& g : kGrids) {
    std::vector<float> h(static_cast<size_t>(g.n) * g.n);
    for (size_t k = 0; k < h.size(); ++k) h[k] = static_cast<float>(std::sin(0.37 * static_cast<double>(k)));
    float s = gridSpacing(g.size, g.n);
    for (int c : {0, 5, g.n / 2, g.n - 1}) {
      int r = (c * 7 + 3) % g.n;
      float x = vertexAt(c, g.size, s), z = vertexAt(r, g.size, s), want = h[static_cast<size_t>(r) * g.n + c];
      EXPECT_NEAR(sampleHeight(h.data(), g.n, g.size, x, z), want, 1e-4f) << g.n << " " << c << " " << r;
      LineSpec one;
      one.x0 = one.x1 = x;
      one.z0 = one.z1 = z;
      one.samples = 1;
      LinePlan plan = planLine(one, g.n, g.size);
      std::vector<float> corners;
      cornersFromField(h.data(), g.n, plan.cells, corners);
      EXPECT_NEAR(finishLine(plan, corners)[0], want, 1e-4) << g.n << " " << c << " " << r;
    }
  }
}

// The shaders: the prelude's worldAt and gridCoord are the only place a shader maps a vertex
// and metres, and they are built on SUMYEON_GRID_ORIGIN, which gl_program.cpp writes from
// kGridOrigin. (The GPU tests check their values bit for bit: the imprint, the displacement
// and the floaters' samples against the CPU's.)
TEST(GridCoords, ShadersMapVerticesOnlyThroughThePrelude) {
  std::string prelude = readSource("shaders/prelude.glsl");
  ASSERT_FALSE(prelude.empty());
  EXPECT_NE(prelude.find("float worldAt(int i, float size, float spacing) { return SUMYEON_GRID_ORIGIN * size"),
            std::string::npos);
  EXPECT_NE(prelude.find("float gridCoord(float x, float size, float spacing) { return (x - SUMYEON_GRID_ORIGIN * size)"),
            std::string::npos);
  EXPECT_NE(readSource("src/gpu/gl_program.cpp").find("bits(\"SUMYEON_GRID_ORIGIN\", kGridOrigin)"), std::string::npos);
  // Outside the prelude, u_spacing appears only as worldAt's or gridCoord's argument, and no
  // shader offsets by half the side by hand.
  const std::regex ownMap(R"(([-+] 0\.5 \* u_size|[-+] 0\.5\) \* u_size|u_size \+ 0\.5))");
  for (const char* name : {"capture", "displace", "imprint", "imprint_rim", "float_samples", "render_water_vs",
                           "render_water_fs", "render_caustics_vs"}) {
    std::string text = readSource(std::string("shaders/") + name + ".glsl");
    ASSERT_FALSE(text.empty()) << name;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      if (line.find("u_spacing") != std::string::npos && line.find("uniform float u_spacing") == std::string::npos) {
        EXPECT_TRUE(line.find("worldAt(") != std::string::npos || line.find("gridCoord(") != std::string::npos)
            << name << ": " << line;
      }
      EXPECT_FALSE(std::regex_search(line, ownMap)) << name << ": " << line;
    }
  }
}

// The mesh's defaults: the specs are the one source; the options structs, water-sim's options
// and its --help, and the action table's loadMesh row all give the specs' values, which are
// the documented ones (1 m, 500 kg/m^3, 8 spheres of 1..64).
TEST(MeshDefaults, EveryCopyIsTheSpecs) {
  EXPECT_EQ(meshSizeSpec().def, 1.0);
  EXPECT_EQ(meshDensitySpec().def, 500.0);
  EXPECT_EQ(sphereCountSpec().def, 8.0);
  EXPECT_EQ(sphereCountSpec().min, 1.0);
  EXPECT_EQ(sphereCountSpec().max, 64.0);
  CustomObjectOptions co;
  EXPECT_EQ(co.size, meshSizeSpec().def);
  EXPECT_EQ(co.density, meshDensitySpec().def);
  EXPECT_EQ(co.spheres, sphereCountSpec().def);
  EXPECT_EQ(MeshImportOptions{}.size, meshSizeSpec().def);
  EXPECT_EQ(SphereFitOptions{}.count, sphereCountSpec().def);
  SimOptions sim;
  EXPECT_EQ(sim.meshSize, meshSizeSpec().def);
  EXPECT_EQ(sim.meshDensity, meshDensitySpec().def);
  EXPECT_EQ(sim.meshSpheres, sphereCountSpec().def);
  std::string help = simUsage();
  EXPECT_NE(help.find("(default " + formatNumber(meshSizeSpec().def) + " m), --mesh-density D kg/m^3 (default " +
                      formatNumber(meshDensitySpec().def) + ")"),
            std::string::npos);
  EXPECT_NE(help.find("--mesh-spheres N (1..64, default " + formatNumber(sphereCountSpec().def) + ")"), std::string::npos);
  const ActionDef* load = findAction("loadMesh");
  ASSERT_NE(load, nullptr);
  Params p;
  int seen = 0;
  for (const ActionArg& a : load->args) {
    std::string name = a.name;
    double def = a.spec(p).def;
    double want = name == "size" ? co.size : name == "density" ? co.density : name == "spheres" ? co.spheres : -1;
    EXPECT_EQ(def, want) << name;
    seen += want >= 0 ? 1 : 0;
  }
  EXPECT_EQ(seen, 3);
}

}  // namespace
}  // namespace sumyeon
