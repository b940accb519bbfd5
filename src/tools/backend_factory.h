// Picks the water backend for the command-line tools: the CPU reference, or the GPU path
// when this build has GL (the native build; see src/gpu/).
#pragma once

#include <memory>
#include <string>

#include "core/params.h"
#include "core/water_backend.h"

namespace sumyeon {

// Returns nullptr with a message in `error` when the backend cannot be had.
std::unique_ptr<WaterBackend> makeToolBackend(Backend which, const Params& params,
                                              std::string& error);

}  // namespace sumyeon
