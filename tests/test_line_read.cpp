// Issue 11: the line read (core/line_read.h) and the imprint's scratch memory. Expected
// values from closed forms: a field h(col, row) = 1000 col + row read back by rows and
// columns, a plane a x + b z + c (which bilinear interpolation reproduces exactly up to
// rounding) sampled along segments at several angles and grids.
#include <gtest/gtest.h>

#include <cmath>

#include "core/line_read.h"
#include "core/water_backend.h"

namespace sumyeon {
namespace {

FieldState fieldOf(int n, float size, double (*f)(double x, double z, int col, int row)) {
  FieldState s = FieldState::atRest(n);
  float spacing = size / static_cast<float>(n - 1);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c)
      s.current[static_cast<size_t>(r) * n + c] =
          static_cast<float>(f(-0.5 * size + c * spacing, -0.5 * size + r * spacing, c, r));
  return s;
}

// A backend that has only the whole field: the base class's fallback readCorners.
class WholeFieldOnly final : public WaterBackend {
 public:
  explicit WholeFieldOnly(CpuWater& w) : w_(w) {}
  const char* name() const override { return "whole"; }
  void reset(int n, float size) override { w_.reset(n, size); }
  void capture(const std::vector<CaptureDisk>& d) override { w_.capture(d); }
  void imprint(const std::vector<Imprint>& i, const ImprintOptions& o) override { w_.imprint(i, o); }
  void displace(const std::vector<Displacement>& d, float sign, float soft) override { w_.displace(d, sign, soft); }
  void convolve(const StepOptions& o) override { w_.convolve(o); }
  void readHeights(std::vector<float>& out) override { w_.readHeights(out); }
  FieldState readState() override { return w_.readState(); }
  std::string writeState(const FieldState& s) override { return w_.writeState(s); }

