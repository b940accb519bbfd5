// Where a grid vertex sits on the water, and back: the one rule every part of the project uses
// (issue 21). The square of side L is [-L/2, L/2]^2; an n-vertex side has vertices
// (col, row) at x = -L/2 + col * s, z = -L/2 + row * s, s = L / (n - 1) rounded to a float
// first. The shaders have the same rule in shaders/prelude.glsl (worldAt, gridCoord), built
// on SUMYEON_GRID_ORIGIN, kGridOrigin written into the prelude (gl_program.cpp); the JS reads
// values through p.line() (line_read.h, gridCoordLine) rather than mapping cells itself.
#pragma once

namespace sumyeon {

// The square's lower corner as a share of its side: x = kGridOrigin * L at index 0.
constexpr float kGridOrigin = -0.5f;

// Each in floats (the field, the imprints, the floaters' samples, as the shaders compute them)
// and in doubles (the wave lab's walls and media, wave_lab.cpp): the same steps in each.

// s = L / (n - 1), the distance between neighbouring vertices, metres.
template <class T>
inline T gridSpacing(T size, int n) { return size / static_cast<T>(n - 1); }

// World x (or z) of vertex index i: -L/2 + i * s, the product rounded before the sum (the
// shaders' exact() keeps it so).
template <class T>
inline T vertexAt(int index, T size, T spacing) {
  return static_cast<T>(kGridOrigin) * size + static_cast<T>(index) * spacing;
}

// The inverse: the fractional vertex index of world x (or z), (x + L/2) / s, not clamped.
// The floaters' sampler (water_backend.cpp sampleHeight, float_samples.glsl), the imprints'
// cell boxes and the wave lab's rasteriser use it.
template <class T>
inline T gridCoord(T world, T size, T spacing) { return (world - static_cast<T>(kGridOrigin) * size) / spacing; }

// The inverse in doubles for the line read (line_read.cpp, p.line()): (x / L + 0.5) * (n - 1).
// NOTE: the same point as gridCoord to double precision; the line read keeps its own rounding
// so that its samples stay what section_plot.js computed before it used p.line().
inline double gridCoordLine(double world, double size, int n) {
  return (world / size - static_cast<double>(kGridOrigin)) * (n - 1);
}

}  // namespace sumyeon
