// The shapes the renderer builds for itself (the core supplies every body's, fish_mesh.h):
// boxes, cylinders, the water grid, the pool, its deck and its inside, and line rings.
#pragma once

#include "render/gpu_mesh.h"

namespace sumyeon {

// The pool around the water square: its floor depth and the deck's height above rest.
constexpr float kPoolDepth = 3.0f;
constexpr float kDeckHeight = 0.35f;
// The cannon's platform on the south deck: its top, below the pivot (bodies.h kCannonHeight).
constexpr float kPlatformHeight = 0.85f;

void appendMesh(MeshData& to, const MeshData& from);
MeshData makeBox(const glm::vec3& lo, const glm::vec3& hi);
// Along +z from z = 0 to z = length, radius r0 at the start and r1 at the end, capped.
MeshData makeCylinder(float r0, float r1, float length, int segments);
// (cells + 1)^2 vertices at (u, 0, v), u and v in [0, 1]; the water shader displaces them.
// Rows are padded with unused vertices and the triangles ordered in patches, for a software
// rasteriser's vertex cache (mesh_shapes.cpp).
MeshData makeGrid(int cells);
// The deck around a pool of side `size`, the pool's inner walls down to the floor, and the
// cannon's platform on the south side.
MeshData makePool(float size);
// The pool's floor and walls up to the rest level, facing inward, set `inset` metres inside
// the pool's faces (so from under the water they lie in front of the walls of makePool).
MeshData makePoolInterior(float size, float inset);
// Three unit great circles (the bounding-sphere wireframe), as GL_LINES.
MeshData makeWireSphere(int segments);
// A unit circle in the xz plane, as GL_LINES.
MeshData makeRing(int segments);

}  // namespace sumyeon
