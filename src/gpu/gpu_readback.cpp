// The GPU water's reads back to the CPU (see gpu_water.h): the whole state and the heights
// (read now, a band of rows at a time), the line read's corners (a gather pass, read now or
// behind a fence) and the chunked snapshot (a packed copy read a band at a time behind the
// fences endFrame() sets). The passes that change the water are in gpu_water.cpp.
#include "gpu/gpu_water.h"

#include <algorithm>
#include <cstring>

#include "gpu/gpu_pass.h"
#include "gpu/gpu_water_impl.h"

#ifdef __EMSCRIPTEN__
// WebGL2's getBufferSubData, which emscripten binds but GLES3/gl3.h does not declare.
extern "C" void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
#endif

namespace sumyeon {
namespace {
constexpr int kGatherWidth = 1024;  // the gather target wraps at this width
}  // namespace

// A pixel-pack buffer's bytes into `out`: getBufferSubData in WebGL2, a mapped range in ES 3.0.
void readPackBuffer(GLuint buffer, size_t bytes, void* out) {
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
#ifdef __EMSCRIPTEN__
  glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes), out);
#else
  void* p = glMapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(bytes), GL_MAP_READ_BIT);
  if (p) { std::memcpy(out, p, bytes); glUnmapBuffer(GL_PIXEL_PACK_BUFFER); }
#endif
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

// glReadPixels of rows [row, row + rows) of `t` into `buffer` (RGBA floats), without waiting:
// an IdleRead (below) says when the buffer may be read.
void readRowsAsync(const RenderTarget& t, int row, int rows, GLuint buffer) {
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, buffer);
  size_t bytes = static_cast<size_t>(t.width) * rows * 16;
  glBufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_READ);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, row, t.width, rows, GL_RGBA, GL_FLOAT, nullptr);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glFlush();
}

// Whether the GPU passed `fence` (never waits). NOTE: WebGL updates a fence's status only
// between tasks, so the answer comes a frame later at the earliest.
bool fencePassed(GLsync fence) {
  GLenum r = glClientWaitSync(fence, 0, 0);
  return r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED || r == GL_WAIT_FAILED;
}
namespace {
constexpr int kSnapPatience = 120;  // frames a snapshot band waits for an idle GPU (pumpSnapshot)
// and a line read (pollCorners), which a plot waits for. NOTE: SwiftShader runs a frame
// behind even at grid 128, so its GPU is rarely idle at a frame's start; a line is read by the
// third frame and then waits for the frame still in flight (grid 4096 there: 0.2-2 s).
constexpr int kLinePatience = 2;

// Rows [row, row + rows) of an RGBA read (`rgba`, width n) into the three fields of `s`:
// r = h[t], g = h[t-1] from the state, or all three from the snapshot's packed copy.
void unpackRows(const float* rgba, int n, int row, int rows, FieldState& s, bool packed) {
  size_t first = static_cast<size_t>(row) * n, count = static_cast<size_t>(rows) * n;
  for (size_t i = 0; i < count; ++i) {
    s.current[first + i] = rgba[4 * i];
    s.previous[first + i] = rgba[4 * i + 1];
    if (packed) s.fixHeight[first + i] = rgba[4 * i + 2];
  }
}
void sizeState(FieldState& s, int n) {
  size_t cells = static_cast<size_t>(n) * n;
  s.n = n;
  s.current.resize(cells);
  s.previous.resize(cells);
  s.fixHeight.resize(cells);
}
// Rows of `t` read now into `rgba`, a band at a time of at most kBandCells texels.
constexpr size_t kBandCells = size_t{1} << 20;
int bandRows(int n) { return std::max(1, static_cast<int>(kBandCells / static_cast<size_t>(n))); }
void readRows(const RenderTarget& t, int row, int rows, std::vector<float>& rgba) {
  rgba.resize(static_cast<size_t>(t.width) * rows * 4);
  GLint previous = 0;
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &previous);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, row, t.width, rows, GL_RGBA, GL_FLOAT, rgba.data());
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
}

