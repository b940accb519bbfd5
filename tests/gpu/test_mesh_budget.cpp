// The frame budget's floor on the water mesh (issue 20, item 2): the adaptive controller may
// ask for a coarser mesh, but the drawn one keeps at least half the field's cells a side and
// cells no wider than half the shell's radius. Expected cells from the rule written out here:
// the full mesh is min(n - 1, 511) cells, each level halves it.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/water_renderer.h"

namespace sumyeon {
namespace {

// The spacing of a mesh of `cells` cells over a square of side `size`.
float spacing(float size, int cells) { return size / static_cast<float>(cells); }

TEST(MeshBudget, NeverCoarserThanHalfTheGrid) {
  // A shell so large that only the half-grid rule binds.
  for (int n : {64, 128, 256, 512}) {
    // Half the field's n vertices a side is n/2 vertices, n/2 - 1 cells (the mesh never goes
    // below 32 cells).
    int full = n - 1, half = std::max(32, n / 2 - 1);
    EXPECT_EQ(WaterRenderer::meshCellsFor(n, WaterRenderer::levelFor(n, 20.0f, 100.0f, 3)), half) << n;
    EXPECT_EQ(WaterRenderer::meshCellsFor(n, WaterRenderer::levelFor(n, 20.0f, 100.0f, 0)), full) << n;
  }
  // Grid 1024 draws 511 cells at level 0, already half of 1023: no coarser.
  EXPECT_EQ(WaterRenderer::levelFor(1024, 20.0f, 100.0f, 3), 0);
  EXPECT_EQ(WaterRenderer::levelFor(4096, 20.0f, 100.0f, 3), 0);
}

TEST(MeshBudget, CellsNoWiderThanHalfTheShellRadius) {
  struct Case { int n; float size, radius; int expectedCells; };
  const Case cases[] = {
      {256, 20.0f, 0.25f, 255},  // the default page: 20 / 127 = 0.157 m > 0.125: the full mesh
      {256, 20.0f, 0.40f, 127},  // 0.157 <= 0.20: half
      {256, 10.0f, 0.25f, 127},  // 10 / 127 = 0.079 <= 0.125: half
      {128, 20.0f, 1.00f, 63},   // 20 / 63 = 0.317 <= 0.5: half
      {128, 20.0f, 0.50f, 127},  // 0.317 > 0.25: full
      {512, 20.0f, 0.10f, 511},  // 20 / 255 = 0.078 > 0.05: full
  };
  for (const Case& c : cases) {
    int cells = WaterRenderer::meshCellsFor(c.n, WaterRenderer::levelFor(c.n, c.size, c.radius, 3));
    EXPECT_EQ(cells, c.expectedCells) << c.n << " " << c.size << " " << c.radius;
    if (cells < c.n - 1) {
      EXPECT_LE(spacing(c.size, cells), 0.5f * c.radius);
    }
    EXPECT_GE(2 * (cells + 1), c.n);
  }
}

}  // namespace
}  // namespace sumyeon
