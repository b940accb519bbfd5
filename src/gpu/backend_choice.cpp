// Choosing the backend from what the context supports (see backend_choice.h).
#include "gpu/backend_choice.h"

namespace sumyeon {

BackendChoice chooseBackend(Backend requested, bool haveGl) {
  BackendChoice c;
  if (requested == Backend::Cpu) { c.reason = "cpu: asked for (backend = cpu)"; return c; }
  const char* asked = requested == Backend::Gpu ? "gpu was asked for, but " : "";
  if (!haveGl) {
    c.reason = std::string("cpu: ") + asked + "there is no WebGL2 context";
    return c;
  }
  GpuSupport s = detectGpuSupport();
  if (s.float32 || s.float16) {
    c.backend = Backend::Gpu;
    c.precision = s.float32 ? GpuPrecision::Float32 : GpuPrecision::Float16;
    c.reason = "gpu: " + s.reason + " on " + s.renderer;
    if (!s.float32) c.reason += " (half precision: heights keep about 3 significant digits)";
    return c;
  }
  c.reason = std::string("cpu: ") + asked + s.reason;
  return c;
}

}  // namespace sumyeon
