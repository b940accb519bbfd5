// The GPU water's intensity sums (WaterBackend::addSquares, core/intensity.h): each step a
// small pass (shaders/intensity.glsl) adds h[t]^2 into one of two float targets of the
// fixHeight's format, ping-ponged; nothing is read back until readSquares().
#include <string>

#include "gpu/gpu_pass.h"
#include "gpu/gpu_water_impl.h"

namespace sumyeon {

void GpuWater::Impl::dropSquares(bool deleteObjects) {
  for (RenderTarget& t : squares) {
    if (deleteObjects) destroyTarget(t);
    else abandonTarget(t);
  }
  if (deleteObjects) squaresProgram.release();
  else squaresProgram.abandon();
  squaresCur = 0;
  squareSteps = 0;
}

void GpuWater::clearSquares() { impl_->dropSquares(true); }  // made again, zeros, at the next add

void GpuWater::addSquares() {
  if (!ok()) return;
  Impl& im = *impl_;
  if (!im.squaresProgram.id()) {
    std::string e = im.squaresProgram.build("fullscreen", "intensity", "");
    if (!e.empty()) { error_ = "GpuWater: " + e; return; }
  }
  if (im.squares[0].width != n_) {
    for (RenderTarget& t : im.squares) {
      destroyTarget(t);
      std::string e = createTarget(t, n_, n_, fixFormat(precision_), GL_RED, nullptr);
      if (!e.empty()) { error_ = "GpuWater: the intensity's target: " + e; return; }
    }
    im.squaresCur = 0;
    im.squareSteps = 0;
  }
  PassScope scope;
  GlProgram& p = im.squaresProgram;
  p.use();
  bindTexture(p.uniform("u_state"), 0, im.curState().texture);
  bindTexture(p.uniform("u_sum"), 1, im.squares[im.squaresCur].texture);
  drawInto(im.squares[1 - im.squaresCur], im.vertexArray);
  im.squaresCur = 1 - im.squaresCur;
  ++im.squareSteps;
}

void GpuWater::readSquares(std::vector<double>& out) {
  Impl& im = *impl_;
  out.assign(static_cast<size_t>(n_) * n_, 0.0);
  if (!ok() || im.squares[0].width != n_) return;
  std::vector<float> sums;
  readTarget(im.squares[im.squaresCur], 1, sums);
  for (size_t i = 0; i < out.size() && i < sums.size(); ++i) out[i] = sums[i];
}

int GpuWater::squareSteps() const { return impl_->squareSteps; }

GLuint GpuWater::squaresTexture() const { return impl_->squares[impl_->squaresCur].texture; }

}  // namespace sumyeon
