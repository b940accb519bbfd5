// The frame's draw order (solids, water, sky, lines) and the solids (see scene_renderer.h).
#include "render/scene_renderer.h"

#include "render/lab_shapes.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/fish_mesh.h"
#include "core/grid_coords.h"
#include "render/mesh_shapes.h"

namespace sumyeon {
namespace {

constexpr int kSkyMapWidth = 1024, kSkyMapHeight = 512;
enum Pattern { kPlain = 0, kGround = 1, kFish = 2 };
const glm::vec3 kIron(0.16f, 0.17f, 0.19f), kBronze(0.45f, 0.32f, 0.16f);

int patternOf(Surface s) {
  switch (s) {
    case Surface::Plain: return kPlain;
    case Surface::Scales: return kFish;
  }
  return kPlain;
}

// Body frame of a direction: columns right, up, forward (+z of the cannon's meshes).
glm::mat4 alongDirection(const glm::vec3& at, const glm::vec3& forward) {
  glm::vec3 f = glm::normalize(forward);
  glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), f));
  glm::vec3 up = glm::cross(f, right);
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(right, 0.0f);
  m[1] = glm::vec4(up, 0.0f);
  m[2] = glm::vec4(f, 0.0f);
  m[3] = glm::vec4(at, 1.0f);
  return m;
}

}  // namespace

