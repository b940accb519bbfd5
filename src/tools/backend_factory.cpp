// Backend choice for water-sim (see backend_factory.h).
#include "tools/backend_factory.h"

#ifdef SUMYEON_HAVE_GPU
#include "gpu/gpu_water.h"
#include "gpu/headless_gl.h"
#endif

namespace sumyeon {
namespace {

#ifdef SUMYEON_HAVE_GPU
// The GPU water together with the hidden context it lives in; the water goes first.
class HeadlessGpuWater final : public WaterBackend {
 public:
  explicit HeadlessGpuWater(const Params& p) {
    if (gl_.ok()) water_ = std::make_unique<GpuWater>(p.grid(), p.size(), GpuPrecision::Float32);
  }
  std::string error() const {
    if (!gl_.ok()) return gl_.error();
    return water_->ok() ? "" : water_->error();
  }

  const char* name() const override { return water_->name(); }
  void reset(int n, float size) override { water_->reset(n, size); }
  void capture(const std::vector<CaptureDisk>& d) override { water_->capture(d); }
  void imprint(const std::vector<Imprint>& i, const ImprintOptions& o) override { water_->imprint(i, o); }
  void displace(const std::vector<Displacement>& d, float sign, float soft) override { water_->displace(d, sign, soft); }
  void convolve(const StepOptions& o) override { water_->convolve(o); }
  bool supportsLab() const override { return water_->supportsLab(); }
  void readHeights(std::vector<float>& out) override { water_->readHeights(out); }
  void requestSamples(const std::vector<glm::vec2>& p) override { water_->requestSamples(p); }
  bool takeSamples(std::vector<float>& out, bool wait) override { return water_->takeSamples(out, wait); }
  bool samplesInFlight() const override { return water_->samplesInFlight(); }
  void readCorners(const std::vector<GridCell>& c, std::vector<float>& out) override { water_->readCorners(c, out); }
  FieldState readState() override { return water_->readState(); }
  std::string writeState(const FieldState& s) override { return water_->writeState(s); }

 private:
  HeadlessGl gl_;  // NOTE: declared first: the context must outlive the water's GL objects
  std::unique_ptr<GpuWater> water_;
};

std::unique_ptr<WaterBackend> makeGpu(const Params& params, std::string& error) {
  auto water = std::make_unique<HeadlessGpuWater>(params);
  error = water->error();
  if (error.empty()) return water;
  error = "--backend gpu: " + error;
  return nullptr;
}
#endif

}  // namespace

std::unique_ptr<WaterBackend> makeToolBackend(Backend which, const Params& params,
                                              std::string& error) {
  // NOTE: a batch tool stays on the reference unless asked: "auto" means cpu here.
  if (which != Backend::Gpu) return std::make_unique<CpuWater>(params.grid(), params.size());
#ifdef SUMYEON_HAVE_GPU
  return makeGpu(params, error);
#elif defined(__EMSCRIPTEN__)
  error = "--backend: 'gpu' is not available in the WebAssembly water-sim (no GL under node); "
          "valid choices in this build: auto|cpu";
  return nullptr;
#else
  error = "--backend: 'gpu' is not available in this build (src/gpu is not in SUMYEON_MODULES); "
          "valid choices in this build: auto|cpu";
  return nullptr;
#endif
}

}  // namespace sumyeon
