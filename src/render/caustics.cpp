// The caustics pass (see caustics.h).
#include "render/caustics.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/mesh_shapes.h"

namespace sumyeon {

std::string Caustics::build() { return program_.build("render_caustics_vs", "render_caustics_fs"); }

int Caustics::meshCellsFor(int n, int level) {
  int cells = std::min(n - 1, kMaxCells);
  for (int i = 0; i < level && cells > kMinCells; ++i) cells = std::max(kMinCells, cells / 2);
  return cells;
}

int Caustics::textureSideFor(int n, int width, int height, int level) {
  int want = std::min(4 * meshCellsFor(n, level), std::max(width, height));
  int most = std::max(kMinSide, kMaxSide >> std::clamp(level, 0, 4));
  int side = kMinSide;
  while (side < want && side < most) side *= 2;
  return side;
}

glm::vec2 Caustics::flatShift(const glm::vec3& sun, float depth) {
  glm::vec3 ray = glm::refract(-sun, glm::vec3(0.0f, 1.0f, 0.0f), 1.0f / kWaterIor);
  return glm::vec2(ray.x, ray.z) * (depth / -ray.y);
}

std::string Caustics::makeTarget(int side) {
  // NOTE: additive blending into R16F is part of EXT_color_buffer_float (WebGL2) and of
  // EXT_color_buffer_half_float; 32-bit float blending would need EXT_float_blend. Without
  // a renderable half float, RGBA8 holds brightness / 4.
  enableFloatTargets();
  std::string error = createTarget(target_, side, side, GL_R16F, GL_RED, nullptr);
  encode_ = 1.0f;
  if (!error.empty()) {
    error = createTarget(target_, side, side, GL_RGBA8, GL_RGBA, nullptr);
    encode_ = 0.25f;
  }
  if (!error.empty()) return "caustics: " + error;
  glBindTexture(GL_TEXTURE_2D, target_.texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  return "";
}

void Caustics::update(const FrameView& view, GLuint heightTexture, int n, float size, float depth,
                      int level) {
  if (!program_.id() || !heightTexture) return;
  int side = textureSideFor(n, view.width, view.height, level);
  if (side != target_.width && !makeTarget(side).empty()) return;
  int cells = meshCellsFor(n, level);
  // The grid: the water square (whose light through flat water makes the texture's square,
  // the floor shifted by flatShift) and kSlack cells past each edge, whose light the waves
  // may bend in. NOTE: whole cells, so a grid as fine as the field has its vertices on the
  // texels.
  glm::vec2 shift = flatShift(view.sun, depth);
  glm::vec2 origin(static_cast<float>(-kSlack));
  if (cells != cells_ || grid_.empty()) {
    grid_.upload(makeGrid(cells + 2 * kSlack));
    cells_ = cells;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
  glViewport(0, 0, side, side);
  glDisable(GL_DEPTH_TEST);
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, heightTexture);
  glUniform1i(program_.uniform("u_height"), 0);
  glUniform1f(program_.uniform("u_size"), size);
  glUniform1f(program_.uniform("u_depth"), depth);
  glUniform2fv(program_.uniform("u_origin"), 1, glm::value_ptr(origin));
  glUniform1i(program_.uniform("u_cells"), cells);
  glUniform1i(program_.uniform("u_gridCells"), cells + 2 * kSlack);
  glUniform3fv(program_.uniform("u_sun"), 1, glm::value_ptr(view.sun));
  glUniform2fv(program_.uniform("u_shift"), 1, glm::value_ptr(shift));
  glUniform1f(program_.uniform("u_encode"), encode_);
  grid_.draw();
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Caustics::readBrightness(std::vector<float>& out) const {
  out.clear();
  if (!target_.framebuffer) return;
  if (encode_ == 1.0f) {
    readTarget(target_, 1, out);
    return;
  }
  std::vector<unsigned char> bytes(static_cast<size_t>(target_.width) * target_.height * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
  glReadPixels(0, 0, target_.width, target_.height, GL_RGBA, GL_UNSIGNED_BYTE, bytes.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  for (size_t i = 0; i < bytes.size(); i += 4) out.push_back(bytes[i] / 255.0f / encode_);
}

void Caustics::release() {
  program_.release();
  grid_.release();
  destroyTarget(target_);
  cells_ = 0;
}

void Caustics::abandon() {
  program_.abandon();
  grid_.abandon();
  abandonTarget(target_);
  cells_ = 0;
}

}  // namespace sumyeon
