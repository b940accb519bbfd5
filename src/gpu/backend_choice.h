// backend = auto|gpu|cpu (issue 4): which water backend a front end takes in the context it
// has, with which float precision, and the reason in words for the page to show.
#pragma once

#include <string>

#include "core/params.h"
#include "gpu/gpu_targets.h"

namespace sumyeon {

struct BackendChoice {
  Backend backend = Backend::Cpu;          // Gpu or Cpu, never Auto
  GpuPrecision precision = GpuPrecision::Float32;
  std::string reason;                       // e.g. "gpu: RG32F render targets complete ..."
};

// `haveGl`: a WebGL2 / GL ES 3.0 context is current (the web glue knows; natively true once
// HeadlessGl or a window made one). auto and gpu take the GPU with 32-bit targets, else
// 16-bit ones, else fall back to cpu; cpu is taken as asked. The reason says which and why.
BackendChoice chooseBackend(Backend requested, bool haveGl);

}  // namespace sumyeon