// The gather pass's cells as an RG32I texture, and a target with a texel per cell.
std::string gatherInto(GpuWater::Impl& im, GLuint vertexArray, const std::vector<GridCell>& cells, int n,
                       GpuPrecision precision) {
  int width = std::min(static_cast<int>(cells.size()), kGatherWidth);
  int height = static_cast<int>((cells.size() + kGatherWidth - 1) / kGatherWidth);
  // NOTE: grown, never shrunk: a new target is an allocation whose check (glGetError) waits
  // for the GPU, and reads of several lengths (the cross-section, the narrator's) come
  // every frame. Cell k sits at texel (k % W, k / W) of the target's row length W.
  if (im.gather.width < width || im.gather.height < height) {
    int w = height > 1 ? kGatherWidth : std::max(width, im.gather.width), h = std::max(height, im.gather.height);
    std::string e = createTarget(im.gather, w, h, auxFormat(precision), GL_RGBA, nullptr);
    if (!e.empty()) { destroyTarget(im.gather); return e; }  // asked again next time
  }
  width = im.gather.width;
  height = static_cast<int>((cells.size() + width - 1) / width);
  std::vector<GLint> packed(static_cast<size_t>(width) * height * 2, 0);
  for (size_t k = 0; k < cells.size(); ++k) { packed[2 * k] = cells[k].col; packed[2 * k + 1] = cells[k].row; }
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  if (!im.cellsTexture) glGenTextures(1, &im.cellsTexture);
  glBindTexture(GL_TEXTURE_2D, im.cellsTexture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32I, width, height, 0, GL_RG_INTEGER, GL_INT, packed.data());
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  PassScope scope;
  GlProgram& p = im.gatherProgram;
  p.use();
  bindTexture(p.uniform("u_state"), 0, im.curState().texture);
  bindTexture(p.uniform("u_cells"), 1, im.cellsTexture);
  glUniform1i(p.uniform("u_n"), n);
  glUniform1i(p.uniform("u_width"), width);
  glUniform1i(p.uniform("u_count"), static_cast<GLint>(cells.size()));
  drawInto(im.gather, vertexArray);
  return "";
}
}  // namespace

bool IdleRead::ready(int patience, bool now) {
  if (!pending) return false;
  if (!fence) {
    fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    glFlush();
    return false;
  }
  return fencePassed(fence) || frames >= patience || now;
}

void GpuWater::endFrame() {
  Impl& im = *impl_;
  im.probeRing.endFrame();  // this frame's probe rows, copied behind a fence
  im.snapRead.frameEnded();
  im.lineRead.frameEnded();
  if (im.snapRead.pending || im.lineRead.pending) glFlush();
}

void GpuWater::recordCorners(const std::vector<GridCell>& cells, long long tag) {
  if (ok()) impl_->probeRing.record(impl_->gatherProgram, impl_->curState().texture, n_, cells, tag, precision_,
                                    impl_->vertexArray);
}

void GpuWater::takeCorners(std::vector<CornerRow>& out, bool wait) {
  if (ok()) impl_->probeRing.take(out, wait);
}

FieldState GpuWater::readState() {
  FieldState s;
  readStateInto(s);
  return s;
}

void GpuWater::readStateInto(FieldState& s) {
  sizeState(s, n_);
  if (!ok()) {
    std::fill(s.current.begin(), s.current.end(), 0.0f);
    std::fill(s.previous.begin(), s.previous.end(), 0.0f);
    std::fill(s.fixHeight.begin(), s.fixHeight.end(), 0.0f);
    return;
  }
  std::vector<float> rgba;
  int band = bandRows(n_);
  for (int row = 0; row < n_; row += band) {
    int rows = std::min(band, n_ - row);
    readRows(impl_->curState(), row, rows, rgba);
    unpackRows(rgba.data(), n_, row, rows, s, false);
    readRows(impl_->fix[impl_->fixCur], row, rows, rgba);
    size_t first = static_cast<size_t>(row) * n_, count = static_cast<size_t>(rows) * n_;
    for (size_t i = 0; i < count; ++i) s.fixHeight[first + i] = rgba[4 * i];
  }
}

void GpuWater::readHeights(std::vector<float>& out) {
  out.resize(static_cast<size_t>(n_) * n_);
  if (!ok()) { std::fill(out.begin(), out.end(), 0.0f); return; }
  // NOTE: issue 11: a band of rows at a time, so the RGBA read's temporary is at most
  // kBandCells texels (16 MiB), not the whole field's 16 B a cell.
  std::vector<float> rgba;
  int band = bandRows(n_);
  for (int row = 0; row < n_; row += band) {
    int rows = std::min(band, n_ - row);
    readRows(impl_->curState(), row, rows, rgba);
    size_t first = static_cast<size_t>(row) * n_, count = static_cast<size_t>(rows) * n_;
    for (size_t i = 0; i < count; ++i) out[first + i] = rgba[4 * i];
  }
}

