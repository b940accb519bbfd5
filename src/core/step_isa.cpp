// Which vector width the step uses (see step_isa.h).
#include "core/step_isa.h"

#include <atomic>

namespace sumyeon {
namespace {

std::atomic<int> gIsa{-1};  // -1: not chosen yet

}  // namespace

const char* stepIsaName(StepIsa isa) {
  switch (isa) {
    case StepIsa::Base: return "base";
    case StepIsa::Avx2: return "avx2";
    case StepIsa::Avx512: return "avx512";
  }
  return "base";
}

bool stepIsaByName(const std::string& name, StepIsa& out) {
  for (StepIsa isa : {StepIsa::Base, StepIsa::Avx2, StepIsa::Avx512})
    if (name == stepIsaName(isa)) { out = isa; return true; }
  return false;
}

bool stepIsaSupported(StepIsa isa) {
  if (isa == StepIsa::Base) return true;
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__EMSCRIPTEN__)
  __builtin_cpu_init();
  if (isa == StepIsa::Avx2) return __builtin_cpu_supports("avx2");
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl");
#else
  return false;
#endif
}

StepIsa bestStepIsa() {
  if (stepIsaSupported(StepIsa::Avx512)) return StepIsa::Avx512;
  if (stepIsaSupported(StepIsa::Avx2)) return StepIsa::Avx2;
  return StepIsa::Base;
}

StepIsa stepIsa() {
  int v = gIsa.load(std::memory_order_relaxed);
  if (v < 0) {
    v = static_cast<int>(bestStepIsa());
    gIsa.store(v, std::memory_order_relaxed);
  }
  return static_cast<StepIsa>(v);
}

bool setStepIsa(StepIsa isa) {
  if (!stepIsaSupported(isa)) return false;
  gIsa.store(static_cast<int>(isa), std::memory_order_relaxed);
  return true;
}

}  // namespace sumyeon
