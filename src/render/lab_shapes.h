// The wave lab's items as the renderer draws them (core/wave_lab.h): the obstacles as stone
// solids standing from the pool's floor to above the water, each medium's outline as a loop
// of lines just above the rest level, and a source's rod.
#pragma once

#include <vector>

#include "core/wave_lab.h"
#include "render/gpu_mesh.h"

namespace sumyeon {

// How far the obstacles stand above the rest level, metres.
constexpr float kLabTop = kWallTop;  // wave_lab.h

// Every wall, slit barrier, block and disc (spacing: the grid's, the thinnest wall's width).
MeshData makeLabSolids(const std::vector<LabItem>& items, float spacing);
// Every medium's outline (a ramp: its two ends), as GL_LINES at height y.
MeshData makeLabOutlines(const std::vector<LabItem>& items, float size, float y);
// A convex polygon (x, z) extruded from y0 to y1, with its top and bottom.
MeshData makeExtrusion(const std::vector<glm::vec2>& polygon, float y0, float y1);

}  // namespace sumyeon