void GpuWater::readCorners(const std::vector<GridCell>& cells, std::vector<float>& out) {
  out.assign(cells.size() * 4, 0.0f);
  if (!ok() || cells.empty()) return;
  if (!gatherInto(*impl_, impl_->vertexArray, cells, n_, precision_).empty()) {
    WaterBackend::readCorners(cells, out);  // no gather target: the whole field, as before
    return;
  }
  std::vector<float> rgba;
  readTarget(impl_->gather, 4, rgba);
  std::copy(rgba.begin(), rgba.begin() + static_cast<std::ptrdiff_t>(out.size()), out.begin());
}

bool GpuWater::requestCorners(const std::vector<GridCell>& cells) {
  Impl& im = *impl_;
  if (!ok() || cells.empty() || im.lineRead.pending) return false;
  if (!gatherInto(im, im.vertexArray, cells, n_, precision_).empty()) return false;
  if (!im.lineBuffer) glGenBuffers(1, &im.lineBuffer);
  // Fenced by endFrame(), like a snapshot band: read once a frame has ended with the GPU idle.
  int rows = static_cast<int>((cells.size() + im.gather.width - 1) / im.gather.width);
  readRowsAsync(im.gather, 0, rows, im.lineBuffer);
  im.lineCount = cells.size();
  im.lineTexels = static_cast<size_t>(im.gather.width) * rows;
  im.lineRead.ask();
  return true;
}

int GpuWater::pollCorners(std::vector<float>& out) {
  Impl& im = *impl_;
  if (!im.lineRead.pending) return -1;
  if (!im.lineRead.ready(kLinePatience)) return 0;
  im.lineRead.drop();
  std::vector<float> rgba(im.lineTexels * 4);  // the rows asked for, at their row length
  readPackBuffer(im.lineBuffer, rgba.size() * sizeof(float), rgba.data());
  out.assign(rgba.begin(), rgba.begin() + static_cast<std::ptrdiff_t>(im.lineCount * 4));
  return 1;
}

void GpuWater::startSnapshot(FieldState& into) {
  Impl& im = *impl_;
  if (!ok()) return;
  sizeState(into, n_);
  {
    PassScope scope;
    GlProgram& p = im.snapshotPack;
    p.use();
    bindTexture(p.uniform("u_state"), 0, im.curState().texture);
    bindTexture(p.uniform("u_fix"), 1, im.fix[im.fixCur].texture);
    drawInto(im.aux, im.vertexArray);
  }
  im.snapRead.drop();
  im.packedAt = im.imprints;
  im.snapRow = -1;
  im.snapNext = 0;
}

int GpuWater::pumpSnapshot(FieldState& into, int rows, bool now) {
  Impl& im = *impl_;
  if (!ok() || into.n != n_) return -1;
  // NOTE: a band already asked for is safe in its pixel-pack buffer (GL keeps the order of
  // commands): only the bands still to be read from the packed copy are lost to an imprint.
  bool lastBandAsked = im.snapRow >= 0 && im.snapNext >= n_;
  if (im.packedAt != im.imprints && !lastBandAsked) {  // an imprint (or a reset) wrote over the packed copy
    im.snapRead.drop();
    im.snapRow = -1;
    return -1;
  }
  if (im.snapRow >= 0) {
    // NOTE: a renderer that is always a frame or more behind (SwiftShader) may never show an
    // idle GPU at a frame's start: after kSnapPatience frames (or when the caller says `now`)
    // the band is read anyway, and that read waits for the frames in flight.
    if (!im.snapRead.ready(kSnapPatience, now)) return 0;
    im.snapRead.drop();
    std::vector<float> rgba(static_cast<size_t>(n_) * im.snapRows * 4);
    readPackBuffer(im.snapBuffer, rgba.size() * sizeof(float), rgba.data());
    unpackRows(rgba.data(), n_, im.snapRow, im.snapRows, into, true);
    im.snapRow = -1;
    if (im.snapNext >= n_) { im.snapNext = 0; return 1; }
  }
  if (!im.snapBuffer) glGenBuffers(1, &im.snapBuffer);
  int band = std::min(std::max(rows, 1), n_ - im.snapNext);
  // NOTE: no fence yet: endFrame() sets one after each frame's last pass, so that once the
  // newest has passed, the band's read-back (at the start of the next frame, before any of its
  // passes) has no GPU work left to wait for. Fenced right after glReadPixels instead, the read
  // waited for every frame issued since: 0.75-3.7 s at grid 4096 on SwiftShader.
  readRowsAsync(im.aux, im.snapNext, band, im.snapBuffer);
  im.snapRead.ask();
  im.snapRow = im.snapNext;
  im.snapRows = band;
  im.snapNext += band;
  return 0;
}

}  // namespace sumyeon
