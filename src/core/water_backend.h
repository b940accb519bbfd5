// Where the water's fields live and the per-vertex passes run. The core's CpuWater is the
// reference; the GPU path (src/gpu/gpu_water.h) implements the same interface with
// fragment-shader passes. The scene (scene.h) drives either one the same way.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/float_pressure.h"
#include "core/height_field.h"
#include "core/line_read.h"
#include "core/sphere_contact.h"

namespace sumyeon {

// The whole water state: h[t], h[t-1] and fixHeight, each N x N row-major.
struct FieldState {
  int n = 0;
  std::vector<float> current, previous, fixHeight;

  // All three fields of an n x n grid at rest.
  static FieldState atRest(int n) {
    size_t cells = static_cast<size_t>(n) * n;
    return FieldState{n, std::vector<float>(cells, 0.0f), std::vector<float>(cells, 0.0f),
                      std::vector<float>(cells, 0.0f)};
  }
};

class WaterBackend {
 public:
  virtual ~WaterBackend() = default;
  virtual const char* name() const = 0;
  virtual void reset(int n, float size) = 0;                          // all fields to rest
  virtual void capture(const std::vector<CaptureDisk>& disks) = 0;    // Table 1, step 1
  virtual void imprint(const std::vector<Imprint>& imprints,
                       const ImprintOptions& options = {}) = 0;         // steps 4 and 6
  // The floaters' pressure (float_pressure.h): h[t] and h[t-1] += sign D, around convolve().
  virtual void displace(const std::vector<Displacement>& list, float sign, float softness) = 0;
  virtual void convolve(const StepOptions& options) = 0;              // step 8, eqs (1)-(2)
  virtual void readHeights(std::vector<float>& out) = 0;              // h[t]
  // The line read: h[t] at the four corners of each cell (line_read.h), 4 floats a cell.
  // This fallback reads the whole field; the backends read only those vertices.
  virtual void readCorners(const std::vector<GridCell>& cells, std::vector<float>& out);
  // Probe recording (core/probes.h): recordCorners() asks for the corners of `cells` (the
  // layout of readCorners) as h[t] is now, under `tag`; takeCorners() appends every recorded
  // row that is ready, oldest first (wait: all of them, blocking where the backend must).
  // This default reads them at once (the CPU: a strided read in place); the GPU gathers them
  // into a ring target every step and reads it back behind a fence once a frame.
  struct CornerRow {
    long long tag = 0;
    std::vector<float> corners;
  };
  virtual void recordCorners(const std::vector<GridCell>& cells, long long tag);
  virtual void takeCorners(std::vector<CornerRow>& out, bool wait);
  // The largest |h[t]| (infinity if a value is not finite) where that is cheap to know (the
  // CPU field, scanned in place); -1 where it would cost a readback (the GPU).
  virtual float peakAbs() { return -1.0f; }
  // Heights of h[t] at world points (x, z), bilinear as sampleHeight() below: what the
  // floating bodies feel. requestSamples() asks for the field as it is now; takeSamples()
  // gives the answer to the latest request once it is ready (false: not yet, `out` kept).
  // The CPU answers at once. The GPU gathers the points in a small pass and reads them back
  // asynchronously (a pixel-pack buffer and a fence); with wait it blocks until they are
  // there (the tools and tests, for results that do not depend on timing), without it the
  // page's frame loop never stalls and uses them a frame late. A backend that does not sample
  // (a test's stand-in) answers never: its floaters feel calm water at rest.
  virtual void requestSamples(const std::vector<glm::vec2>& points) { (void)points; }
  virtual bool takeSamples(std::vector<float>& out, bool wait) { (void)out; (void)wait; return false; }
  // A request is on its way (false once taken, or lost with a GL context).
  virtual bool samplesInFlight() const { return false; }
  // h[t] in place (n * n floats) where the field lives in memory (the CPU), else nullptr: lets
  // a reader hash, draw or write it without a copy. Valid until the next step or reset.
  virtual const float* currentData() const { return nullptr; }
  // Whether convolve() runs the wave lab's speeds, walls and sources (StepOptions::lab).
  virtual bool supportsLab() const { return false; }
  virtual FieldState readState() = 0;
  // Replaces the whole state. One contract for every backend: a state whose three fields do
  // not each hold n * n values (or with n < 2) is refused, the backend is left as it was and
  // working, and the message says why; "" on success.
  virtual std::string writeState(const FieldState& state) = 0;

 private:
  std::vector<CornerRow> recorded_;  // the default recordCorners()'s rows, until taken
};

// The bilinear height of an n x n field over a square of side `size` at world (x, z),
// clamped to the square: the one formula of every sampler (the GPU gather shader too).
float sampleHeight(const float* h, int n, float size, float x, float z);
// A row, a column or a segment's samples (line_read.h) of h[t] on `water`, an n x n grid of
// side `size`; the caller checks the spec first (checkLine).
std::vector<double> readLine(WaterBackend& water, const LineSpec& spec, int n, float size);

// The check every writeState() makes first: "" or the message.
std::string checkState(const FieldState& state);

class CpuWater final : public WaterBackend {
 public:
  CpuWater(int n, float size) : field_(n, size), fix_(static_cast<size_t>(n) * n, 0.0f) {}

  const char* name() const override { return "cpu"; }
  void reset(int n, float size) override;
  void capture(const std::vector<CaptureDisk>& disks) override;
  void imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options = {}) override;
  void displace(const std::vector<Displacement>& list, float sign, float softness) override {
    applyDisplacements(field_, list, sign, softness);
  }
  void convolve(const StepOptions& options) override { field_.step(options); }
  void readHeights(std::vector<float>& out) override { out = field_.current(); }
  void readCorners(const std::vector<GridCell>& cells, std::vector<float>& out) override {
    cornersFromField(field_.current().data(), field_.n(), cells, out);  // strided, in place
  }
  float peakAbs() override;
  void requestSamples(const std::vector<glm::vec2>& points) override;
  bool takeSamples(std::vector<float>& out, bool wait) override;
  const float* currentData() const override { return field_.current().data(); }
  bool supportsLab() const override { return true; }
  FieldState readState() override;
  std::string writeState(const FieldState& state) override;

  HeightField& field() { return field_; }
  const HeightField& field() const { return field_; }
  const std::vector<float>& fixHeight() const { return fix_; }
  // The imprint's working memory now, bytes: proportional to the cells the bodies' footprint
  // box covers, not to the grid (0 before any contact).
  size_t scratchBytes() const { return scratch_.capacity() * sizeof(float); }
  // All it holds on the heap, bytes: the fields, fixHeight, the scratch, the samples.
  size_t heapBytes() const {
    return field_.heapBytes() + (fix_.capacity() + samples_.capacity()) * sizeof(float) + scratchBytes();
  }

 private:
  HeightField field_;
  std::vector<float> fix_;
  std::vector<float> scratch_;
  std::vector<float> samples_;
};

}  // namespace sumyeon
