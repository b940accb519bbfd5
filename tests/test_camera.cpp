// The orbit camera (src/render/camera.h; issue 20): the default view frames where the default
// shot lands with the cannon in view, on the default page and on a phone; a drag from above
// stops at the surface and only a second one goes under; the distance cut under the water
// comes back above it; frame() (the page's resetView()) gives the default view back.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "core/bodies.h"
#include "core/params.h"
#include "render/camera.h"

namespace sumyeon {
namespace {

constexpr float kPi = 3.14159265f;
constexpr float kDeg = kPi / 180.0f;
// The canvas on the default page at 1366 x 768 (the panel takes 340 px beside it), on a
// 390 x 844 phone (the view above the panel), and a 16:9 window (the native one).
constexpr float kPageAspect = 1026.0f / 768.0f;
constexpr float kPhoneAspect = 390.0f / 490.0f;
constexpr float kWideAspect = 16.0f / 9.0f;

std::optional<glm::vec3> defaultLanding(const Params& p) { return predictShot(shotFrom(p), p.size(), p.dt()).landing; }

OrbitCamera framed(const Params& p = Params{}) {
  OrbitCamera c;
  c.frame(p.size(), defaultLanding(p));
  return c;
}

// The point in normalised device coordinates ([-1, 1] across the view), w its depth.
glm::vec4 project(const OrbitCamera& c, float aspect, glm::vec3 p) {
  glm::vec4 clip = c.projection(aspect) * c.view() * glm::vec4(p, 1.0f);
  return {clip.x / clip.w, clip.y / clip.w, clip.z / clip.w, clip.w};
}
bool inView(const OrbitCamera& c, float aspect, glm::vec3 p, float margin = 1.0f) {
  glm::vec4 n = project(c, aspect, p);
  return n.w > 0.0f && std::abs(n.x) <= margin && std::abs(n.y) <= margin;
}

// Where the ray through the view's point (u, v) meets the rest level.
glm::vec3 onWater(const OrbitCamera& c, float aspect, float u, float v) {
  Ray r = c.rayThrough(u, v, aspect);
  return r.origin + (-r.origin.y / r.direction.y) * r.direction;
}

// The water seen across the view on the row through `p` (metres from edge to edge), from the
// rays through that row's two ends.
float widthAcross(const OrbitCamera& c, float aspect, glm::vec3 p) {
  float v = 0.5f * (1.0f - project(c, aspect, p).y);
  return glm::length(onWater(c, aspect, 1.0f, v) - onWater(c, aspect, 0.0f, v));
}

// The same from the test's own geometry: a level row of the view meets the water along a
// line at one depth from the eye, seen at the view's horizontal angle (45 degrees vertically,
// widened for views narrower than 4:3 to a 4:3 one's width).
float expectedWidth(const OrbitCamera& c, float aspect, glm::vec3 p) {
  glm::vec3 forward = glm::normalize(c.target - c.eye());
  float depth = glm::dot(p - c.eye(), forward);
  float tanHalfX = std::tan(22.5f * kDeg) * std::max(aspect, 1.33f);
  return 2.0f * depth * tanHalfX;
}

TEST(Camera, DefaultViewFramesTheLandingOfTheDefaultShot) {
  Params p;
  std::optional<glm::vec3> landing = defaultLanding(p);
  ASSERT_TRUE(landing.has_value());
  glm::vec3 at(landing->x, 0.0f, landing->z);
  OrbitCamera c = framed(p);
  for (float aspect : {kPageAspect, kPhoneAspect, kWideAspect}) {
    SCOPED_TRACE(aspect);
    // The landing point and the column over it (1.5 m) well inside the view.
    EXPECT_TRUE(inView(c, aspect, at, 0.8f)) << project(c, aspect, at).x << ", " << project(c, aspect, at).y;
    EXPECT_TRUE(inView(c, aspect, at + glm::vec3(0, 1.5f, 0), 0.8f));
    float width = widthAcross(c, aspect, at);
    EXPECT_NEAR(width, expectedWidth(c, aspect, at), 0.01f * width);
    EXPECT_GE(width, 6.0f);
    EXPECT_LE(width, 12.0f);
    // The cannon: its pivot, the barrel above it and the platform's front corners.
    glm::vec3 pivot = cannonPivot(p.size());
    for (glm::vec3 q : {pivot, pivot + glm::vec3(0, 0.8f, 0), pivot + glm::vec3(-1.4f, -0.65f, 0), pivot + glm::vec3(1.4f, -0.65f, 0)})
      EXPECT_TRUE(inView(c, aspect, q, 0.95f)) << q.x << ", " << q.y << ", " << q.z;
  }
  // On the default page, the landing area some 8 to 10 m across (the student saw 23 m).
  float width = widthAcross(c, kPageAspect, at);
  EXPECT_GE(width, 8.0f);
  EXPECT_LE(width, 10.0f);
  EXPECT_LT(glm::length(c.eye() - at), 12.0f);
  EXPECT_GT(c.eye().y, 0.0f);
}

TEST(Camera, DefaultViewShowsTheFishLeapOnAPhone) {
  Params p;
  OrbitCamera c = framed(p);
  // The page's fish (actions: PageFishX/Z, heading PageFishHeading) from its spot, up and
  // back into the water: a ballistic arc from 0.7 m deep.
  float x = static_cast<float>(actionSpec(ActionValue::PageFishX).def) * p.size();
  float z = static_cast<float>(actionSpec(ActionValue::PageFishZ).def) * p.size();
  float heading = static_cast<float>(actionSpec(ActionValue::PageFishHeading).def) * kDeg;
  float speed = static_cast<float>(p.value(ParamId::FishSpeed)), angle = static_cast<float>(p.value(ParamId::FishAngle)) * kDeg;
  float vy = speed * std::sin(angle), vh = speed * std::cos(angle), y0 = -0.7f;
  float down = (vy + std::sqrt(vy * vy + 2.0f * 9.81f * y0)) / 9.81f;  // back at the rest level
  for (float aspect : {kPhoneAspect, 390.0f / 844.0f, kPageAspect}) {
    for (float t : {0.0f, 0.25f * down, vy / 9.81f, down}) {
      glm::vec3 q(x + vh * t * std::sin(heading), std::max(0.0f, y0 + vy * t - 4.905f * t * t), z + vh * t * std::cos(heading));
      EXPECT_TRUE(inView(c, aspect, q, 0.9f)) << "aspect " << aspect << " t " << t;
    }
  }
}

TEST(Camera, DefaultViewFollowsTheSquareAndItsShot) {
  for (double size : {8.0, 50.0, 200.0}) {
    SCOPED_TRACE(size);
    Params p;
    ASSERT_EQ(p.set(ParamId::Size, size), "");
    OrbitCamera c = framed(p);
    std::optional<glm::vec3> landing = defaultLanding(p);
    bool onSquare = landing && std::abs(landing->x) < 0.5 * size && std::abs(landing->z) < 0.5 * size;
    glm::vec3 at = onSquare ? glm::vec3(landing->x, 0.0f, landing->z) : glm::vec3(0.0f);
    EXPECT_TRUE(inView(c, kPageAspect, at, 0.8f));
    EXPECT_TRUE(inView(c, kPageAspect, cannonPivot(p.size()), 0.95f));
  }
  // No landing point (a shot that leaves the square): the square's middle.
  OrbitCamera c;
  c.frame(20.0f, std::nullopt);
  EXPECT_TRUE(inView(c, kPageAspect, glm::vec3(0.0f), 0.8f));
}

// A drag of `steps` moves of dy each (viewport fractions; dy < 0 takes the eye down).
void drag(OrbitCamera& c, int steps, float dy, float dx = 0.0f) {
  c.beginDrag();
  for (int i = 0; i < steps; ++i) c.orbit(dx, dy);
}

TEST(Camera, OneDragFromAboveStopsAtTheSurface) {
  OrbitCamera c = framed();
  c.allowUnderwater(true);
  float d0 = c.distance;
  drag(c, 200, -0.01f);  // two viewport heights down: far past the horizon
  EXPECT_NEAR(c.pitch, OrbitCamera::surfacePitch(), 1e-6f);
  EXPECT_GT(c.eye().y, 0.0f);
  EXPECT_FLOAT_EQ(c.distance, d0);
  // Back up a little in another drag, then down again: it stops there again.
  drag(c, 5, 0.01f);
  EXPECT_GT(c.pitch, OrbitCamera::surfacePitch());
  drag(c, 100, -0.01f);
  EXPECT_NEAR(c.pitch, OrbitCamera::surfacePitch(), 1e-6f);
  // A new drag from the stop goes under.
  drag(c, 30, -0.01f);
  EXPECT_LT(c.pitch, -20.0f * kDeg);
  EXPECT_LT(c.eye().y, 0.0f);
  // Under the water a drag goes on down, to the underwater view's floor.
  drag(c, 200, -0.01f);
  EXPECT_NEAR(c.pitch, -60.0f * kDeg, 1e-5f);
}

TEST(Camera, WithoutTheUnderwaterViewThePitchFloorHolds) {
  OrbitCamera c = framed();
  c.allowUnderwater(false);
  float d0 = c.distance;
  for (int k = 0; k < 3; ++k) {
    drag(c, 200, -0.01f);
    EXPECT_NEAR(c.pitch, OrbitCamera::surfacePitch(), 1e-6f);
    EXPECT_FLOAT_EQ(c.distance, d0);
    EXPECT_GT(c.eye().y, 0.0f);
  }
}

TEST(Camera, TheDistanceCutUnderTheWaterComesBackAbove) {
  OrbitCamera c = framed();
  c.allowUnderwater(true);
  c.zoom(1.3f);  // the distance chosen: 30% farther than the default
  float chosen = c.distance;
  drag(c, 200, -0.01f);
  drag(c, 40, -0.01f, 0.004f);  // under, turning as it goes (each move cuts the distance)
  ASSERT_LT(c.eye().y, 0.0f);
  EXPECT_LT(c.distance, chosen - 1.0f) << "the walls hold the eye inside the pool";
  c.zoom(1.5f);  // farther, against the walls: nothing moves, nothing is given up
  drag(c, 80, 0.01f, -0.004f);  // back up, turning back
  ASSERT_GT(c.pitch, 0.0f);
  EXPECT_NEAR(c.distance, chosen, 1e-4f);
  // Closer under the water acts at once, and is the distance chosen from then on.
  drag(c, 40, -0.01f);
  float under = c.distance;
  c.zoom(0.9f);
  EXPECT_NEAR(c.distance, 0.9f * under, 1e-4f);
  drag(c, 80, 0.01f);
  EXPECT_NEAR(c.distance, 0.9f * under, 1e-4f);
  c.zoom(chosen / c.distance);
  EXPECT_NEAR(c.distance, chosen, 1e-3f);
  // And when the underwater view is switched off while the eye is under.
  drag(c, 200, -0.01f);
  drag(c, 40, -0.01f);
  ASSERT_LT(c.distance, chosen - 1.0f);
  c.allowUnderwater(false);
  EXPECT_NEAR(c.pitch, OrbitCamera::surfacePitch(), 1e-6f);
  EXPECT_NEAR(c.distance, chosen, 1e-4f);
}

TEST(Camera, FrameGivesTheDefaultViewBack) {
  Params p;
  OrbitCamera c = framed(p);
  c.allowUnderwater(true);
  const OrbitCamera start = c;
  drag(c, 50, 0.01f, 0.02f);
  c.zoom(0.5f);
  drag(c, 300, -0.01f, -0.01f);
  drag(c, 30, -0.01f);
  c.zoom(3.0f);
  c.place(1.0f, -0.3f, 4.0f);
  ASSERT_GT(std::abs(c.pitch - start.pitch), 0.1f);
  c.frame(p.size(), defaultLanding(p));  // App::resetView()
  EXPECT_NEAR(c.yaw, start.yaw, 1e-6f);
  EXPECT_NEAR(c.pitch, start.pitch, 1e-6f);
  EXPECT_NEAR(c.distance, start.distance, 1e-5f);
  EXPECT_NEAR(glm::length(c.target - start.target), 0.0f, 1e-6f);
  // A fresh start: a drag from the default view stops at the surface, and the underwater
  // view is still on (the next drag from the stop goes under).
  drag(c, 300, -0.01f);
  EXPECT_NEAR(c.pitch, OrbitCamera::surfacePitch(), 1e-6f);
  drag(c, 30, -0.01f);
  EXPECT_LT(c.pitch, 0.0f);
}

TEST(Camera, PlaceStillPutsTheEyeUnderAtOnce) {
  // A shared link or setCamera() sets the pitch as given (the soft stop is for drags).
  OrbitCamera c = framed();
  c.allowUnderwater(true);
  c.place(std::numeric_limits<float>::quiet_NaN(), -20.0f * kDeg, 6.0f);
  EXPECT_NEAR(c.pitch, -20.0f * kDeg, 1e-6f);
  EXPECT_LT(c.eye().y, 0.0f);
  // From there a drag goes on either way.
  drag(c, 10, -0.01f);
  EXPECT_LT(c.pitch, -20.0f * kDeg);
}

}  // namespace
}  // namespace sumyeon
