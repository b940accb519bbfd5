// Debug lines (see line_renderer.h).
#include "render/line_renderer.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "render/mesh_shapes.h"

namespace sumyeon {

std::string LineRenderer::build() {
  wireSphere_.upload(makeWireSphere(48));
  ring_.upload(makeRing(48));
  glGenVertexArrays(1, &stripVao_);
  glGenBuffers(1, &stripVbo_);
  glBindVertexArray(stripVao_);
  glBindBuffer(GL_ARRAY_BUFFER, stripVbo_);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  return program_.build("render_line_vs", "render_line_fs");
}

void LineRenderer::setStyle(const glm::mat4& mvp, const glm::vec4& color) const {
  glUniformMatrix4fv(program_.uniform("u_mvp"), 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform4fv(program_.uniform("u_color"), 1, glm::value_ptr(color));
}

void LineRenderer::drawTrajectory(const FrameView& view, const Trajectory& path, float shellRadius) {
  if (!program_.id() || path.points.size() < 2) return;
  program_.use();
  glBindBuffer(GL_ARRAY_BUFFER, stripVbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(path.points.size() * sizeof(glm::vec3)),
               path.points.data(), GL_STREAM_DRAW);
  setStyle(view.viewProj, {1.0f, 0.78f, 0.30f, 0.85f});
  glBindVertexArray(stripVao_);
  glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(path.points.size()));
  glBindVertexArray(0);
  if (!path.landing) return;
  // The landing ring, a little wider than the shell, at rest level.
  glm::vec3 at(path.landing->x, 0.02f, path.landing->z);
  for (float scale : {1.5f, 3.0f}) {
    glm::mat4 model = glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(shellRadius * scale));
    setStyle(view.viewProj * model, {1.0f, 0.55f, 0.2f, 0.9f});
    ring_.draw();
  }
}

void LineRenderer::drawSpheres(const FrameView& view, const std::vector<Body>& bodies) const {
  if (!program_.id()) return;
  program_.use();
  for (const Body& b : bodies)
    for (size_t i = 0; i < b.spheres.size(); ++i) {
      glm::mat4 model = glm::translate(glm::mat4(1.0f), b.sphereCentre(i)) *
                        glm::mat4(b.orientation()) * glm::scale(glm::mat4(1.0f), glm::vec3(b.spheres[i].radius));
      setStyle(view.viewProj * model, {1.0f, 0.95f, 0.25f, 0.95f});
      wireSphere_.draw();
    }
}

void LineRenderer::drawLines(const FrameView& view, const GpuMesh& mesh, const glm::vec4& color) const {
  if (!program_.id() || mesh.empty()) return;
  program_.use();
  setStyle(view.viewProj, color);
  mesh.draw();
}

void LineRenderer::release() {
  if (stripVao_) glDeleteVertexArrays(1, &stripVao_);
  if (stripVbo_) glDeleteBuffers(1, &stripVbo_);
  stripVao_ = stripVbo_ = 0;
  program_.release();
  wireSphere_.release();
  ring_.release();
}

void LineRenderer::abandon() {
  stripVao_ = stripVbo_ = 0;
  program_.abandon();
  wireSphere_.abandon();
  ring_.abandon();
}

}  // namespace sumyeon
