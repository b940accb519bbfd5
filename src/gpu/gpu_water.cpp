// The GPU water (see gpu_water.h): the convolution, the capture and the imprint's passes
// (imprint, imprint_prev, and for the volume-keeping rim imprint_rows, imprint_total and
// imprint_rim, which draws back into the state the imprint started from instead of swapping),
// the point gather, the line read and the chunked snapshot with their fenced read-backs.
#include "gpu/gpu_water.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "core/bodies.h"
#include "gpu/gl_program.h"
#include "gpu/gpu_gather.h"
#include "gpu/glsl_shared.h"
#include "gpu/gpu_pass.h"

#ifdef __EMSCRIPTEN__
// WebGL2's getBufferSubData, which emscripten binds but GLES3/gl3.h does not declare.
extern "C" void glGetBufferSubData(GLenum target, GLintptr offset, GLsizeiptr size, void* data);
#endif

namespace sumyeon {
namespace {

// The shaders' u_kernel: the presets' fast sums (4, 8), or 0 for the weights u_weights.
GLint kernelCode(Kernel k) { return k == Kernel::Eight ? 8 : k == Kernel::Four ? 4 : 0; }

constexpr int kProgramCount = 10;
constexpr const char* kPrograms[kProgramCount] = {"convolve", "capture", "imprint", "copy",
                                                  "imprint_prev", "imprint_rows",
                                                  "imprint_total", "imprint_rim", "gather",
                                                  "snapshot_pack"};
constexpr int kGatherWidth = 1024;  // the gather target wraps at this width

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
constexpr int kImprintSlots = kImprintVec4s;  // glsl_shared.h
constexpr int kSnapPatience = 120;  // frames a snapshot band waits for an idle GPU (pumpSnapshot)
// and a line read (pollCorners), which a plot waits for. NOTE: SwiftShader runs a frame
// behind even at grid 128, so its GPU is rarely idle at a frame's start; a line is read by the
// third frame and then waits for the frame still in flight (grid 4096 there: 0.2-2 s).
constexpr int kLinePatience = 2;

// A read-back that waits for a frame to end with the GPU idle: fenced anew after every frame
// (frameEnded(), from GpuWater::endFrame()), so once the newest fence has passed, the GPU has
// nothing of this page queued and the read at the next frame's start is a copy.
struct IdleRead {
  GLsync fence = nullptr;
  int frames = 0;        // frames ended since it was asked for
  bool pending = false;  // asked for, not yet read back

  void ask() { drop(); pending = true; }
  void drop() {
    if (fence) glDeleteSync(fence);
    forget();
  }
  void forget() {  // also after a lost context took the fence
    fence = nullptr;
    frames = 0;
    pending = false;
  }
  void frameEnded() {
    if (!pending) return;
    if (fence) glDeleteSync(fence);
    fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    ++frames;
  }
  // Whether it may be read now: the newest fence has passed, or `patience` frames went by, or
  // the caller says it must be read now (`now`; the read then waits for the frames in flight).
  // With no frame ended since it was asked for, it is fenced here and read at a later call.
  bool ready(int patience, bool now = false) {
    if (!pending) return false;
    if (!fence) {
      fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
      glFlush();
      return false;
    }
    return fencePassed(fence) || frames >= patience || now;
  }
};

}  // namespace

struct GpuWater::Impl {
  RenderTarget state[2], fix[2];
  RenderTarget aux, rows, total;  // the imprint's working texels, the rim's row and total sums
  RenderTarget gather;            // the line read's corners (RGBA), sized to the last request
  GLuint cellsTexture = 0;        // RG32I: the cells the gather pass reads
  GLuint lineBuffer = 0, snapBuffer = 0;  // pixel-pack buffers of the async reads
  IdleRead lineRead, snapRead;  // the line's texels, the snapshot's band in flight
  size_t lineCount = 0;
  int snapRow = -1, snapRows = 0, snapNext = 0;  // band in flight (snapRow, snapRows), next to ask
  unsigned imprints = 0, packedAt = 0;           // aux generation: an imprint overwrites the pack
  int cur = 0, fixCur = 0;
  GlProgram programs[kProgramCount];
  GlProgram &convolve = programs[0], &capture = programs[1], &imprint = programs[2],
            &copy = programs[3], &imprintPrev = programs[4], &imprintRows = programs[5],
            &imprintTotal = programs[6], &imprintRim = programs[7], &gatherProgram = programs[8],
            &snapshotPack = programs[9];
  GLuint vertexArray = 0;
  GpuGather floatSamples;  // the floaters' water samples (gpu_gather.h)
  std::vector<float> sponge = std::vector<float>(kSpongeSlots, 1.0f);
  int spongeWidth = 0;
  StepOptions spongeFor{};
  int spongeForN = -1;

