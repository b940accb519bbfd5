// What C++ and GLSL share: the sizes of the uniform arrays the passes fill and the core's
// constants convolve.glsl needs, and the prelude every shader body is compiled after: the
// version line, the precisions, these as #defines, then shaders/prelude.glsl (exact(), the
// world position, equation (1), the soft edge's coverage, and the drawing passes' helpers:
// height, sky, tiles, caustics, light, shadow). No shader states a size or copies a helper.
#pragma once

#include <string>

#include "core/float_pressure.h"
#include "core/grid_coords.h"
#include "core/height_field.h"
#include "core/sphere_contact.h"

namespace sumyeon {

constexpr int kDisksPerPass = 16;   // capture.glsl: u_disks[SUMYEON_DISKS], one capture pass
constexpr int kImprintVec4s = 3;    // vec4s per imprint in u_imprints: SUMYEON_IMPRINT_STRIDE
constexpr int kDisplaceVec4s = 2;   // vec4s per sphere in displace.glsl's u_spheres[SUMYEON_DISPLACE_VEC4S]
constexpr int kSpongeSlots = kMaxSponge;  // friction values in u_sponge[SUMYEON_SPONGE_VEC4S] (vec4s)
static_assert(kSpongeSlots % 4 == 0, "the sponge profile travels as vec4s");
// convolve.glsl: SUMYEON_FLUSH_HEIGHT is the core's kFlushHeight (height_field.h, equation
// (2)'s flush), and SUMYEON_SOURCE_R2 / SUMYEON_SOURCE_INV_R2 the wave lab's kSourceRadius2 /
// kSourceInvRadius2 (wave_lab.h), each written as uintBitsToFloat of its bits;
// SUMYEON_MAX_SOURCES is kMaxSources, the drives' uniform arrays; SUMYEON_GRID_ORIGIN is
// core/grid_coords.h kGridOrigin, the prelude's vertex position (worldAt, gridCoord).

// "#version 300 es", precisions, the #defines and shaders/prelude.glsl.
const std::string& glslPrelude();

}  // namespace sumyeon
