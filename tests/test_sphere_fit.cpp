// Sphere sets from meshes (issue 10): the inside test, and coverage and excess of fitted sets
// on shapes whose answer is a closed form (sphere, box, capsule) or an independent analytic
// sampling (the capsule's own distance function, not its mesh).
#include <gtest/gtest.h>

#include <cstdio>
#include <ctime>

#include "core/fish_mesh.h"
#include "core/sphere_fit.h"
#include "mesh_fixtures.h"

using namespace sumyeon;
using namespace sumyeon::test;

namespace {

SphereFit fit(const TriMesh& m, int n, const char* method, int resolution = 64) {
  return fitWith(m, n, method, resolution);
}

double ballVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// Coverage and excess of spheres against an analytic solid, on a fine grid of its own (cell
// centres offset by a third of a cell from the library's), inside(p) given.
template <class Inside>
std::pair<double, double> analyticQuality(const std::vector<FitSphere>& s, glm::dvec3 lo, glm::dvec3 hi, double h,
                                          Inside inside) {
  for (const FitSphere& f : s) {
    lo = glm::min(lo, glm::dvec3(f.centre) - double(f.radius));
    hi = glm::max(hi, glm::dvec3(f.centre) + double(f.radius));
  }
  size_t mesh = 0, uni = 0, both = 0;
  for (double z = lo.z + h / 3; z < hi.z; z += h)
    for (double y = lo.y + h / 3; y < hi.y; y += h)
      for (double x = lo.x + h / 3; x < hi.x; x += h) {
        glm::dvec3 p(x, y, z);
        bool in = inside(p), u = false;
        for (const FitSphere& f : s) {
          glm::dvec3 d = p - glm::dvec3(f.centre);
          u = u || glm::dot(d, d) <= double(f.radius) * f.radius;
        }
        mesh += in;
        uni += u;
        both += in && u;
      }
  return {double(both) / mesh, double(uni - both) / uni};
}

}  // namespace

TEST(InsideTest, RaysThroughSharedEdgesAndVerticesCountOnce) {
  // The box's x faces are split along a diagonal: rays along x through points on either
  // diagonal meet that edge exactly. Each must still cross the box twice.
  TriMesh b = box(2, 2, 2);
  std::vector<glm::vec3> pts;
  for (float t : {-0.75f, -0.5f, 0.0f, 0.25f, 0.5f, 0.9f}) {
    pts.push_back({0, t, t});
    pts.push_back({0, t, -t});
    pts.push_back({0.3f, t, 0});   // through the edge between the y faces' triangles? no: inside
  }
  for (bool in : insidePoints(b, pts, true)) EXPECT_TRUE(in);
  // The octahedron: rays along x through its centre meet the vertices (+-1, 0, 0), where four
  // triangles meet, and through (0, t, 0) its edges.
  TriMesh o = octahedron(1);
  std::vector<glm::vec3> in = {{0, 0, 0}, {0.5f, 0, 0}, {-0.99f, 0, 0}, {0, 0.5f, 0}, {0, 0, -0.5f}, {0.1f, 0.2f, 0.3f}};
  std::vector<glm::vec3> out = {{1.5f, 0, 0}, {-1.5f, 0, 0}, {0, 1.5f, 0}, {0.5f, 0.5f, 0.5f}, {0, 0, 1.01f}};
  for (bool v : insidePoints(o, in, true)) EXPECT_TRUE(v);
  for (bool v : insidePoints(o, out, true)) EXPECT_FALSE(v);
  // The same answers from the open-mesh vote on the closed mesh.
  for (bool v : insidePoints(o, in, false)) EXPECT_TRUE(v);
  for (bool v : insidePoints(o, out, false)) EXPECT_FALSE(v);
}

