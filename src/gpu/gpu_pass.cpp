// Shared pass plumbing (see gpu_pass.h).
#include "gpu/gpu_pass.h"

namespace sumyeon {

PassScope::PassScope() {
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer_);
  glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  glGetIntegerv(GL_VIEWPORT, viewport_);
  blend_ = glIsEnabled(GL_BLEND);
  depth_ = glIsEnabled(GL_DEPTH_TEST);
  scissor_ = glIsEnabled(GL_SCISSOR_TEST);
  cull_ = glIsEnabled(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
}

PassScope::~PassScope() {
  auto restore = [](GLenum cap, GLboolean on) { on ? glEnable(cap) : glDisable(cap); };
  restore(GL_BLEND, blend_);
  restore(GL_DEPTH_TEST, depth_);
  restore(GL_SCISSOR_TEST, scissor_);
  restore(GL_CULL_FACE, cull_);
  glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  glActiveTexture(static_cast<GLenum>(activeTexture_));
  glBindVertexArray(static_cast<GLuint>(vertexArray_));
  glUseProgram(static_cast<GLuint>(program_));
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(framebuffer_));
}

void bindTexture(GLint location, int unit, GLuint texture) {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
  glBindTexture(GL_TEXTURE_2D, texture);
  glUniform1i(location, unit);
}

void drawInto(const RenderTarget& target, GLuint vertexArray) {
  glBindFramebuffer(GL_FRAMEBUFFER, target.framebuffer);
  glViewport(0, 0, target.width, target.height);
  glBindVertexArray(vertexArray);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace sumyeon
