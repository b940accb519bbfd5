// What every fragment pass shares: the caller's GL state saved and restored around it, an
// empty vertex array for the gl_VertexID triangle, and binding a texture to a unit.
#pragma once

#include "gpu/gl.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

// Saves the framebuffer, viewport, program, vertex array, active texture unit and the
// blend / depth / scissor / cull switches; the passes run with all four off. Restores on exit.
class PassScope {
 public:
  PassScope();
  ~PassScope();
  PassScope(const PassScope&) = delete;
  PassScope& operator=(const PassScope&) = delete;

 private:
  GLint framebuffer_ = 0, program_ = 0, vertexArray_ = 0, activeTexture_ = 0;
  GLint viewport_[4] = {0, 0, 0, 0};
  GLboolean blend_ = GL_FALSE, depth_ = GL_FALSE, scissor_ = GL_FALSE, cull_ = GL_FALSE;
};

// Binds `texture` to texture unit `unit` and points sampler uniform `location` at it.
void bindTexture(GLint location, int unit, GLuint texture);
// Draws the viewport-covering triangle into `target` (vertexArray: an empty VAO).
void drawInto(const RenderTarget& target, GLuint vertexArray);

}  // namespace sumyeon