TEST(InsideTest, RaysThroughAFanOfEdgesCountOnce) {
  // Rays along x through the tips of a body of revolution meet a vertex where `segments` edges
  // fan out in every direction, and rays through the rings' vertices meet two vertices: each
  // must count one crossing per surface they pass (the tie-break is one consistent shift).
  for (int segs : {5, 7, 12, 13}) {
    Profile p = sphereProfile(1.0, 6);
    TriMesh m = revolve(p, segs);
    std::vector<glm::vec3> in = {{0, 0, 0}, {0.5f, 0, 0}, {-0.9f, 0, 0}};
    std::vector<glm::vec3> out = {{1.5f, 0, 0}, {-1.5f, 0, 0}};
    for (int j = 0; j < segs; ++j) in.push_back({0.0f, m.positions[1 + size_t(j)].y, m.positions[1 + size_t(j)].z});
    for (bool v : insidePoints(m, in, true)) EXPECT_TRUE(v) << segs;
    for (bool v : insidePoints(m, out, true)) EXPECT_FALSE(v) << segs;
  }
}

TEST(InsideTest, OpenMeshesTakeTheMajorityOfSixVotes) {
  // A box without its +x and +y faces: a point inside has 4 of 6 votes (x: 1, y: 1, z: 2),
  // so the vote keeps the box's volume. Without +x, +y and +z: 3 of 6, not a majority.
  TriMesh b = box(1, 1, 1), two, three;
  two.positions = three.positions = b.positions;
  for (size_t t = 0; t < b.indices.size(); t += 3) {
    bool px = true, py = true, pz = true;
    for (int k = 0; k < 3; ++k) {
      glm::vec3 v = b.positions[b.indices[t + size_t(k)]];
      px = px && v.x > 0;
      py = py && v.y > 0;
      pz = pz && v.z > 0;
    }
    if (!px && !py) two.indices.insert(two.indices.end(), b.indices.begin() + long(t), b.indices.begin() + long(t) + 3);
    if (!px && !py && !pz) three.indices.insert(three.indices.end(), b.indices.begin() + long(t), b.indices.begin() + long(t) + 3);
  }
  ASSERT_EQ(two.triangles(), 8u);
  ASSERT_EQ(three.triangles(), 6u);
  EXPECT_NEAR(sampledVolume(two, false, 32), 1.0, 1e-9);
  EXPECT_EQ(sampledVolume(three, false, 32), 0.0);
}

TEST(InsideTest, SampledVolumeConvergesToTheClosedForm) {
  // The error of a sampled volume is a share of the cells the surface crosses: under
  // (surface area x h) / volume, and it shrinks with h.
  struct Shape {
    TriMesh m;
    double volume, area;
  };
  Profile sp = sphereProfile(0.5, 24);
  std::vector<Shape> shapes = {{box(1, 0.6f, 0.3f), 0.18, 2 * (0.6 + 0.3 + 0.18)},
                               {octahedron(0.5f), 4.0 / 3 * 0.125, 8 * std::sqrt(3.0) / 4 * 0.5},
                               {revolve(sp, 48), revolvedVolume(sp, 48), kPi}};
  for (const Shape& s : shapes)
    for (int res : {24, 48, 96}) {
      double h = 1.0 / res;
      EXPECT_NEAR(sampledVolume(s.m, true, res), s.volume, 0.5 * s.area * h) << res;
      EXPECT_NEAR(sampledVolume(s.m, false, res), s.volume, 0.5 * s.area * h) << res << " (vote)";
    }
}

TEST(SphereFit, OneSphereOnASphereIsTheSphere) {
  // Vertices lie at R: the bounding sphere is R about the centre; coverage 1, excess the
  // tessellation's deficit 1 - V_polyhedron / V_ball.
  for (auto [R, rings, segs] : {std::tuple<double, int, int>{0.5, 24, 48}, {2.0, 12, 16}, {0.1, 40, 80}}) {
    Profile p = sphereProfile(R, rings);
    TriMesh m = revolve(p, segs);
    for (int res : {48, 96}) {
      SphereFit f = fit(m, 1, "bisect", res);
      ASSERT_EQ(f.spheres.size(), 1u);
      EXPECT_NEAR(glm::length(f.spheres[0].centre), 0.0, 1e-6 * R);
      EXPECT_NEAR(f.spheres[0].radius, R, 1e-6 * R);
      double h = 2 * R / res, tol = 0.5 * 4 * kPi * R * R * h / ballVolume(R);  // area x h / volume
      EXPECT_NEAR(f.quality.coverage, 1.0, tol);
      EXPECT_NEAR(f.quality.excess, 1.0 - revolvedVolume(p, segs) / ballVolume(R), tol) << R << " " << res;
    }
  }
}

