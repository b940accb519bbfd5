// The native step's vector width, chosen per machine. On x86-64 the row kernels are compiled
// three times (SSE2, AVX2, AVX-512) and the widest the CPU runs is used. The result does not
// depend on the width: every lane does the same operations in the same order, and
// -ffp-contract=off keeps the compiler from fusing them (no FMA), so the hashes stay.
// Other targets (WASM's SIMD128, ARM) have one build, "base".
#pragma once

#include <string>

namespace sumyeon {

enum class StepIsa { Base, Avx2, Avx512 };

const char* stepIsaName(StepIsa isa);          // "base", "avx2", "avx512"
bool stepIsaByName(const std::string& name, StepIsa& out);
bool stepIsaSupported(StepIsa isa);            // compiled in and run by this CPU
StepIsa bestStepIsa();                         // the widest supported
StepIsa stepIsa();                             // in use (bestStepIsa() unless set)
// Forces a width for the process (water-bench --vector, tests); false if unsupported.
bool setStepIsa(StepIsa isa);

}  // namespace sumyeon