  GlProgram& program(int i) { return programs[i]; }
  RenderTarget* targets[8] = {&state[0], &state[1], &fix[0], &fix[1], &aux, &rows, &total, &gather};
  void dropAsync(bool deleteObjects) {
    if (deleteObjects) {
      lineRead.drop();
      snapRead.drop();
      if (lineBuffer) glDeleteBuffers(1, &lineBuffer);
      if (snapBuffer) glDeleteBuffers(1, &snapBuffer);
      if (cellsTexture) glDeleteTextures(1, &cellsTexture);
    }
    lineRead.forget();
    snapRead.forget();
    lineBuffer = snapBuffer = cellsTexture = 0;
    lineCount = 0;
    snapRow = -1;
    snapNext = 0;
  }
  RenderTarget& curState() { return state[cur]; }
  RenderTarget& nextState() { return state[1 - cur]; }
};

GpuWater::GpuWater(int n, float size, GpuPrecision precision)
    : impl_(std::make_unique<Impl>()), n_(n), size_(size), precision_(precision) {
  rebuild();
}

GpuWater::~GpuWater() {
  for (int i = 0; i < kProgramCount; ++i) impl_->program(i).release();
  for (RenderTarget* t : impl_->targets) destroyTarget(*t);
  impl_->dropAsync(true);
  if (impl_->vertexArray) glDeleteVertexArrays(1, &impl_->vertexArray);
}

bool GpuWater::rebuild() {
  error_.clear();
  if (n_ < 2 || !(size_ > 0.0f)) {
    error_ = "GpuWater: needs a grid of at least 2 and a size > 0";
    return false;
  }
  enableFloatTargets();  // again after a context loss: a restored context has none
  for (int i = 0; i < kProgramCount; ++i) {
    std::string e = impl_->program(i).build("fullscreen", kPrograms[i]);
    if (!e.empty()) { error_ = "GpuWater: " + e; return false; }
  }
  if (!impl_->vertexArray) glGenVertexArrays(1, &impl_->vertexArray);
  if (std::string e = impl_->floatSamples.build(); !e.empty()) { error_ = "GpuWater: " + e; return false; }
  reset(n_, size_);
  return ok();
}

void GpuWater::abandonGlObjects() {
  for (int i = 0; i < kProgramCount; ++i) impl_->program(i).abandon();
  for (RenderTarget* t : impl_->targets) abandonTarget(*t);
  impl_->floatSamples.abandon();
  impl_->dropAsync(false);
  impl_->vertexArray = 0;
}

void GpuWater::reset(int n, float size) {
  n_ = n;
  size_ = size;
  impl_->cur = impl_->fixCur = 0;
  ++impl_->imprints;   // a snapshot under way reads a target that is gone
  impl_->snapRow = -1;
  impl_->snapRead.drop();
  const char* what = precision_ == GpuPrecision::Float32 ? "32-bit" : "16-bit";
  for (int i = 0; i < 2; ++i) {
    std::string e = createTarget(impl_->state[i], n, n, stateFormat(precision_), GL_RG, nullptr);
    if (e.empty()) e = createTarget(impl_->fix[i], n, n, fixFormat(precision_), GL_RED, nullptr);
    if (!e.empty()) { error_ = std::string("GpuWater: ") + what + " float target: " + e; return; }
  }
  std::string e = createTarget(impl_->aux, n, n, auxFormat(precision_), GL_RGBA, nullptr);
  if (e.empty()) e = createTarget(impl_->rows, 1, n, auxFormat(precision_), GL_RGBA, nullptr);
  if (e.empty()) e = createTarget(impl_->total, 1, 1, auxFormat(precision_), GL_RGBA, nullptr);
  if (!e.empty()) error_ = std::string("GpuWater: ") + what + " float target: " + e;
}

void GpuWater::capture(const std::vector<CaptureDisk>& disks) {
  if (!ok() || disks.empty()) return;
  PassScope scope;
  GlProgram& p = impl_->capture;
  p.use();
  glUniform1f(p.uniform("u_size"), size_);
  glUniform1f(p.uniform("u_spacing"), size_ / static_cast<float>(n_ - 1));
  glUniform1ui(p.uniform("u_zeroBits"), 0u);
  // NOTE: every disc copies the same h[t], so splitting the list over passes is exact.
  for (size_t first = 0; first < disks.size(); first += kDisksPerPass) {
    size_t count = std::min(disks.size() - first, static_cast<size_t>(kDisksPerPass));
    std::vector<float> packed(count * 4, 0.0f);
    for (size_t k = 0; k < count; ++k) {
      const CaptureDisk& d = disks[first + k];
      packed[k * 4] = d.x; packed[k * 4 + 1] = d.z; packed[k * 4 + 2] = d.radius;
    }
    bindTexture(p.uniform("u_state"), 0, impl_->curState().texture);
    bindTexture(p.uniform("u_fix"), 1, impl_->fix[impl_->fixCur].texture);
    glUniform1i(p.uniform("u_count"), static_cast<GLint>(count));
    glUniform4fv(p.uniform("u_disks"), static_cast<GLsizei>(count), packed.data());
    drawInto(impl_->fix[1 - impl_->fixCur], impl_->vertexArray);  // Table 1, step 1
    impl_->fixCur = 1 - impl_->fixCur;
  }
}

void GpuWater::imprint(const std::vector<Imprint>& imprints, const ImprintOptions& options) {
  if (!ok() || imprints.empty()) return;
  // NOTE: the deepest-dent rule needs every sphere in one pass; the Scene already keeps at
  // most kMaxImprints (limitImprints); a longer list is cut the same way here.
  std::vector<Imprint> list = imprints;
  limitImprints(list);
  // The same plan as the CPU's: geometry, footprint box and rim weight from the same floats.
  ImprintPlan plan = planImprints(list, n_, size_, options);
  if (plan.footprints.empty()) return;
  std::vector<float> packed(list.size() * kImprintSlots * 4, 0.0f);
  for (size_t k = 0; k < list.size(); ++k) {
    const Imprint& m = list[k];
    const ImprintGeometry& g = plan.geometry[k];
    float* v = &packed[k * kImprintSlots * 4];
    v[0] = m.x; v[1] = m.y; v[2] = m.z; v[3] = m.radius;
    v[4] = m.mode; v[5] = m.accelFactor; v[6] = m.travel; v[7] = g.rIn;
    v[8] = g.rIn2; v[9] = g.rOut2; v[10] = g.invBand;
  }
  const GLsizei slots = static_cast<GLsizei>(list.size() * kImprintSlots);
  Impl& im = *impl_;
  ++im.imprints;  // the working texels are the snapshot's packed copy: it starts again
  PassScope scope;
  RenderTarget& before = im.curState();
  {  // Table 1, steps 3 and 4, and the first half of step 6: into the working texels.
    GlProgram& p = im.imprint;
    p.use();
    bindTexture(p.uniform("u_state"), 0, before.texture);
    bindTexture(p.uniform("u_fix"), 1, im.fix[im.fixCur].texture);
    glUniform1f(p.uniform("u_size"), size_);
    glUniform1f(p.uniform("u_spacing"), plan.spacing);
    glUniform1f(p.uniform("u_invSoft"), plan.invSoft);
    glUniform1i(p.uniform("u_form"), static_cast<GLint>(options.form));
    glUniform1i(p.uniform("u_count"), static_cast<GLint>(list.size()));
    glUniform1ui(p.uniform("u_zeroBits"), 0u);
    glUniform4fv(p.uniform("u_imprints"), slots, packed.data());
    drawInto(im.aux, im.vertexArray);
  }
  {  // Step 6: equation (3)'s h[t-1] from the rest state of the new h[t].
    GlProgram& p = im.imprintPrev;
    p.use();
    bindTexture(p.uniform("u_aux"), 0, im.aux.texture);
    glUniform1i(p.uniform("u_n"), n_);
    glUniform1i(p.uniform("u_kernel"), kernelCode(options.kernel));
    glUniform1fv(p.uniform("u_weights"), 9, options.weights.data());
    glUniform1ui(p.uniform("u_zeroBits"), 0u);
    drawInto(im.nextState(), im.vertexArray);
  }
  if (!options.keepVolume || !(plan.rimWeight > 0.0)) {
    im.cur = 1 - im.cur;
    return;
  }
  const CellBox& box = plan.footprints;
  {  // The changes' sums: one fragment a row of the footprint box, then one for the rows.
    GlProgram& p = im.imprintRows;
    p.use();
    bindTexture(p.uniform("u_before"), 0, before.texture);
    bindTexture(p.uniform("u_after"), 1, im.nextState().texture);
    glUniform4i(p.uniform("u_box"), box.c0, box.c1, box.r0, box.r1);
    glUniform1ui(p.uniform("u_zeroBits"), 0u);
    glBindFramebuffer(GL_FRAMEBUFFER, im.rows.framebuffer);
    glViewport(0, 0, 1, box.r1 - box.r0 + 1);
    glBindVertexArray(im.vertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    GlProgram& t = im.imprintTotal;
    t.use();
    bindTexture(t.uniform("u_rows"), 0, im.rows.texture);
    glUniform1i(t.uniform("u_count"), box.r1 - box.r0 + 1);
    glUniform1ui(t.uniform("u_zeroBits"), 0u);
    drawInto(im.total, im.vertexArray);
  }
  {  // The rim: back into the state the imprint started from.
    GlProgram& p = im.imprintRim;
    p.use();
    bindTexture(p.uniform("u_state"), 0, im.nextState().texture);
    bindTexture(p.uniform("u_total"), 1, im.total.texture);
    glUniform1f(p.uniform("u_size"), size_);
    glUniform1f(p.uniform("u_spacing"), plan.spacing);
    glUniform1f(p.uniform("u_invWeight"), static_cast<float>(1.0 / plan.rimWeight));
    glUniform1i(p.uniform("u_count"), static_cast<GLint>(list.size()));
    glUniform1ui(p.uniform("u_zeroBits"), 0u);
    glUniform4fv(p.uniform("u_imprints"), slots, packed.data());
    drawInto(before, im.vertexArray);
  }
}

void GpuWater::convolve(const StepOptions& o) {
  if (!ok()) return;
  bool same = impl_->spongeForN == n_ && o.boundary == impl_->spongeFor.boundary &&
              o.sponge == impl_->spongeFor.sponge;
  if (!same) {
    // The CPU's own profile values, so both paths multiply by identical factors.
    std::vector<float> profile = spongeProfile(n_, o);
    impl_->spongeWidth = o.boundary == Boundary::Absorb ? std::min({o.sponge, n_ / 2, kSpongeSlots}) : 0;
    for (int d = 0; d < impl_->spongeWidth; ++d) impl_->sponge[static_cast<size_t>(d)] = profile[static_cast<size_t>(d)];
    impl_->spongeFor = o;
    impl_->spongeForN = n_;
  }
  PassScope scope;
  GlProgram& p = impl_->convolve;
  p.use();
  bindTexture(p.uniform("u_state"), 0, impl_->curState().texture);
  glUniform1i(p.uniform("u_n"), n_);
  glUniform1i(p.uniform("u_kernel"), kernelCode(o.kernel));
  glUniform1fv(p.uniform("u_weights"), 9, o.weights.data());
  glUniform1f(p.uniform("u_damping"), o.damping);  // paper: Dp
  glUniform1i(p.uniform("u_spongeWidth"), impl_->spongeWidth);
  glUniform1ui(p.uniform("u_zeroBits"), 0u);
  glUniform4fv(p.uniform("u_sponge"), kSpongeSlots / 4, impl_->sponge.data());
  drawInto(impl_->nextState(), impl_->vertexArray);  // Table 1, step 8
  impl_->cur = 1 - impl_->cur;
}

void GpuWater::requestSamples(const std::vector<glm::vec2>& points) {
  if (!ok()) return;
  impl_->floatSamples.request(impl_->curState().texture, n_, size_, points, impl_->vertexArray);
}

bool GpuWater::takeSamples(std::vector<float>& out, bool wait) {
  return ok() && impl_->floatSamples.take(out, wait);
}

bool GpuWater::samplesInFlight() const { return ok() && impl_->floatSamples.pending(); }
void GpuWater::newFrame() { impl_->floatSamples.newFrame(); }

void GpuWater::endFrame() {
  Impl& im = *impl_;
  im.snapRead.frameEnded();
  im.lineRead.frameEnded();
  if (im.snapRead.pending || im.lineRead.pending) glFlush();
}

FieldState GpuWater::readState() {
  FieldState s;
  readStateInto(s);
  return s;
}

namespace {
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
}  // namespace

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

size_t GpuWater::targetBytes() const {
  size_t bytes = 0;
  for (const RenderTarget* t : impl_->targets) {
    if (!t->texture) continue;
    size_t texel = 16;
    if (t == &impl_->state[0] || t == &impl_->state[1]) texel = precision_ == GpuPrecision::Float32 ? 8 : 4;
    else if (t == &impl_->fix[0] || t == &impl_->fix[1]) texel = precision_ == GpuPrecision::Float32 ? 4 : 2;
    else texel = precision_ == GpuPrecision::Float32 ? 16 : 8;
    bytes += texel * static_cast<size_t>(t->width) * t->height;
  }
  return bytes;
}

namespace {
// The gather pass's cells as an RG32I texture, and a target with a texel per cell.
std::string gatherInto(GpuWater::Impl& im, GLuint vertexArray, const std::vector<GridCell>& cells, int n,
                       GpuPrecision precision) {
  int width = std::min(static_cast<int>(cells.size()), kGatherWidth);
  int height = static_cast<int>((cells.size() + kGatherWidth - 1) / kGatherWidth);
  std::vector<GLint> packed(static_cast<size_t>(width) * height * 2, 0);
  for (size_t k = 0; k < cells.size(); ++k) { packed[2 * k] = cells[k].col; packed[2 * k + 1] = cells[k].row; }
  if (im.gather.width != width || im.gather.height != height) {
    std::string e = createTarget(im.gather, width, height, auxFormat(precision), GL_RGBA, nullptr);
    if (!e.empty()) { destroyTarget(im.gather); return e; }  // asked again next time
  }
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
  readRowsAsync(im.gather, 0, im.gather.height, im.lineBuffer);
  im.lineCount = cells.size();
  im.lineRead.ask();
  return true;
}

int GpuWater::pollCorners(std::vector<float>& out) {
  Impl& im = *impl_;
  if (!im.lineRead.pending) return -1;
  if (!im.lineRead.ready(kLinePatience)) return 0;
  im.lineRead.drop();
  std::vector<float> rgba(static_cast<size_t>(im.gather.width) * im.gather.height * 4);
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

std::string GpuWater::writeState(const FieldState& s) {
  // NOTE: a refused state is the caller's mistake, not the GPU's: it latches no error.
  if (std::string e = checkState(s); !e.empty()) return e;
  if (!ok()) return error_;
  size_t cells = static_cast<size_t>(s.n) * s.n;
  if (s.n != n_) reset(s.n, size_);
  std::vector<float> rg(cells * 2);
  for (size_t i = 0; i < cells; ++i) { rg[2 * i] = s.current[i]; rg[2 * i + 1] = s.previous[i]; }
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glBindTexture(GL_TEXTURE_2D, impl_->curState().texture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n_, n_, GL_RG, GL_FLOAT, rg.data());
  glBindTexture(GL_TEXTURE_2D, impl_->fix[impl_->fixCur].texture);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n_, n_, GL_RED, GL_FLOAT, s.fixHeight.data());
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  return "";
}

GLuint GpuWater::stateTexture() const { return impl_->state[impl_->cur].texture; }

double GpuWater::benchmarkPass(bool copy, int iterations) {
  if (!ok() || iterations < 1) return 0.0;
  float pixel[4];
  auto sync = [&] { readPixel(impl_->curState(), pixel); };
  sync();
  auto t0 = std::chrono::steady_clock::now();
  StepOptions options;  // 8-neighbour, absorbing border: the playground's default
  for (int i = 0; i < iterations; ++i) {
    if (!copy) { convolve(options); continue; }
    PassScope scope;
    impl_->copy.use();
    bindTexture(impl_->copy.uniform("u_state"), 0, impl_->curState().texture);
    drawInto(impl_->nextState(), impl_->vertexArray);
    impl_->cur = 1 - impl_->cur;
  }
  sync();
  auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(t1 - t0).count() / iterations;
}

}  // namespace sumyeon
