// The water's draw (see water_renderer.h).
#include "render/water_renderer.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

#include "render/mesh_shapes.h"

namespace sumyeon {

void bindCaustics(const GlProgram& program, const WaterLook& look, int unit) {
  glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, look.caustics);
  glUniform1i(program.uniform("u_caustics"), unit);
  glUniform1i(program.uniform("u_causticsOn"), look.caustics ? 1 : 0);
  glUniform1f(program.uniform("u_causticDecode"), look.causticDecode);
  glUniform2fv(program.uniform("u_causticShift"), 1, glm::value_ptr(look.causticShift));
}

void bindShadows(const GlProgram& program, const WaterLook& look) {
  int count = std::min({static_cast<int>(look.shadows.size()), static_cast<int>(look.shadowLong.size()), kShadowSpheres});
  if (count > 0) {
    glUniform4fv(program.uniform("u_shadowDiscs"), count, glm::value_ptr(look.shadows[0]));
    glUniform1fv(program.uniform("u_shadowLong"), count, look.shadowLong.data());
    glUniform2fv(program.uniform("u_shadowAxis"), 1, glm::value_ptr(look.shadowAxis));
  }
  glUniform1i(program.uniform("u_shadowCount"), count);
}

std::string WaterRenderer::build() { return program_.build("render_water_vs", "render_water_fs"); }

int WaterRenderer::meshCellsFor(int n, int level) {
  int cells = std::min(n - 1, kMaxMeshCells);
  for (int i = 0; i < std::clamp(level, 0, kMaxMeshLevel) && cells > kMinMeshCells; ++i)
    cells = std::max(kMinMeshCells, cells / 2);
  return cells;
}

int WaterRenderer::levelFor(int n, float size, float shellRadius, int wanted) {
  int level = 0;
  for (int next = 1; next <= std::min(wanted, kMaxMeshLevel); ++next) {
    int cells = meshCellsFor(n, next);
    bool halfGrid = 2 * (cells + 1) >= n;  // vertices a side: at least half the field's
    bool finerThanShell = size / static_cast<float>(cells) <= 0.5f * shellRadius;
    if (!halfGrid || !finerThanShell || cells == meshCellsFor(n, level)) break;
    level = next;
  }
  return level;
}

void WaterRenderer::setField(int n, float size, int level) {
  size_ = size;
  int cells = meshCellsFor(n, level);
  // NOTE: a coarsened mesh takes its normals over its own spacing, not the field's, so they
  // follow the surface it draws instead of aliasing ripples it cannot show.
  normalDu_ = level > 0 ? 1.0f / static_cast<float>(cells) : 1.0f / static_cast<float>(std::max(n - 1, 1));
  if (cells == meshCells_ && !grid_.empty()) return;
  grid_.upload(makeGrid(cells));
  meshCells_ = cells;
}

void WaterRenderer::draw(const FrameView& view, GLuint heightTexture, GLuint skyMap,
                         const WaterLook& look) const {
  if (!program_.id() || !heightTexture) return;
  if (look.intensity && !intensityProgram_.id())
    intensityProgram_.build("render_water_vs", "render_water_fs", "#define SUMYEON_INTENSITY 1\n");
  const GlProgram& program = look.intensity && intensityProgram_.id() ? intensityProgram_ : program_;
  program.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, heightTexture);
  glUniform1i(program.uniform("u_height"), 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, skyMap);
  glUniform1i(program.uniform("u_skyMap"), 1);
  glUniformMatrix4fv(program.uniform("u_viewProj"), 1, GL_FALSE, glm::value_ptr(view.viewProj));
  glUniform1f(program.uniform("u_size"), size_);
  glUniform1f(program.uniform("u_normalDu"), normalDu_);
  glUniform1f(program.uniform("u_depth"), kPoolDepth);
  glUniform1f(program.uniform("u_deck"), kDeckHeight);
  glUniform1f(program.uniform("u_exaggeration"), look.exaggeration);
  glUniform3fv(program.uniform("u_eye"), 1, glm::value_ptr(view.eye));
  glUniform3fv(program.uniform("u_sun"), 1, glm::value_ptr(view.sun));
  bindCaustics(program, look, 2);
  bindShadows(program, look);
  glUniform1i(program.uniform("u_underwater"), look.underwater ? 1 : 0);
  if (&program == &intensityProgram_) {
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, look.intensity);
    glUniform1i(program.uniform("u_intensity"), 3);
    glUniform1f(program.uniform("u_intensityScale"), look.intensityScale);
  }
  grid_.draw();
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void WaterRenderer::release() {
  uploader_.release();
  intensityUploader_.release();
  intensityProgram_.release();
  program_.release();
  grid_.release();
  meshCells_ = 0;
}

void WaterRenderer::abandon() {
  uploader_.abandonGlObjects();
  intensityUploader_.abandonGlObjects();
  intensityProgram_.abandon();
  program_.abandon();
  grid_.abandon();
  meshCells_ = 0;
}

}  // namespace sumyeon
