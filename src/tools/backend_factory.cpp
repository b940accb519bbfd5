// Backend choice for water-sim (see backend_factory.h).
#include "tools/backend_factory.h"

namespace sumyeon {

std::unique_ptr<WaterBackend> makeToolBackend(Backend which, const Params& params,
                                              std::string& error) {
  // NOTE: a batch tool stays on the reference unless asked: "auto" means cpu here.
  if (which != Backend::Gpu) return std::make_unique<CpuWater>(params.grid(), params.size());
  error = "--backend: 'gpu' needs the native build with GL; this build offers cpu";
  return nullptr;
}

}  // namespace sumyeon
