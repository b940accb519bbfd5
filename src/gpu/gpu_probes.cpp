// The probes' ring on the GPU (see gpu_probes.h).
#include "gpu/gpu_probes.h"

#include <algorithm>

#include "core/probes.h"
#include "gpu/gpu_pass.h"
#include "gpu/gpu_water_impl.h"

namespace sumyeon {

void GpuProbeRing::record(GlProgram& gather, GLuint state, int n, const std::vector<GridCell>& cells, long long tag,
                          GpuPrecision precision, GLuint vertexArray) {
  if (cells.empty() || cells.size() > static_cast<size_t>(kMaxProbes)) return;
  if (!target_.framebuffer) {
    if (!createTarget(target_, kMaxProbes, kRows, auxFormat(precision), GL_RGBA, nullptr).empty()) {
      destroyTarget(target_);
      return;  // no ring: these steps go unrecorded (tried again next step)
    }
  }
  if (!rowTags_.empty() && static_cast<int>(cells.size()) != static_cast<int>(cells_.size())) copyRows();
  bool same = cells.size() == cells_.size() &&
              std::equal(cells.begin(), cells.end(), cells_.begin(),
                         [](const GridCell& a, const GridCell& b) { return a.col == b.col && a.row == b.row; });
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  if (!cellsTexture_) glGenTextures(1, &cellsTexture_);
  if (!same) {
    std::vector<GLint> packed;
    for (const GridCell& c : cells) packed.insert(packed.end(), {c.col, c.row});
    glBindTexture(GL_TEXTURE_2D, cellsTexture_);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32I, static_cast<GLsizei>(cells.size()), 1, 0, GL_RG_INTEGER, GL_INT, packed.data());
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
    cells_ = cells;
  }
  int row = static_cast<int>(rowTags_.size());
  {
    PassScope scope;
    gather.use();
    bindTexture(gather.uniform("u_state"), 0, state);
    bindTexture(gather.uniform("u_cells"), 1, cellsTexture_);
    glUniform1i(gather.uniform("u_n"), n);
    glUniform1i(gather.uniform("u_width"), static_cast<GLint>(cells.size()));
    glUniform1i(gather.uniform("u_count"), static_cast<GLint>(cells.size()));
    glUniform1i(gather.uniform("u_row0"), row);
    glBindFramebuffer(GL_FRAMEBUFFER, target_.framebuffer);
    glViewport(0, row, static_cast<GLsizei>(cells.size()), 1);  // this step's row only
    glBindVertexArray(vertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glUniform1i(gather.uniform("u_row0"), 0);  // the line read's gathers start at row 0
  }
  rowTags_.push_back(tag);
  if (static_cast<int>(rowTags_.size()) == kRows) copyRows();
}

void GpuProbeRing::copyRows() {
  if (rowTags_.empty() || !target_.framebuffer) return;
  Copy c;
  c.tags.swap(rowTags_);
  c.cells = static_cast<int>(cells_.size());
  c.width = target_.width;
  if (!freeBuffers_.empty()) { c.buffer = freeBuffers_.back(); freeBuffers_.pop_back(); }
  else glGenBuffers(1, &c.buffer);
  readRowsAsync(target_, 0, static_cast<int>(c.tags.size()), c.buffer);
  c.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  glFlush();
  inFlight_.push_back(std::move(c));
}

void GpuProbeRing::endFrame() { copyRows(); }

void GpuProbeRing::take(std::vector<WaterBackend::CornerRow>& out, bool wait) {
  if (wait) copyRows();
  size_t done = 0;
  for (; done < inFlight_.size(); ++done) {
    Copy& c = inFlight_[done];
    GLenum status = glClientWaitSync(c.fence, 0, 0);
    // NOTE: a lost context fails every wait: what is in flight is gone (no zeros read as heights).
    if (status == GL_WAIT_FAILED) { abandon(); return; }
    bool passed = status == GL_ALREADY_SIGNALED || status == GL_CONDITION_SATISFIED;
    if (!wait && !passed) break;  // later copies are later still
    std::vector<float> rgba(static_cast<size_t>(c.width) * c.tags.size() * 4);
    readPackBuffer(c.buffer, rgba.size() * sizeof(float), rgba.data());
    for (size_t r = 0; r < c.tags.size(); ++r) {
      const float* row = rgba.data() + r * static_cast<size_t>(c.width) * 4;
      out.push_back(WaterBackend::CornerRow{c.tags[r], std::vector<float>(row, row + 4 * c.cells)});
    }
    glDeleteSync(c.fence);
    freeBuffers_.push_back(c.buffer);
  }
  inFlight_.erase(inFlight_.begin(), inFlight_.begin() + static_cast<std::ptrdiff_t>(done));
}

void GpuProbeRing::release() {
  for (Copy& c : inFlight_) {
    glDeleteSync(c.fence);
    freeBuffers_.push_back(c.buffer);
  }
  for (GLuint b : freeBuffers_) glDeleteBuffers(1, &b);
  if (cellsTexture_) glDeleteTextures(1, &cellsTexture_);
  destroyTarget(target_);
  abandon();
}

void GpuProbeRing::abandon() {
  target_ = RenderTarget{};
  cellsTexture_ = 0;
  cells_.clear();
  rowTags_.clear();
  inFlight_.clear();
  freeBuffers_.clear();
}

}  // namespace sumyeon