TEST(SphereFit, OneSphereOnABoxCircumscribesIt) {
  // R = half the diagonal; excess = 1 - abc / (4/3 pi R^3).
  for (auto [a, b, c] : {std::array<float, 3>{1, 1, 1}, {2, 1, 0.5f}, {1, 0.3f, 0.2f}}) {
    TriMesh m = box(a, b, c);
    double R = 0.5 * std::sqrt(double(a) * a + double(b) * b + double(c) * c);
    for (int res : {32, 96}) {
      SphereFit f = fit(m, 1, "bisect", res);
      ASSERT_EQ(f.spheres.size(), 1u);
      EXPECT_NEAR(f.spheres[0].radius, R, 1e-6 * R);
      double h = std::max({a, b, c}) / double(res);
      double area = 2 * (double(a) * b + double(b) * c + double(a) * c);
      EXPECT_NEAR(f.quality.coverage, 1.0, 0.5 * area * h / (double(a) * b * c));
      EXPECT_NEAR(f.quality.excess, 1.0 - double(a) * b * c / ballVolume(R), 0.5 * 4 * kPi * R * R * h / ballVolume(R))
          << a << "x" << b << "x" << c << " at " << res;
    }
  }
}

TEST(SphereFit, BisectedCapsuleMatchesItsSlicesClosedForm) {
  // A capsule (radius r, cylinder length L) cut into 2^k equal slabs along x: each slab's
  // sphere is centred on the axis at the slab's middle, radius to the slab's far rim. Its
  // coverage and excess are checked against the capsule's own distance function.
  for (auto [r, L] : {std::pair<double, double>{0.1, 0.8}, {0.2, 1.2}}) {
    Profile p = capsuleProfile(r, L, 16);
    TriMesh m = revolve(p, 64);
    double half = 0.5 * L + r;
    int res = 128;
    double h = 2 * half / res;
    for (int n : {2, 4}) {
      SphereFit f = fit(m, n, "bisect", res);
      ASSERT_EQ(f.spheres.size(), size_t(n));
      std::vector<double> centres;
      for (const FitSphere& s : f.spheres) {
        EXPECT_NEAR(s.centre.y, 0.0, 1e-6);
        EXPECT_NEAR(s.centre.z, 0.0, 1e-6);
        centres.push_back(s.centre.x);
      }
      std::sort(centres.begin(), centres.end());
      for (int i = 0; i < n; ++i) {
        double x0 = -half + 2 * half * i / n, x1 = x0 + 2 * half / n, mid = 0.5 * (x0 + x1);
        EXPECT_NEAR(centres[size_t(i)], mid, h) << "slab " << i << " of " << n;
        // The farthest point of capsule-in-slab from (mid, 0, 0): a rim corner or the cap.
        double far = 0;
        for (double x : {x0, x1}) {
          double cx = std::clamp(x, -0.5 * L, 0.5 * L);
          double rho2 = r * r - (x - cx) * (x - cx);
          if (rho2 >= 0) far = std::max(far, std::sqrt((x - mid) * (x - mid) + rho2));
        }
        for (const FitSphere& s : f.spheres)
          if (std::fabs(s.centre.x - mid) < h) {
            EXPECT_NEAR(s.radius, far, 1.5 * h) << "slab " << i << " of " << n;
          }
      }
      auto capsule = [&](glm::dvec3 q) {
        double cx = std::clamp(q.x, -0.5 * L, 0.5 * L);
        return (q.x - cx) * (q.x - cx) + q.y * q.y + q.z * q.z <= r * r;
      };
      auto [cov, exc] = analyticQuality(f.spheres, {-half, -r, -r}, {half, r, r}, h / 2, capsule);
      // The mesh's 64-gon cross-section has 1 - sin(2pi/64)/(2pi/64) = 0.16% less area.
      double tol = 0.5 * (2 * kPi * r * L + 4 * kPi * r * r) * h / (kPi * r * r * (L + 4.0 / 3 * r)) + 0.002;
      EXPECT_NEAR(f.quality.coverage, cov, tol) << n;
      EXPECT_NEAR(f.quality.excess, exc, tol) << n;
      EXPECT_GT(cov, 1.0 - tol);
    }
  }
}

