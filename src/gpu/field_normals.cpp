// The standalone normals pass (see field_normals.h).
#include "gpu/field_normals.h"

#include "gpu/gpu_pass.h"

namespace sumyeon {

std::string FieldNormals::prepare(int n) {
  if (!program_.id()) {
    std::string e = program_.build("fullscreen", "normals");
    if (!e.empty()) return e;
  }
  if (!vertexArray_) glGenVertexArrays(1, &vertexArray_);
  if (target_.texture && target_.width == n) return "";
  return createTarget(target_, n, n, GL_RGBA8, GL_RGBA, nullptr);
}

std::string FieldNormals::compute(GLuint heightTexture, int n, float spacing) {
  if (n < 2 || !(spacing > 0.0f)) return "FieldNormals: needs n >= 2 and spacing > 0";
  PassScope scope;
  std::string e = prepare(n);
  if (!e.empty()) return "FieldNormals: " + e;
  program_.use();
  bindTexture(program_.uniform("u_height"), 0, heightTexture);
  glUniform1i(program_.uniform("u_n"), n);
  glUniform1f(program_.uniform("u_spacing"), spacing);
  drawInto(target_, vertexArray_);
  return "";
}

void FieldNormals::read(std::vector<unsigned char>& rgba) const {
  rgba.assign(static_cast<size_t>(target_.width) * target_.height * 4, 0);
  if (!target_.framebuffer) return;
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, target_.width, target_.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

void FieldNormals::abandonGlObjects() {
  program_.abandon();
  abandonTarget(target_);
  vertexArray_ = 0;
}

void FieldNormals::release() {
  program_.release();
  destroyTarget(target_);
  if (vertexArray_) glDeleteVertexArrays(1, &vertexArray_);
  vertexArray_ = 0;
}

}  // namespace sumyeon