 private:
  CpuWater& w_;
};

TEST(LineRead, RowsAndColumnsAreTheFieldsOwnFloats) {
  for (int n : {8, 33, 100, 257}) {
    CpuWater w(n, 10.0f);
    ASSERT_EQ(w.writeState(fieldOf(n, 10.0f, [](double, double, int c, int r) { return 1000.0 * c + r; })), "");
    WholeFieldOnly whole(w);
    for (int index : {0, 1, n / 2, n - 2, n - 1}) {
      LineSpec row{LineSpec::Kind::Row, index};
      LineSpec col{LineSpec::Kind::Column, index};
      ASSERT_EQ(checkLine(row, n, "line"), "");
      std::vector<double> a = readLine(w, row, n, 10.0f), b = readLine(w, col, n, 10.0f);
      std::vector<double> a2 = readLine(whole, row, n, 10.0f);
      ASSERT_EQ(a.size(), static_cast<size_t>(n));
      ASSERT_EQ(b.size(), static_cast<size_t>(n));
      for (int k = 0; k < n; ++k) {
        EXPECT_EQ(a[k], 1000.0 * k + index) << "grid " << n << " row " << index << " at " << k;
        EXPECT_EQ(b[k], 1000.0 * index + k) << "grid " << n << " column " << index << " at " << k;
        EXPECT_EQ(a2[k], a[k]) << "the whole-field fallback agrees";
      }
    }
  }
}

TEST(LineRead, SegmentSamplesAPlaneExactly) {
  const float size = 8.0f;
  for (int n : {9, 64, 129}) {
    CpuWater w(n, size);
    ASSERT_EQ(w.writeState(fieldOf(n, size, [](double x, double z, int, int) { return 0.01 * x - 0.02 * z + 0.3; })), "");
    for (double angle : {0.0, 0.3, 0.7853981633974483, 1.5707963267948966, 2.5, 4.0}) {
      // Through the centre, from edge to edge and beyond (points off the square are NaN).
      double dx = std::cos(angle), dz = std::sin(angle), reach = 6.0;
      LineSpec s;
      s.kind = LineSpec::Kind::Segment;
      s.x0 = -reach * dx; s.z0 = -reach * dz; s.x1 = reach * dx; s.z1 = reach * dz;
      s.samples = 301;
      ASSERT_EQ(checkLine(s, n, "line"), "");
      std::vector<double> v = readLine(w, s, n, size);
      ASSERT_EQ(v.size(), 301u);
      int inside = 0;
      for (int k = 0; k < s.samples; ++k) {
        double t = k / 300.0, x = s.x0 + (s.x1 - s.x0) * t, z = s.z0 + (s.z1 - s.z0) * t;
        bool in = std::fabs(x) <= size / 2 && std::fabs(z) <= size / 2;
        if (std::fabs(std::fabs(x) - size / 2) < 1e-9 || std::fabs(std::fabs(z) - size / 2) < 1e-9) continue;  // on the edge
        if (!in) { EXPECT_TRUE(std::isnan(v[k])) << "off the square at " << x << ", " << z; continue; }
        ++inside;
        EXPECT_NEAR(v[k], 0.01 * x - 0.02 * z + 0.3, 2e-7) << "grid " << n << " angle " << angle << " at " << x << ", " << z;
      }
      EXPECT_GT(inside, 150);
    }
    // The corners of the square themselves are inside, and take the corner vertices.
    LineSpec c{LineSpec::Kind::Segment, 0, -size / 2.0, -size / 2.0, size / 2.0, size / 2.0, 2};
    std::vector<double> v = readLine(w, c, n, size);
    EXPECT_NEAR(v[0], 0.01 * -4 - 0.02 * -4 + 0.3, 1e-7);
    EXPECT_NEAR(v[1], 0.01 * 4 - 0.02 * 4 + 0.3, 1e-7);
  }
}

TEST(LineRead, BadSpecsNameTheParameterAndRange) {
  LineSpec r{LineSpec::Kind::Row, 64};
  EXPECT_EQ(checkLine(r, 64, "line"), "line: row '64' is out of range: an integer in [0, 63] (the grid is 64)");
  LineSpec c{LineSpec::Kind::Column, -1};
  EXPECT_NE(checkLine(c, 64, "line").find("column '-1' is out of range"), std::string::npos);
  LineSpec s{LineSpec::Kind::Segment, 0, 0, 0, 1, 1, 0};
  EXPECT_NE(checkLine(s, 64, "line").find("samples '0' is out of range: an integer in [1, 8192]"), std::string::npos);
  s.samples = 3;
  s.z1 = std::nan("");
  EXPECT_NE(checkLine(s, 64, "line").find("z1 is not a finite number"), std::string::npos);
}

// Issue 11: the imprint's scratch follows the footprint box: the same sphere at the same
// spacing takes the same scratch on a 129, a 513 and a 2049 grid, and none before a contact.
TEST(ImprintScratch, DoesNotGrowWithTheGrid) {
  const float spacing = 0.05f, radius = 0.5f;
  std::vector<size_t> bytes;
  for (int n : {129, 513, 2049}) {
    float size = spacing * static_cast<float>(n - 1);
    CpuWater w(n, size);
    EXPECT_EQ(w.scratchBytes(), 0u) << "no body, no scratch (grid " << n << ")";
    ImprintOptions o;
    o.keepVolume = true;
    o.softness = 1.5f;
    w.imprint({{0.3f, 0.1f, -0.2f, radius, -1.0f, 0.0f, 0.0f}}, o);
    bytes.push_back(w.scratchBytes());
    // The box: the footprint's diameter in cells plus its soft edge, 8 floats a cell.
    double side = 2.0 * radius / spacing + 8.0;
    EXPECT_GT(w.scratchBytes(), 0u);
    EXPECT_LE(static_cast<double>(w.scratchBytes()), side * side * 8 * 4) << "grid " << n;
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[1], bytes[2]);
}

}  // namespace
}  // namespace sumyeon
