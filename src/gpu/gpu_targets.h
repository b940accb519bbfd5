// Float textures with a framebuffer each, the render targets the water ping-pongs between,
// plus the feature check that says which float precision this context can render to.
#pragma once

#include <string>
#include <vector>

#include "gpu/gl.h"

namespace sumyeon {

enum class GpuPrecision { Float32, Float16 };

// One texture (NEAREST, clamped) and the framebuffer that renders into it.
struct RenderTarget {
  GLuint texture = 0;
  GLuint framebuffer = 0;
  int width = 0, height = 0;
};

// internal: e.g. GL_RG32F; format: GL_RG; data: width * height * channels floats or nullptr
// (zeros). Returns "" or why the target is unusable (framebuffer incomplete, GL error).
std::string createTarget(RenderTarget& target, int width, int height, GLenum internal,
                         GLenum format, const float* data);
void destroyTarget(RenderTarget& target);
// A lost context took the objects: forget the names without deleting them.
inline void abandonTarget(RenderTarget& target) { target = RenderTarget{}; }

// glReadPixels of a float target as RGBA floats, keeping `channels` of them per texel.
void readTarget(const RenderTarget& target, int channels, std::vector<float>& out);
// One texel (0, 0) as RGBA floats: a cheap sync point that waits for the passes before it.
void readPixel(const RenderTarget& target, float rgba[4]);

// Texture formats for the water state (2 channels: h[t], h[t-1]) and fixHeight (1 channel).
GLenum stateFormat(GpuPrecision precision);
GLenum fixFormat(GpuPrecision precision);
// Four channels: the imprint's working texels and the rim's sums.
GLenum auxFormat(GpuPrecision precision);

// Which float render targets work in the current context (framebuffer completeness of a
// small RG32F, then RG16F target), and the words a front end shows for its choice.
struct GpuSupport {
  bool float32 = false, float16 = false;
  std::string renderer;  // GL_RENDERER
  std::string reason;    // e.g. "RG32F render targets complete (EXT_color_buffer_float)"
};
GpuSupport detectGpuSupport();

// WebGL2: enables EXT_color_buffer_float / EXT_color_buffer_half_float on the current
// context. NOTE: a restored WebGL context has lost its extensions: call this again after
// webglcontextrestored (GpuWater::rebuild and detectGpuSupport do). Natively a no-op.
void enableFloatTargets();

// The GL_RENDERER string of the current context ("" without one).
std::string glRendererString();

}  // namespace sumyeon
