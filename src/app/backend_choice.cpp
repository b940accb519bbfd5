// The backend decision (see backend_choice.h).
#include "app/backend_choice.h"

#include <algorithm>
#include <cctype>

namespace sumyeon {

bool isSoftwareRenderer(const std::string& renderer) {
  std::string r = renderer;
  std::transform(r.begin(), r.end(), r.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* name : {"swiftshader", "llvmpipe", "softpipe", "basic render driver", "software"})
    if (r.find(name) != std::string::npos) return true;
  return false;
}

BackendChoice chooseBackend(Backend requested, const GlCaps& caps, bool gpuBuilt) {
  BackendChoice c;
  if (requested == Backend::Cpu) {
    c.reason = "cpu: asked for (backend=cpu)";
    return c;
  }
  std::string asked = requested == Backend::Gpu ? "backend=gpu asked for, but " : "";
  if (!caps.webgl2) {
    c.reason = "cpu: " + asked + "there is no WebGL2 context";
  } else if (!gpuBuilt) {
    c.reason = "cpu: " + asked + "this build has no GPU path";
  } else if (requested == Backend::Auto && isSoftwareRenderer(caps.renderer)) {
    c.reason = "cpu: auto, the renderer is a software rasteriser, where the CPU core steps the water "
               "faster than fragment passes on the same cores (backend=gpu to use them)";
  } else if (caps.floatTargets) {
    c.backend = Backend::Gpu;
    c.reason = requested == Backend::Gpu ? "gpu: asked for (backend=gpu), 32-bit float render targets work"
                                         : "gpu: auto, 32-bit float render targets work";
  } else if (caps.halfFloatTargets) {
    c.backend = Backend::Gpu;
    c.halfFloat = true;
    c.reason = "gpu (half float): no 32-bit float render targets (EXT_color_buffer_float), "
               "16-bit ones (EXT_color_buffer_half_float) used";
  } else {
    c.reason = "cpu: " + asked + "no float render targets (neither EXT_color_buffer_float "
               "nor EXT_color_buffer_half_float)";
  }
  return c;
}

bool mirrorSnapshot(SnapshotSource requested, const std::string& renderer, int grid) {
  if (requested != SnapshotSource::Auto) return requested == SnapshotSource::Mirror;
  return isSoftwareRenderer(renderer) && grid <= kMirrorMaxGrid;
}

}  // namespace sumyeon
