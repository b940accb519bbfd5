// The caustics pass (render/caustics.h) against physics that does not come from it: flat
// water lights the floor evenly (brightness 1 everywhere), light is conserved (the mean
// brightness over the floor stays 1 under a gentle wave), and for a wave along x the
// brightness at a floor point is 1 / |dX/dx|, X(x) the floor point a ray entering at x
// reaches, computed here with the vector form of Snell's law and a root search.
#include <cmath>
#include <cstdio>
#include <vector>

#include "gpu/field_uploader.h"
#include "gpu_test_env.h"
#include "render/caustics.h"
#include "render/mesh_shapes.h"

namespace sumyeon::test {
namespace {

constexpr double kIor = 1.333;  // water; the reference's own constant

struct Wave {
  double amplitude, wavelength;  // metres; h = A sin(k x)
  double h(double x) const { return amplitude * std::sin(k() * x); }
  double slope(double x) const { return amplitude * k() * std::cos(k() * x); }
  double k() const { return 2.0 * 3.14159265358979 / wavelength; }
};

std::vector<float> sample(const Wave& w, int n, float size) {
  std::vector<float> h(static_cast<size_t>(n) * n);
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) h[static_cast<size_t>(row) * n + col] = static_cast<float>(w.h(-0.5 * size + col * size / (n - 1.0)));
  return h;
}

// Snell's law in vector form: the direction d (unit) entering a medium denser by `eta`
// through the surface of unit normal n (pointing back against d).
void refractRay(const double d[3], const double n[3], double out[3]) {
  double eta = 1.0 / kIor, c = -(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]);
  double s = std::sqrt(1.0 - eta * eta * (1.0 - c * c));
  for (int i = 0; i < 3; ++i) out[i] = eta * d[i] + (eta * c - s) * n[i];
}

// X(x): where a sunray entering at world x meets the floor, less the flat water's shift.
double floorX(const Wave& w, double x, const glm::vec3& sun) {
  double d[3] = {-sun.x, -sun.y, -sun.z}, flat[3] = {0, 1, 0}, r0[3], r[3];
  double m = std::hypot(w.slope(x), 1.0), n[3] = {-w.slope(x) / m, 1.0 / m, 0.0};
  refractRay(d, n, r);
  refractRay(d, flat, r0);
  return x + r[0] * (w.h(x) + kPoolDepth) / -r[1] - r0[0] * kPoolDepth / -r0[1];
}

struct PassResult {
  std::vector<float> brightness;
  int side = 0;
  glm::vec3 sun;
};

PassResult runPass(const std::vector<float>& heights, int n, float size) {
  FieldUploader field;
  EXPECT_EQ(field.upload(heights, n), "");
  Caustics caustics;
  EXPECT_EQ(caustics.build(), "");
  FrameView view;
  view.width = view.height = 1024;
  caustics.update(view, field.texture(), n, size, kPoolDepth);
  PassResult run;
  caustics.readBrightness(run.brightness);
  run.side = caustics.side();
  run.sun = view.sun;
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  return run;
}

double mean(const std::vector<float>& v) {
  double s = 0.0;
  for (float x : v) s += x;
  return s / static_cast<double>(v.size());
}

TEST(GpuCaustics, FlatWaterLightsTheFloorEvenly) {
  SUMYEON_REQUIRE_GL();
  for (int n : {33, 64, 257})
    for (float size : {8.0f, 20.0f}) {
      PassResult run = runPass(std::vector<float>(static_cast<size_t>(n) * n, 0.0f), n, size);
      ASSERT_EQ(run.brightness.size(), static_cast<size_t>(run.side) * run.side);
      double worst = 0.0;
      for (float b : run.brightness) worst = std::max(worst, std::fabs(b - 1.0));
      EXPECT_LT(worst, 0.01) << "grid " << n << ", size " << size << ", texture " << run.side;
    }
}