void shadowDiscs(const std::vector<Body>& bodies, const glm::vec3& sun, float depth, WaterLook& look) {
  constexpr size_t kPerBody = 6;
  look.shadows.clear();
  look.shadowLong.clear();
  // The sunlight's direction under flat water (down) and its way across the floor.
  glm::vec3 below = glm::refract(-sun, glm::vec3(0.0f, 1.0f, 0.0f), 1.0f / Caustics::kWaterIor);
  glm::vec2 way(below.x, below.z);
  look.shadowAxis = glm::length(way) > 1e-6f ? glm::normalize(way) : glm::vec2(1.0f, 0.0f);
  float cosWater = std::max(-below.y, 1e-3f), cosAir = std::max(sun.y, 1e-3f);
  for (const Body& b : bodies) {
    std::vector<size_t> order(b.spheres.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    if (order.size() > kPerBody) {
      std::partial_sort(order.begin(), order.begin() + kPerBody, order.end(),
                        [&](size_t x, size_t y) { return b.spheres[x].radius > b.spheres[y].radius; });
      order.resize(kPerBody);
    }
    for (size_t i : order) {
      if (look.shadows.size() == static_cast<size_t>(kShadowSpheres)) return;
      glm::vec3 c = b.sphereCentre(i);
      float r = b.spheres[i].radius;
      // Down the sun's ray to the surface (a sphere in the air), then the refracted ray to the floor.
      bool inAir = c.y > 0.0f;
      float air = inAir ? c.y / cosAir : 0.0f;
      glm::vec3 q = c - sun * air;
      float water = (std::min(q.y, 0.0f) + depth) / cosWater;
      if (water <= 0.0f) continue;  // under the floor
      glm::vec3 f = q + below * water;
      // NOTE: the soft edge: the sun's half a degree and the water's scattering blur it with
      // the distance. Along the light's way the shadow is longer by 1 / cos of the slant where
      // the light meets the floor; a bundle from the air was widened that way at the surface
      // too (cos in water / cos in air), so: 1 / cos in air.
      look.shadows.push_back(glm::vec4(f.x, f.z, r, 0.25f * r + 0.07f * (air + water)));
      look.shadowLong.push_back(1.0f / (inAir ? cosAir : cosWater));
    }
  }
}

std::string SceneRenderer::build() {
  std::string error = sky_.build("render_sky_vs", "render_sky_fs");
  if (error.empty()) error = skyMapper_.build("render_sky_vs", "render_skymap_fs");
  if (error.empty()) error = solid_.build("render_mesh_vs", "render_mesh_fs");
  if (error.empty()) error = poolInside_.build("render_mesh_vs", "render_pool_fs");
  if (error.empty()) error = caustics_.build();
  if (error.empty()) error = water_.build();
  if (error.empty()) error = lines_.build();
  if (error.empty()) error = splash_.build();
  if (!error.empty()) return error;
  glGenVertexArrays(1, &emptyVao_);
  if (std::string e = buildSkyMap(FrameView{}); !e.empty()) return e;
  // Barrel: a tapered tube from the breech (behind the pivot) to the muzzle.
  MeshData barrel = makeCylinder(0.19f, 0.13f, kBarrelLength + 0.35f, 24);
  MeshData muzzle = makeCylinder(0.17f, 0.17f, 0.08f, 24);
  for (glm::vec3& p : muzzle.positions) p.z += kBarrelLength + 0.27f;
  appendMesh(barrel, muzzle);
  barrel_.upload(barrel);
  base_.upload(makeCylinder(0.55f, 0.48f, 0.22f, 32));
  cheek_.upload(makeBox({-0.06f, -0.42f, -0.25f}, {0.06f, 0.05f, 0.25f}));
  kindMeshes_.clear();
  poolSize_ = 0.0f;
  return "";
}

std::string SceneRenderer::buildSkyMap(const FrameView& view) {
  glGenTextures(1, &skyMap_.texture);
  glBindTexture(GL_TEXTURE_2D, skyMap_.texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kSkyMapWidth, kSkyMapHeight, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);  // azimuth wraps around
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glGenFramebuffers(1, &skyMap_.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, skyMap_.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, skyMap_.texture, 0);
  bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (complete) {
    glViewport(0, 0, kSkyMapWidth, kSkyMapHeight);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    skyMapper_.use();
    glUniform3fv(skyMapper_.uniform("u_sun"), 1, glm::value_ptr(view.sun));
    glBindVertexArray(emptyVao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindTexture(GL_TEXTURE_2D, 0);
  skyMap_.width = kSkyMapWidth;
  skyMap_.height = kSkyMapHeight;
  return complete ? "" : "the sky map's framebuffer is incomplete";
}

void SceneRenderer::drawSky(const FrameView& view) const {
  sky_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, skyMap_.texture);
  glUniform1i(sky_.uniform("u_skyMap"), 0);
  glm::mat4 inverse = glm::inverse(view.viewProj);
  glUniformMatrix4fv(sky_.uniform("u_inverseViewProj"), 1, GL_FALSE, glm::value_ptr(inverse));
  glUniform3fv(sky_.uniform("u_sun"), 1, glm::value_ptr(view.sun));
  glDepthMask(GL_FALSE);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
}

void SceneRenderer::drawSolid(const GpuMesh& mesh, const glm::mat4& model, const glm::vec3& color,
                              int pattern, float shine) const {
  glUniformMatrix4fv(solid_.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(model));
  glUniform3fv(solid_.uniform("u_color"), 1, glm::value_ptr(color));
  glUniform1i(solid_.uniform("u_pattern"), pattern);
  glUniform1f(solid_.uniform("u_shine"), shine);
  mesh.draw();
}

void SceneRenderer::drawCannon(const Params& params) const {
  float size = params.size();
  glm::vec3 pivot = cannonPivot(size);
  glm::vec3 aim = shotDirection(static_cast<float>(params.value(ParamId::Elevation)),
                                static_cast<float>(params.value(ParamId::Azimuth)));
  glm::vec3 level = glm::normalize(glm::vec3(aim.x, 0.0f, aim.z));
  // The turntable turns with the steering angle; the barrel also tilts with the launch angle.
  glm::vec3 floor(pivot.x, kPlatformHeight, pivot.z);
  glm::mat4 table = alongDirection(floor, level) * glm::rotate(glm::mat4(1.0f), -1.5707963f, {1, 0, 0});
  drawSolid(base_, table, kBronze, kPlain, 0.4f);
  glm::mat4 yoke = alongDirection(pivot, level);
  for (float side : {-0.26f, 0.26f})
    drawSolid(cheek_, glm::translate(yoke, {side, 0.0f, 0.0f}), kBronze, kPlain, 0.4f);
  glm::mat4 barrel = glm::translate(alongDirection(pivot, aim), {0.0f, 0.0f, -0.35f});
  drawSolid(barrel_, barrel, kIron, kPlain, 0.6f);
}

SceneRenderer::KindMeshes& SceneRenderer::meshesOf(const Scene& scene, BodyKind kind) {
  size_t i = static_cast<size_t>(kind);
  if (kindMeshes_.size() <= i) kindMeshes_.resize(i + 1);
  KindMeshes& k = kindMeshes_[i];
  const BodyKindDef& def = kindDef(kind);
  int version = def.parts ? 0 : scene.customVersion();
  if (k.version == version) return k;
  k.parts = def.parts ? def.parts()
                      : std::vector<MeshPart>{{scene.customMesh(), {0.62f, 0.55f, 0.78f}, Surface::Plain, 0.4f}};
  k.gpu.clear();
  for (MeshPart& part : k.parts) {
    k.gpu.push_back(std::make_unique<GpuMesh>());
    if (!part.mesh.indices.empty()) k.gpu.back()->upload(toMeshData(part.mesh));
    part.mesh = Mesh{};  // on the GPU now
  }
  k.version = version;
  return k;
}

void SceneRenderer::drawBodies(const Scene& scene) {
  for (const Body& b : scene.bodies()) {
    KindMeshes& k = meshesOf(scene, b.kind);
    glm::mat4 model = glm::translate(glm::mat4(1.0f), b.position) * glm::mat4(b.orientation());
    model = glm::scale(model, glm::vec3(b.scale));
    for (size_t i = 0; i < k.parts.size(); ++i)
      if (!k.gpu[i]->empty()) drawSolid(*k.gpu[i], model, k.parts[i].color, patternOf(k.parts[i].surface), k.parts[i].shine);
  }
}

void SceneRenderer::drawLab(const Scene& scene) {
  const Params& params = scene.params();
  if (labVersion_ != scene.labVersion()) {
    float spacing = gridSpacing(params.size(), params.grid());
    labSolids_.upload(makeLabSolids(scene.lab(), spacing));
    labLines_.upload(makeLabOutlines(scene.lab(), params.size(), 0.03f));
    labVersion_ = scene.labVersion();
  }
  if (!labSolids_.empty()) drawSolid(labSolids_, glm::mat4(1.0f), {0.55f, 0.56f, 0.6f}, kPlain, 0.15f);
  if (labRod_.empty()) labRod_.upload(makeCylinder(1.0f, 1.0f, 1.0f, 16));
  // A source's rod: it dips where the source drives the water (an orange dipper, PhET's tap).
  float r = std::max(0.04f, 1.2f * params.size() / static_cast<float>(params.grid() - 1));
  double t = scene.time();
  for (const LabItem& it : scene.lab()) {
    double v, x, z;
    if (!sourceValue(it, t, v)) v = 0.0;
    if (it.kind == LabKind::Source) {
      sourcePosition(it, t, x, z);
      // +z of the cylinder turned to +y, from the water's height up 0.5 m.
      glm::mat4 m = glm::translate(glm::mat4(1.0f), {static_cast<float>(x), static_cast<float>(v), static_cast<float>(z)});
      m = glm::rotate(m, -1.5707963f, {1.0f, 0.0f, 0.0f});
      drawSolid(labRod_, glm::scale(m, {r, r, 0.5f}), {0.95f, 0.55f, 0.15f}, kPlain, 0.5f);
    } else if (it.kind == LabKind::LineSource) {
      glm::vec2 a(it.x0, it.z0), b(it.x1, it.z1), d = b - a;
      glm::mat4 m = glm::translate(glm::mat4(1.0f), {a.x, static_cast<float>(v) + r, a.y});
      m = glm::rotate(m, std::atan2(d.x, d.y), {0.0f, 1.0f, 0.0f});  // +z along the segment
      drawSolid(labRod_, glm::scale(m, {r, r, glm::length(d)}), {0.95f, 0.55f, 0.15f}, kPlain, 0.5f);
    }
  }
  drawProbes(scene, r);
}

// A probe's pin, pink as its dot on the top view: a post standing on the water where the
// probe measures, rising and falling with the height it last recorded, a head 0.35 m up.
void SceneRenderer::drawProbes(const Scene& scene, float r) {
  if (scene.probes().empty()) return;
  if (probeHead_.empty()) probeHead_.upload(toMeshData(makeEllipsoidMesh(glm::vec3(0.0f), glm::vec3(1.0f), 8, 12)));
  const glm::vec3 pink(1.0f, 0.31f, 0.64f);
  // r: the source rod's radius (1.2 cells, at least 4 cm); a pin is as thin, its head 10-25 cm.
  const float thin = std::min(0.6f * r, 0.04f), headRadius = std::clamp(2.0f * r, 0.1f, 0.25f);
  const ProbeRecorder& log = scene.probeRecorder();
  for (size_t k = 0; k < scene.probes().size(); ++k) {
    const ProbePoint& q = scene.probes()[k];
    float h = log.latest(k);
    if (!std::isfinite(h)) h = 0.0f;  // nothing recorded yet
    glm::vec3 foot(static_cast<float>(q.x), h, static_cast<float>(q.z));
    glm::mat4 post = glm::rotate(glm::translate(glm::mat4(1.0f), foot), -1.5707963f, {1.0f, 0.0f, 0.0f});
    drawSolid(labRod_, glm::scale(post, {thin, thin, 0.35f}), {0.95f, 0.95f, 0.95f}, kPlain, 0.4f);
    glm::mat4 head = glm::translate(glm::mat4(1.0f), foot + glm::vec3(0.0f, 0.35f, 0.0f));
    drawSolid(probeHead_, glm::scale(head, glm::vec3(headRadius)), pink, kPlain, 0.5f);
  }
}

bool SceneRenderer::eyeUnderwater(const glm::vec3& eye, float size) {
  float h = 0.5f * size;
  return std::abs(eye.x) < h && std::abs(eye.z) < h && eye.y < 0.0f && eye.y > -kPoolDepth;
}

void SceneRenderer::drawPoolInterior(const FrameView& view, float size, const WaterLook& look) const {
  poolInside_.use();
  glm::mat4 identity(1.0f);
  glUniformMatrix4fv(poolInside_.uniform("u_model"), 1, GL_FALSE, glm::value_ptr(identity));
  glUniformMatrix4fv(poolInside_.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(view.viewProj));
  glUniform3fv(poolInside_.uniform("u_eye"), 1, glm::value_ptr(view.eye));
  glUniform3fv(poolInside_.uniform("u_sun"), 1, glm::value_ptr(view.sun));
  glUniform1f(poolInside_.uniform("u_size"), size);
  glUniform1f(poolInside_.uniform("u_depth"), kPoolDepth);
  bindCaustics(poolInside_, look, 0);
  bindShadows(poolInside_, look);
  poolInterior_.draw();
  glBindTexture(GL_TEXTURE_2D, 0);
}

void SceneRenderer::draw(const FrameView& view, const Scene& scene, GLuint heightTexture,
                         const Trajectory& shot, const DrawOptions& options) {
  const Params& params = scene.params();
  if (poolSize_ != params.size()) {
    pool_.upload(makePool(params.size()));
    // NOTE: 2 mm inside the walls of pool_, so the depth test keeps these in front of them.
    poolInterior_.upload(makePoolInterior(params.size(), 0.002f));
    poolSize_ = params.size();
  }
  // NOTE: the frame budget coarsens the caustics as asked, the water only down to what keeps
  // the crater visible (WaterRenderer::levelFor).
  water_.setField(params.grid(), params.size(),
                  WaterRenderer::levelFor(params.grid(), params.size(), static_cast<float>(params.value(ParamId::Radius)), options.meshLevel));
  WaterLook look;
  look.underwater = options.underwater && eyeUnderwater(view.eye, params.size());
  look.exaggeration = options.exaggeration;
  look.intensity = options.intensity ? options.intensityTexture : 0;
  look.intensityScale = options.intensityScale;
  shadowDiscs(scene.bodies(), view.sun, kPoolDepth, look);
  if (options.caustics && heightTexture) {
    caustics_.update(view, heightTexture, params.grid(), params.size(), kPoolDepth, options.meshLevel);
    look.caustics = caustics_.texture();
    look.causticDecode = 1.0f / caustics_.encode();
    look.causticShift = Caustics::flatShift(view.sun, kPoolDepth);
  }
  glViewport(0, 0, view.width, view.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_BLEND);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  solid_.use();
  glUniformMatrix4fv(solid_.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(view.viewProj));
  glUniform3fv(solid_.uniform("u_eye"), 1, glm::value_ptr(view.eye));
  glUniform3fv(solid_.uniform("u_sun"), 1, glm::value_ptr(view.sun));
  glUniform1f(solid_.uniform("u_halfSize"), 0.5f * params.size());
  glUniform1i(solid_.uniform("u_underwater"), look.underwater ? 1 : 0);
  drawSolid(pool_, glm::mat4(1.0f), glm::vec3(0.6f), kGround, 0.05f);
  drawCannon(params);
  drawBodies(scene);
  drawLab(scene);
  if (look.underwater) drawPoolInterior(view, params.size(), look);

  water_.draw(view, heightTexture, skyMap_.texture, look);
  // NOTE: the sky last, at the far plane: the depth test skips every pixel already covered,
  // which a software rasteriser (SwiftShader, llvmpipe) feels most.
  drawSky(view);

  drawOverlays(view, scene, shot, options);
}

void SceneRenderer::drawOverlays(const FrameView& view, const Scene& scene, const Trajectory& shot,
                                 const DrawOptions& options) {
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  splash_.draw(view);
  glDepthMask(GL_TRUE);
  if (options.showTrajectory)
    lines_.drawTrajectory(view, shot, static_cast<float>(scene.params().value(ParamId::Radius)));
  // NOTE: drawn through the water: the media's outlines (where the waves slow down), and the
  // spheres, which matter most where they cut the surface.
  glDisable(GL_DEPTH_TEST);
  lines_.drawLines(view, labLines_, {0.95f, 0.85f, 0.45f, 0.9f});
  if (options.intensity) {  // d sin(theta) = m lambda, dashed, made anew when they change
    std::vector<TheoryLine> lines = theoryLines(scene.lab(), scene.params());
    bool same = lines.size() == theory_.size();
    for (size_t i = 0; same && i < lines.size(); ++i)
      same = lines[i].x1 == theory_[i].x1 && lines[i].z1 == theory_[i].z1 && lines[i].x0 == theory_[i].x0 && lines[i].z0 == theory_[i].z0;
    if (!same || (theoryLines_.empty() && !lines.empty())) theoryLines_.upload(makeTheoryLines(lines, 0.04f)), theory_ = lines;
    if (!lines.empty()) lines_.drawLines(view, theoryLines_, {1.0f, 0.25f, 0.85f, 0.95f});
  }
  if (options.showSpheres) lines_.drawSpheres(view, scene.bodies());
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
}

void SceneRenderer::release() {
  sky_.release();
  skyMapper_.release();
  destroyTarget(skyMap_);
  solid_.release();
  poolInside_.release();
  caustics_.release();
  for (GpuMesh* m : fixedMeshes()) m->release();
  kindMeshes_.clear();
  if (emptyVao_) glDeleteVertexArrays(1, &emptyVao_);
  emptyVao_ = 0;
  water_.release();
  lines_.release();
  splash_.release();
}

void SceneRenderer::abandon() {
  sky_.abandon();
  skyMapper_.abandon();
  abandonTarget(skyMap_);
  solid_.abandon();
  poolInside_.abandon();
  caustics_.abandon();
  for (GpuMesh* m : fixedMeshes()) m->abandon();
  labVersion_ = -1;
  for (KindMeshes& k : kindMeshes_)
    for (auto& g : k.gpu) g->abandon();
  kindMeshes_.clear();
  emptyVao_ = 0;
  water_.abandon();
  lines_.abandon();
  splash_.abandon();
  poolSize_ = 0.0f;
}

}  // namespace sumyeon
