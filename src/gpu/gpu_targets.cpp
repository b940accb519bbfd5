// Float render targets and the float-target feature check (see gpu_targets.h).
#include "gpu/gpu_targets.h"

#include <cstdio>

#ifdef __EMSCRIPTEN__
#include <emscripten/html5.h>
#endif

namespace sumyeon {
namespace {

std::string glErrorText(GLenum e) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "GL error 0x%04x", static_cast<unsigned>(e));
  return buf;
}

std::string stringOf(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

bool hasExtension(const char* wanted) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (e && std::string(reinterpret_cast<const char*>(e)) == wanted) return true;
  }
  return false;
}

bool targetWorks(GLenum internal) {
  RenderTarget probe;
  bool works = createTarget(probe, 4, 4, internal, GL_RG, nullptr).empty();
  destroyTarget(probe);
  while (glGetError() != GL_NO_ERROR) {}
  return works;
}

}  // namespace

std::string createTarget(RenderTarget& t, int width, int height, GLenum internal,
                         GLenum format, const float* data) {
  destroyTarget(t);
  while (glGetError() != GL_NO_ERROR) {}
  // NOTE: issue 11: no data means zeros, cleared on the GPU after the framebuffer is made,
  // not uploaded from a zero-filled copy (268 MB of WASM heap for an RGBA32F target at 4096).
  glGenTextures(1, &t.texture);
  glBindTexture(GL_TEXTURE_2D, t.texture);
  // NOTE: NEAREST and texelFetch only: filtering 32-bit floats needs OES_texture_float_linear.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  GLenum type = internal == GL_RGBA8 ? GL_UNSIGNED_BYTE : GL_FLOAT;
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internal), width, height, 0, format, type,
               type == GL_FLOAT ? data : nullptr);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glGenFramebuffers(1, &t.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture, 0);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (!data && status == GL_FRAMEBUFFER_COMPLETE) {
    GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    GLboolean mask[4];
    glGetBooleanv(GL_COLOR_WRITEMASK, mask);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearBufferfv(GL_COLOR, 0, zero);
    glColorMask(mask[0], mask[1], mask[2], mask[3]);
    if (scissor) glEnable(GL_SCISSOR_TEST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  t.width = width;
  t.height = height;
  GLenum err = glGetError();
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "framebuffer incomplete (status 0x%04x)", static_cast<unsigned>(status));
    return buf;
  }
  return err == GL_NO_ERROR ? "" : glErrorText(err) + " creating a render target";
}

void destroyTarget(RenderTarget& t) {
  if (t.framebuffer) glDeleteFramebuffers(1, &t.framebuffer);
  if (t.texture) glDeleteTextures(1, &t.texture);
  t = RenderTarget{};
}

void readTarget(const RenderTarget& t, int channels, std::vector<float>& out) {
  size_t cells = static_cast<size_t>(t.width) * t.height;
  std::vector<float> rgba(cells * 4, 0.0f);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  // NOTE: RGBA + FLOAT is the read format ES 3.0 guarantees for float colour buffers.
  glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_FLOAT, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  out.resize(cells * static_cast<size_t>(channels));
  for (size_t i = 0; i < cells; ++i)
    for (int c = 0; c < channels; ++c) out[i * channels + c] = rgba[i * 4 + c];
}

void readPixel(const RenderTarget& t, float rgba[4]) {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FLOAT, rgba);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

GLenum stateFormat(GpuPrecision p) { return p == GpuPrecision::Float32 ? GL_RG32F : GL_RG16F; }
GLenum fixFormat(GpuPrecision p) { return p == GpuPrecision::Float32 ? GL_R32F : GL_R16F; }
GLenum auxFormat(GpuPrecision p) { return p == GpuPrecision::Float32 ? GL_RGBA32F : GL_RGBA16F; }

std::string glRendererString() {
#ifdef __EMSCRIPTEN__
  // NOTE: WebGL masks GL_RENDERER ("WebKit WebGL"); WEBGL_debug_renderer_info's unmasked
  // string names the real device (e.g. SwiftShader) where the browser allows it.
  constexpr GLenum kUnmaskedRenderer = 0x9246;
  std::string unmasked;
  if (emscripten_webgl_enable_extension(emscripten_webgl_get_current_context(),
                                        "WEBGL_debug_renderer_info"))
    unmasked = stringOf(kUnmaskedRenderer);
  while (glGetError() != GL_NO_ERROR) {}
  if (!unmasked.empty()) return unmasked;
#endif
  return stringOf(GL_RENDERER);
}

void enableFloatTargets() {
#ifdef __EMSCRIPTEN__
  EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx = emscripten_webgl_get_current_context();
  if (ctx <= 0) return;
  emscripten_webgl_enable_extension(ctx, "EXT_color_buffer_float");
  emscripten_webgl_enable_extension(ctx, "EXT_color_buffer_half_float");
#endif
}

GpuSupport detectGpuSupport() {
  enableFloatTargets();
  GpuSupport s;
  s.renderer = glRendererString();
  if (s.renderer.empty()) { s.reason = "no current GL context"; return s; }
  s.float32 = targetWorks(GL_RG32F);
  s.float16 = s.float32 || targetWorks(GL_RG16F);
  bool ext32 = hasExtension("GL_EXT_color_buffer_float") || hasExtension("EXT_color_buffer_float");
  if (s.float32)
    s.reason = std::string("RG32F render targets complete") +
               (ext32 ? " (EXT_color_buffer_float)" : "");
  else if (s.float16)
    s.reason = "no 32-bit float render targets; RG16F (half float) targets work";
  else
    s.reason = "neither RG32F nor RG16F render targets are complete: use the cpu backend";
  return s;
}

}  // namespace sumyeon