TEST(GpuCaustics, TextureSideFollowsTheGridAndTheViewport) {
  // Four texels per mesh cell (the grid: the field's cells up to 256), a power of two from 64
  // up to the larger side, at most 1024 halved per level of the frame budget.
  EXPECT_EQ(Caustics::textureSideFor(33, 1024, 768), 128);
  EXPECT_EQ(Caustics::textureSideFor(64, 1024, 768), 256);
  EXPECT_EQ(Caustics::textureSideFor(256, 1024, 768), 1024);
  EXPECT_EQ(Caustics::textureSideFor(4096, 1024, 768), 1024);
  EXPECT_EQ(Caustics::textureSideFor(256, 1366, 768), 1024);
  EXPECT_EQ(Caustics::textureSideFor(256, 200, 150), 256);
  EXPECT_EQ(Caustics::textureSideFor(256, 64, 48), 64);
  // The frame budget's levels: 127, 64 and 64 cells (never fewer); 512, 256 and 128 texels.
  EXPECT_EQ(Caustics::meshCellsFor(256, 1), 127);
  EXPECT_EQ(Caustics::meshCellsFor(256, 2), 64);
  EXPECT_EQ(Caustics::meshCellsFor(256, 3), 64);
  EXPECT_EQ(Caustics::textureSideFor(256, 870, 653, 1), 512);
  EXPECT_EQ(Caustics::textureSideFor(256, 717, 538, 2), 256);
  EXPECT_EQ(Caustics::textureSideFor(256, 410, 307, 3), 128);
}

// Light is conserved: what the waves focus in one place they take from another.
TEST(GpuCaustics, GentleWaveKeepsTheMeanBrightness) {
  SUMYEON_REQUIRE_GL();
  struct Case { int n; float size; Wave wave; };
  for (const Case& c : {Case{129, 20.0f, {0.03, 5.0}}, Case{257, 20.0f, {0.02, 4.0}},
                        Case{100, 10.0f, {0.01, 2.5}}}) {
    PassResult run = runPass(sample(c.wave, c.n, c.size), c.n, c.size);
    double m = mean(run.brightness), var = 0.0;
    for (float b : run.brightness) var += (b - m) * (b - m);
    var /= static_cast<double>(run.brightness.size());
    EXPECT_NEAR(m, 1.0, 0.01) << "grid " << c.n << ", wavelength " << c.wave.wavelength;
    EXPECT_GT(std::sqrt(var), 0.05) << "the wave focuses the light (grid " << c.n << ")";
  }
}

// Along a row of the texture, each texel against 1 / |dX/dx| at the x whose ray lands there.
TEST(GpuCaustics, BrightnessIsTheInverseStretchOfTheRefractedRays) {
  SUMYEON_REQUIRE_GL();
  struct Case { int n; float size; Wave wave; };
  for (const Case& c : {Case{257, 20.0f, {0.06, 5.0}}, Case{129, 12.0f, {0.025, 3.0}}}) {
    PassResult run = runPass(sample(c.wave, c.n, c.size), c.n, c.size);
    int row = run.side / 2;
    double worst = 0.0, peak = 0.0, low = 10.0;
    for (int col = run.side / 8; col < run.side * 7 / 8; ++col) {
      double q = (col + 0.5) / run.side * c.size - 0.5 * c.size;
      // X is increasing (no folds for these gentle waves): bisection for X(x) = q.
      double a = q - 0.25 * c.size, b = q + 0.25 * c.size;
      for (int it = 0; it < 80; ++it) {
        double mid = 0.5 * (a + b);
        (floorX(c.wave, mid, run.sun) < q ? a : b) = mid;
      }
      double x = 0.5 * (a + b), e = 1e-4;
      double stretch = (floorX(c.wave, x + e, run.sun) - floorX(c.wave, x - e, run.sun)) / (2 * e);
      double expected = 1.0 / std::fabs(stretch);
      peak = std::max(peak, expected);
      low = std::min(low, expected);
      double got = run.brightness[static_cast<size_t>(row) * run.side + col];
      worst = std::max(worst, std::fabs(got - expected) / expected);
    }
    EXPECT_GT(peak, 1.15) << "the case must focus light";
    EXPECT_LT(low, 0.9) << "and spread it";
    std::printf("grid %d size %.0f: brightness %.3f to %.3f, worst relative error %.4f\n", c.n, c.size, low, peak, worst);
    EXPECT_LT(worst, 0.03) << "grid " << c.n << ", size " << c.size << ": worst relative error";
  }
}

}  // namespace
}  // namespace sumyeon::test
