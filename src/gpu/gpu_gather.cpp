// The asynchronous point gather (see gpu_gather.h).
#include "gpu/gpu_gather.h"

#include <algorithm>

#include "core/grid_coords.h"
#include "gpu/gpu_pass.h"

#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#endif

namespace sumyeon {

std::string GpuGather::build() {
  return program_.build("fullscreen", "float_samples");
}

bool GpuGather::grow(int rows) {
  // NOTE: grown, never shrunk: a few kB at most (48 bodies x 16 points).
  destroyTarget(target_);
  if (!createTarget(target_, kWidth, rows, GL_RGBA32F, GL_RGBA, nullptr).empty()) {
    destroyTarget(target_);
    return false;
  }
  if (!points_) glGenTextures(1, &points_);
  glBindTexture(GL_TEXTURE_2D, points_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, kWidth, rows, 0, GL_RG, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  if (!buffers_[0]) glGenBuffers(2, buffers_);
  for (GLuint b : buffers_) {
    glBindBuffer(GL_PIXEL_PACK_BUFFER, b);
    glBufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(kWidth) * rows * 4 * sizeof(float),
                 nullptr, GL_STREAM_READ);
  }
  rows_ = rows;
  return true;
}

void GpuGather::request(GLuint state, int n, float size, const std::vector<glm::vec2>& points,
                        GLuint vertexArray) {
  if (fence_) { glDeleteSync(fence_); fence_ = nullptr; }  // a newer request replaces it
  seenAt_ = -1;
  count_ = static_cast<int>(points.size());
  if (count_ == 0 || !program_.id()) return;
  int rows = (count_ + kWidth - 1) / kWidth;
  GLint previousTexture = 0, previousPack = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previousTexture);
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &previousPack);
  if (rows > rows_ && !grow(rows)) {
    count_ = 0;
    return;
  }
  std::vector<float> packed(static_cast<size_t>(kWidth) * rows * 2, 0.0f);
  for (int i = 0; i < count_; ++i) { packed[2 * i] = points[i].x; packed[2 * i + 1] = points[i].y; }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glBindTexture(GL_TEXTURE_2D, points_);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, kWidth, rows, GL_RG, GL_FLOAT, packed.data());
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previousTexture));
  {
    PassScope scope;
    program_.use();
    bindTexture(program_.uniform("u_state"), 0, state);
    bindTexture(program_.uniform("u_points"), 1, points_);
    glUniform1i(program_.uniform("u_count"), count_);
    glUniform1i(program_.uniform("u_n"), n);
    glUniform1f(program_.uniform("u_size"), size);
    glUniform1f(program_.uniform("u_spacing"), gridSpacing(size, n));
    glUniform1ui(program_.uniform("u_zeroBits"), 0u);
    RenderTarget rowsOnly = target_;
    rowsOnly.height = rows;
    drawInto(rowsOnly, vertexArray);
    // The copy into the pack buffer is queued, not waited for.
    glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
    reading_ = next_;
    next_ = 1 - next_;
    glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[reading_]);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, kWidth, rows, GL_RGBA, GL_FLOAT, nullptr);
  }
  glBindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(previousPack));
  fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();
  rgba_.assign(static_cast<size_t>(kWidth) * rows * 4, 0.0f);
}

bool GpuGather::take(std::vector<float>& out, bool wait) {
  if (!fence_) return false;
  if (wait) {
    // NOTE: tools and tests only (WebGL's clientWaitSync may not block at all): the page
    // always asks without waiting.
    while (glClientWaitSync(fence_, GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000ull) == GL_TIMEOUT_EXPIRED) {}
  } else {
    GLint status = GL_UNSIGNALED;
    glGetSynciv(fence_, GL_SYNC_STATUS, 1, nullptr, &status);
    if (status != GL_SIGNALED) return false;
#ifdef __EMSCRIPTEN__
    if (seenAt_ < 0) seenAt_ = frame_;
    if (seenAt_ == frame_) return false;
#endif
  }
  seenAt_ = -1;
  GLint previousPack = 0;
  glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING, &previousPack);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffers_[reading_]);
  size_t floats = rgba_.size();
#ifdef __EMSCRIPTEN__
  // WebGL2 maps no buffer for reading: getBufferSubData copies it (the fence says it is ready).
  EM_ASM({ GLctx.getBufferSubData(0x88EB, 0, HEAPF32, $0 >> 2, $1); }, rgba_.data(), static_cast<int>(floats));
#else
  const void* mapped = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(floats * sizeof(float)), GL_MAP_READ_BIT);
  if (mapped) {
    std::copy_n(static_cast<const float*>(mapped), floats, rgba_.data());
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
  }
#endif
  glBindBuffer(GL_PIXEL_PACK_BUFFER, static_cast<GLuint>(previousPack));
  glDeleteSync(fence_);  // NOTE: after the read: the browser ties its fast copy to the fence
  fence_ = nullptr;
  out.resize(static_cast<size_t>(count_));
  for (int i = 0; i < count_; ++i) out[static_cast<size_t>(i)] = rgba_[static_cast<size_t>(i) * 4];
  return true;
}

void GpuGather::release() {
  if (fence_) glDeleteSync(fence_);
  if (buffers_[0]) glDeleteBuffers(2, buffers_);
  if (points_) glDeleteTextures(1, &points_);
  destroyTarget(target_);
  program_.release();
  abandon();
}

void GpuGather::abandon() {
  program_.abandon();
  target_ = RenderTarget{};
  points_ = buffers_[0] = buffers_[1] = 0;
  rows_ = count_ = 0;
  fence_ = nullptr;
}

}  // namespace sumyeon
