// Which water backend a front end runs, and why: `auto` takes the GPU path where float render
// targets work, else the CPU core; every choice comes with a reason in words for the page.
#pragma once

#include <string>

#include "core/params.h"

namespace sumyeon {

// What the GL context offers (probed by the platform glue).
struct GlCaps {
  bool webgl2 = true;             // a GL ES 3.0 / WebGL2 context exists at all
  bool floatTargets = false;      // EXT_color_buffer_float: RG32F / R32F render targets
  bool halfFloatTargets = false;  // EXT_color_buffer_half_float (or float): RG16F targets
  std::string renderer;           // the GPU's name, for the readouts
};

struct BackendChoice {
  Backend backend = Backend::Cpu;  // Gpu or Cpu, never Auto
  bool halfFloat = false;          // the GPU path on 16-bit float targets
  std::string reason;
};

// gpuBuilt: this build contains the GPU path (src/gpu).
BackendChoice chooseBackend(Backend requested, const GlCaps& caps, bool gpuBuilt);

}  // namespace sumyeon