TEST(SphereFit, InscribedCapsuleSpheresLieOnTheAxisInside) {
  // Inscribed spheres on a capsule: centres on the axis, radius the analytic distance to the
  // surface, no excess; coverage grows, bounded by n balls' volume.
  double r = 0.1, L = 0.8;
  Profile p = capsuleProfile(r, L, 16);
  TriMesh m = revolve(p, 64);
  int res = 128;
  double h = (L + 2 * r) / res;
  double prev = 0;
  for (int n : {1, 2, 4, 8, 16}) {
    SphereFit f = fit(m, n, "inscribed", res);
    ASSERT_EQ(f.spheres.size(), size_t(n));
    for (const FitSphere& s : f.spheres) {
      // On the medial axis up to the grid (its samples straddle the axis), and the radius is
      // the distance to the surface: r minus the distance to the axis segment, less at most
      // the tessellation's deficit (the 64-gon's and the 16-ring caps').
      EXPECT_LT(std::hypot(s.centre.y, s.centre.z), 2 * h);
      double cx = std::clamp(double(s.centre.x), -0.5 * L, 0.5 * L);
      double dseg = std::sqrt((s.centre.x - cx) * (s.centre.x - cx) + double(s.centre.y) * s.centre.y +
                              double(s.centre.z) * s.centre.z);
      EXPECT_LE(s.radius, r - dseg + 1e-6);
      EXPECT_GE(s.radius, r - dseg - r * (2 - std::cos(kPi / 64) - std::cos(kPi / 32)) - 1e-5);
    }
    EXPECT_LT(f.quality.excess, 0.01) << n;
    EXPECT_GE(f.quality.coverage, prev) << n;  // greedy sets nest: n spheres are the first n of n+1
    prev = f.quality.coverage;
    // The union of n spheres of radius r, centres >= 2r apart, is at most n balls; and it
    // covers at least n balls' worth minus overlap when they fit: here n r-balls cover
    // min(1, n * ball / capsule) up to the overlaps the greedy leaves.
    double upper = std::min(1.0, n * ballVolume(r) / (kPi * r * r * (L + 4.0 / 3 * r)));
    EXPECT_LE(f.quality.coverage, upper + 0.02) << n;
  }
  EXPECT_GT(prev, 0.8);
}

TEST(SphereFit, MoreSpheresNeverLoseCoverage) {
  // bisect: every inside sample of the fit's grid is in its cell's sphere, so coverage on that
  // grid is 1 for every N (measured on another grid, 1 up to a cell); excess falls overall
  // (bounding spheres of a flattened body keep some: the fish stays near 0.45).
  // inscribed: the sets nest, so coverage does not fall.
  Profile p = capsuleProfile(0.15, 0.5, 8);
  std::vector<TriMesh> meshes = {box(1, 0.4f, 0.2f), revolve(p, 24), fishTriMesh()};
  for (size_t i = 0; i < meshes.size(); ++i) {
    double prevInscribed = 0, firstExcess = 0, lastExcess = 0;
    std::vector<FitSphere> before;
    for (int n : {1, 2, 3, 5, 8, 16, 32}) {
      SphereFit b = fit(meshes[i], n, "bisect");
      EXPECT_GT(measureSpheres(meshes[i], b.spheres, 96).coverage, 0.98) << i << " n " << n;
      if (n == 1) firstExcess = b.quality.excess;
      lastExcess = b.quality.excess;
      SphereFit g = fit(meshes[i], n, "inscribed");
      EXPECT_GE(g.quality.coverage, prevInscribed) << i << " n " << n;
      for (size_t k = 0; k < before.size() && k < g.spheres.size(); ++k) {
        EXPECT_EQ(g.spheres[k].centre, before[k].centre);
        EXPECT_EQ(g.spheres[k].radius, before[k].radius);
      }
      prevInscribed = g.quality.coverage;
      before = g.spheres;
    }
    EXPECT_LT(lastExcess, 0.6 * firstExcess) << i;
  }
}

