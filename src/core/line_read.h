// The line read (issue 11): what a cross-section needs of the water, and no more. A row, a
// column, or N samples along a segment in world metres, each sample bilinear between the four
// vertices around it. The backend reads only those vertices (WaterBackend::readCorners): a
// strided read of the CPU field, a small gather pass on the GPU (a texel a cell read back).
#pragma once

#include <string>
#include <vector>

namespace sumyeon {

// One sample's cell: the vertex (col, row) at its lower corner; corners are read at
// (col, row), (col + 1, row), (col, row + 1), (col + 1, row + 1), clamped to the grid.
struct GridCell {
  int col = 0, row = 0;
};

struct LineSpec {
  enum class Kind { Row, Column, Segment } kind = Kind::Segment;
  int index = 0;                        // Row / Column: which one
  double x0 = 0, z0 = 0, x1 = 0, z1 = 0;  // Segment: from (x0, z0) to (x1, z1), world metres
  int samples = 0;                      // Segment: how many points, both ends included
};

constexpr int kMaxLineSamples = 8192;

// "" or the error naming the parameter and its valid range (`who` prefixes it: "line").
std::string checkLine(const LineSpec& spec, int n, const char* who);

// The cells to read and how to weigh their corners. For a row or a column the weights are 0
// (the corner (col, row) itself); a segment's point outside the square is marked outside.
struct LinePlan {
  std::vector<GridCell> cells;
  std::vector<double> u, v;
  std::vector<char> inside;
  bool exact = false;  // a row or a column: values are the field's own floats
};
LinePlan planLine(const LineSpec& spec, int n, float size);

// The samples from the corners read (4 floats a cell, in the order above): the field's own
// value for a row or a column, the bilinear mix for a segment (NaN outside the square), in
// doubles, in the order web/section_plot.js used to compute it from heights().
std::vector<double> finishLine(const LinePlan& plan, const std::vector<float>& corners);

// The corners of `cells` from a whole row-major n x n field (the reference, and the fallback
// of a backend that has nothing better).
void cornersFromField(const float* field, int n, const std::vector<GridCell>& cells,
                      std::vector<float>& out);

}  // namespace sumyeon
