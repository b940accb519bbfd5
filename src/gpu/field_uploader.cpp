// Uploading the CPU field to a texture (see field_uploader.h).
#include "gpu/field_uploader.h"

#include <cstdio>

namespace sumyeon {

std::string FieldUploader::upload(const float* heights, size_t count, int n) {
  if (n < 2 || count != static_cast<size_t>(n) * n) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "FieldUploader: %zu heights for a %d x %d grid", count, n, n);
    return buf;
  }
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  // NOTE: glGetError() is a round trip that waits for every command queued before it (a whole
  // frame of a software rasteriser's work: 30-50 ms a frame on SwiftShader): only the
  // allocation, which can run out of memory, is checked; a same-size update of it cannot fail.
  bool allocate = !texture_ || n != n_;
  if (allocate) {
    release();
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    // NOTE: NEAREST: R32F is not filterable without OES_texture_float_linear.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, n, n, 0, GL_RED, GL_FLOAT, heights);
    n_ = n;
  } else {
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n, n, GL_RED, GL_FLOAT, heights);
  }
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  if (!allocate) return "";
  GLenum err = glGetError();
  if (err == GL_NO_ERROR) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "FieldUploader: GL error 0x%04x", static_cast<unsigned>(err));
  return buf;
}

void FieldUploader::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  texture_ = 0;
  n_ = 0;
}

}  // namespace sumyeon