TEST(SphereFit, SetsAreDeterministic) {
  TriMesh f = fishTriMesh();
  for (const char* method : {"bisect", "inscribed"}) {
    SphereFit a = fit(f, 8, method), b = fit(f, 8, method);
    ASSERT_EQ(a.spheres.size(), b.spheres.size());
    for (size_t i = 0; i < a.spheres.size(); ++i) {
      EXPECT_EQ(a.spheres[i].centre, b.spheres[i].centre);
      EXPECT_EQ(a.spheres[i].radius, b.spheres[i].radius);
    }
  }
}

TEST(SphereFit, BadOptionsNameTheirRange) {
  TriMesh m = box(1, 1, 1);
  SphereFitOptions o;
  for (int n : {0, -3, 65}) {
    o.count = n;
    std::string e = fitSpheres(m, o).error;
    EXPECT_NE(e.find("sphereCount"), std::string::npos) << e;
    EXPECT_NE(e.find("[1, 64]"), std::string::npos) << e;
  }
  o = {};
  o.resolution = 4;
  EXPECT_NE(fitSpheres(m, o).error.find("resolution: '4' is out of range [8, 256]"), std::string::npos);
  o = {};
  o.method = "octree\n";
  std::string e = fitSpheres(m, o).error;
  EXPECT_NE(e.find("'octree\\n' is not one of inscribed|bisect"), std::string::npos) << e;
  EXPECT_NE(fitSpheres(TriMesh{}, {}).error.find("no triangles"), std::string::npos);
  // A flat sheet (closed two-sided, zero volume) has no inside sample.
  TriMesh sheet;
  sheet.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  sheet.indices = {0, 1, 2, 0, 2, 1};
  EXPECT_NE(fitSpheres(sheet, {}).error.find("encloses no sample"), std::string::npos);
}

TEST(SphereFit, FishMeshIsClosedAndItsSetsCoverIt) {
  // Welded, the renderer's fish is closed (its fins are two-sided sheets) and outward.
  TriMesh f = fishTriMesh();
  EXPECT_TRUE(isClosed(f));
  double v = signedVolume(f);
  EXPECT_GT(v, 0.0);
  EXPECT_NEAR(sampledVolume(f, true, 128), v, 0.03 * v);
  double prev = 0;
  for (int n : {3, 8, 16}) {
    const std::vector<FitSphere>& s = fishSphereSet(n);
    EXPECT_EQ(s.size(), size_t(n));
    EXPECT_EQ(&s, &fishSphereSet(n)) << "cached";
    SphereSetQuality q = measureSpheres(f, s);
    EXPECT_LT(q.excess, 0.005);
    EXPECT_GT(q.coverage, prev);
    prev = q.coverage;
    // Inscribed: every sphere inside the body, its radius the distance to the surface.
    for (const FitSphere& b : s) EXPECT_LE(b.radius, 0.13f * 0.7f + 0.012f);
  }
  EXPECT_GT(prev, 0.6);
}

TEST(SphereFit, SixteenSpheresOfFiveThousandTrianglesInUnderASecond) {
  // The page fits on drop. A 5,000-triangle sphere (51 bands of 50), resolution 64, CPU time
  // (the machine may be shared): under 1 s each, 20 s under the sanitizers.
  Profile p = sphereProfile(0.5, 51);
  TriMesh m = revolve(p, 50);
  ASSERT_NEAR(double(m.triangles()), 5000, 100);
#ifdef SUMYEON_SANITIZED
  const double limit = 20.0;
#else
  const double limit = 1.0;
#endif
  for (const char* method : {"inscribed", "bisect"}) {
    std::clock_t t0 = std::clock();
    SphereFit f = fit(m, 16, method, 64);
    double s = double(std::clock() - t0) / CLOCKS_PER_SEC;
    EXPECT_EQ(f.spheres.size(), 16u);
    EXPECT_LT(s, limit) << method;
    std::printf("16 spheres (%s) of %zu triangles: %.0f ms CPU\n", method, m.triangles(), 1000 * s);
  }
}
