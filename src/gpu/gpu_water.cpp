// The GPU water's passes (see gpu_water.h): the convolution, the capture and the imprint's
// passes (imprint, imprint_prev, and for the volume-keeping rim imprint_rows, imprint_total
// and imprint_rim, which draws back into the state the imprint started from instead of
// swapping), the floaters' displace pass, and the state's and the lab's uploads. The reads
// back to the CPU (state, heights, the line read's gather and the chunked snapshot, with
// their fences) are in gpu_readback.cpp, the intensity's sums in gpu_intensity.cpp.
#include "gpu/gpu_water.h"

#include <algorithm>
#include <chrono>

#include "core/bodies.h"
#include "core/grid_coords.h"
#include "gpu/gpu_pass.h"
#include "gpu/gpu_water_impl.h"

namespace sumyeon {
namespace {

// The shaders' u_kernel: the presets' fast sums (4, 8), or 0 for the weights u_weights.
GLint kernelCode(Kernel k) { return k == Kernel::Eight ? 8 : k == Kernel::Four ? 4 : 0; }

constexpr const char* kPrograms[kProgramCount] = {"convolve", "capture", "imprint", "copy",
                                                  "imprint_prev", "imprint_rows",
                                                  "imprint_total", "imprint_rim", "gather",
                                                  "snapshot_pack", "convolve", "displace"};
// A variant's #defines: the last program is convolve.glsl with the wave lab.
const char* programDefines(int i) { return i == 10 ? "#define SUMYEON_LAB 1\n" : ""; }
constexpr int kImprintSlots = kImprintVec4s;  // glsl_shared.h

}  // namespace

GpuWater::GpuWater(int n, float size, GpuPrecision precision)
    : impl_(std::make_unique<Impl>()), n_(n), size_(size), precision_(precision) {
  rebuild();
}

GpuWater::~GpuWater() {
  for (int i = 0; i < kProgramCount; ++i) impl_->program(i).release();
  for (RenderTarget* t : impl_->targets) destroyTarget(*t);
  impl_->dropAsync(true);
  impl_->dropLab(true);
  impl_->dropSquares(true);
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
    std::string e = impl_->program(i).build("fullscreen", kPrograms[i], programDefines(i));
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
  impl_->probeRing.abandon();
  impl_->dropAsync(false);
  impl_->dropLab(false);  // re-uploaded at the next step with a lab
  impl_->dropSquares(false);  // the intensity's sums are lost: its mean starts again
  impl_->vertexArray = 0;
}

void GpuWater::reset(int n, float size) {
  n_ = n;
  size_ = size;
  impl_->cur = impl_->fixCur = 0;
  ++impl_->imprints;   // a snapshot under way reads a target that is gone
  impl_->snapRow = -1;
  impl_->snapRead.drop();
  impl_->labVersion = 0;  // the lab's field is uploaded anew (at the new grid)
  impl_->dropSquares(true);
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
  glUniform1f(p.uniform("u_spacing"), gridSpacing(size_, n_));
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

namespace {

// The imprint's passes, the CPU's phases (sphere_contact.cpp, applyImprints) one for one.
// The spheres as the shaders' uniform array: kImprintSlots vec4s each.
std::vector<float> packImprints(const std::vector<Imprint>& list, const ImprintPlan& plan) {
  std::vector<float> packed(list.size() * kImprintSlots * 4, 0.0f);
  for (size_t k = 0; k < list.size(); ++k) {
    const Imprint& m = list[k];
    const ImprintGeometry& g = plan.geometry[k];
    float* v = &packed[k * kImprintSlots * 4];
    v[0] = m.x; v[1] = m.y; v[2] = m.z; v[3] = m.radius;
    v[4] = m.mode; v[5] = m.accelFactor; v[6] = m.travel; v[7] = g.rIn;
    v[8] = g.rIn2; v[9] = g.rOut2; v[10] = g.invBand;
  }
  return packed;
}

// imprint.glsl: Table 1, steps 3 and 4 (imprintWinners, imprintShape), and the first half of
// step 6: into the working texels.
void imprintPass(GpuWater::Impl& im, const RenderTarget& before, float size, const ImprintPlan& plan,
                 const ImprintOptions& options, GLint count, const std::vector<float>& packed) {
  GlProgram& p = im.imprint;
  p.use();
  bindTexture(p.uniform("u_state"), 0, before.texture);
  bindTexture(p.uniform("u_fix"), 1, im.fix[im.fixCur].texture);
  glUniform1f(p.uniform("u_size"), size);
  glUniform1f(p.uniform("u_spacing"), plan.spacing);
  glUniform1f(p.uniform("u_invSoft"), plan.invSoft);
  glUniform1i(p.uniform("u_form"), static_cast<GLint>(options.form));
  glUniform1i(p.uniform("u_count"), count);
  glUniform1ui(p.uniform("u_zeroBits"), 0u);
  glUniform4fv(p.uniform("u_imprints"), count * kImprintSlots, packed.data());
  drawInto(im.aux, im.vertexArray);
}

// imprint_prev.glsl: step 6, equation (3)'s h[t-1] from the rest state of the new h[t]
// (imprintPrevPass).
void imprintPrevPass(GpuWater::Impl& im, int n, const ImprintOptions& options) {
  GlProgram& p = im.imprintPrev;
  p.use();
  bindTexture(p.uniform("u_aux"), 0, im.aux.texture);
  glUniform1i(p.uniform("u_n"), n);
  glUniform1i(p.uniform("u_kernel"), kernelCode(options.kernel));
  glUniform1fv(p.uniform("u_weights"), 9, options.weights.data());
  glUniform1ui(p.uniform("u_zeroBits"), 0u);
  drawInto(im.nextState(), im.vertexArray);
}

// imprint_rows.glsl and imprint_total.glsl: the changes' sums, one fragment a row of the
// footprint box, then one for the rows (the CPU adds them in imprintPrevPass's walk).
void imprintSumsPass(GpuWater::Impl& im, const RenderTarget& before, const CellBox& box) {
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

// imprint_rim.glsl: the rim, drawn back into the state the imprint started from
// (imprintRimPass).
void imprintRimPass(GpuWater::Impl& im, RenderTarget& before, float size, const ImprintPlan& plan,
                    GLint count, const std::vector<float>& packed) {
  GlProgram& p = im.imprintRim;
  p.use();
  bindTexture(p.uniform("u_state"), 0, im.nextState().texture);
  bindTexture(p.uniform("u_total"), 1, im.total.texture);
  glUniform1f(p.uniform("u_size"), size);
  glUniform1f(p.uniform("u_spacing"), plan.spacing);
  glUniform1f(p.uniform("u_invWeight"), static_cast<float>(1.0 / plan.rimWeight));
  glUniform1i(p.uniform("u_count"), count);
  glUniform1ui(p.uniform("u_zeroBits"), 0u);
  glUniform4fv(p.uniform("u_imprints"), count * kImprintSlots, packed.data());
  drawInto(before, im.vertexArray);
}

}  // namespace

void GpuWater::displace(const std::vector<Displacement>& list, float sign, float softness) {
  if (!ok() || list.empty()) return;
  PassScope scope;
  GlProgram& p = impl_->displace;
  p.use();
  const float spacing = gridSpacing(size_, n_);
  const float halfSoft = 0.5f * softness * spacing;  // float_pressure.cpp's, from the same floats
  glUniform1f(p.uniform("u_size"), size_);
  glUniform1f(p.uniform("u_spacing"), spacing);
  glUniform1f(p.uniform("u_invSoft"), halfSoft > 0.0f ? 1.0f / (2.0f * halfSoft) : 0.0f);
  glUniform1f(p.uniform("u_sign"), sign);
  glUniform1ui(p.uniform("u_zeroBits"), 0u);
  for (Batch batch : displacementBatches(list)) {
    const Displacement* at = list.data() + batch.begin;
    const size_t count = batch.end - batch.begin;
    CellBox box = displacementBox(at, count, n_, size_, halfSoft);
    std::vector<float> packed(count * 4 * kDisplaceVec4s);
    for (size_t k = 0; k < count; ++k) {
      const Displacement& m = at[k];
      float* v = &packed[k * 4 * kDisplaceVec4s];
      v[0] = m.x; v[1] = m.z; v[2] = m.radius; v[3] = m.depth;
      v[4] = m.gx; v[5] = m.gz; v[6] = footprintRadius(m.radius, halfSoft); v[7] = static_cast<float>(m.body);
    }
    bindTexture(p.uniform("u_state"), 0, impl_->curState().texture);
    glUniform4i(p.uniform("u_box"), box.c0, box.c1, box.r0, box.r1);
    glUniform1i(p.uniform("u_count"), static_cast<GLint>(count));
    glUniform4fv(p.uniform("u_spheres"), static_cast<GLsizei>(count * kDisplaceVec4s), packed.data());
    drawInto(impl_->nextState(), impl_->vertexArray);
    impl_->cur = 1 - impl_->cur;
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
  std::vector<float> packed = packImprints(list, plan);
  const GLint count = static_cast<GLint>(list.size());
  Impl& im = *impl_;
  ++im.imprints;  // the working texels are the snapshot's packed copy: it starts again
  PassScope scope;
  RenderTarget& before = im.curState();
  imprintPass(im, before, size_, plan, options, count, packed);
  imprintPrevPass(im, n_, options);
  if (!options.keepVolume || !(plan.rimWeight > 0.0)) {
    im.cur = 1 - im.cur;
    return;
  }
  imprintSumsPass(im, before, plan.footprints);
  imprintRimPass(im, before, size_, plan, count, packed);
}

namespace {

// The lab's field into its RG32F texture (r = s^2, 1 without a medium; g = 1 in a wall),
// when it is not the one the texture holds already.
void uploadLab(GpuWater::Impl& im, const LabField& f, int n) {
  if (im.labTexture && im.labN == n && f.version != 0 && f.version == im.labVersion) return;
  size_t cells = static_cast<size_t>(n) * n;
  std::vector<float> rg(cells * 2);
  for (size_t i = 0; i < cells; ++i) {
    rg[2 * i] = f.speed2.empty() ? 1.0f : f.speed2[i];
    rg[2 * i + 1] = !f.wall.empty() && f.wall[i] ? 1.0f : 0.0f;
  }
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  bool fresh = !im.labTexture || im.labN != n;
  if (!im.labTexture) glGenTextures(1, &im.labTexture);
  glBindTexture(GL_TEXTURE_2D, im.labTexture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (fresh) {
    // NOTE: RG32F is not filterable: nearest, or the texture is incomplete (texelFetch reads 0).
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RG32F, n, n, 0, GL_RG, GL_FLOAT, rg.data());
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n, n, GL_RG, GL_FLOAT, rg.data());
  }
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
  im.labN = n;
  im.labVersion = f.version;
  ++im.labUploads;
}

// The wave lab's uniforms of convolve.glsl (SUMYEON_LAB): its field (bound to unit 1) and
// the drives, as many as the uniform arrays hold (the Scene allows no more: kMaxSources).
void labUniforms(GpuWater::Impl& im, GlProgram& p, const LabField* field, const std::vector<SourceDrive>* drives) {
  glUniform1i(p.uniform("u_labField"), field ? 1 : 0);
  // NOTE: without a field the unit gets the state texture, never read (u_labField 0), so no
  // sampler of the program points at a unit without a complete texture (WebGL implementations
  // may warn of one at the draw; this Chromium on SwiftShader did not, either way).
  bindTexture(p.uniform("u_lab"), 1, field ? im.labTexture : im.curState().texture);
  size_t count = drives ? std::min(drives->size(), static_cast<size_t>(kMaxSources)) : 0;
  std::vector<float> points(static_cast<size_t>(kMaxSources) * 4, 0.0f), values(points.size(), 0.0f);
  for (size_t k = 0; k < count; ++k) {
    const SourceDrive& d = (*drives)[k];
    float* a = &points[k * 4];
    float* b = &values[k * 4];
    a[0] = d.cx, a[1] = d.cz, a[2] = d.ex, a[3] = d.ez;
    b[0] = d.segment ? 1.0f : 0.0f, b[1] = d.value, b[2] = driveInvLength2(d);
  }
  glUniform1i(p.uniform("u_driveCount"), static_cast<GLint>(count));
  glUniform4fv(p.uniform("u_drivePoints"), kMaxSources, points.data());
  glUniform4fv(p.uniform("u_driveValues"), kMaxSources, values.data());
}

}  // namespace

void GpuWater::convolve(const StepOptions& o) {
  if (!ok()) return;
  // The wave lab as the CPU step takes it (HeightField::step): a field of this grid, drives.
  const LabField* field = o.lab && o.lab->n == n_ && !o.lab->empty() ? o.lab : nullptr;
  const std::vector<SourceDrive>* drives = o.drives && !o.drives->empty() ? o.drives : nullptr;
  if (field) uploadLab(*impl_, *field, n_);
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
  GlProgram& p = field || drives ? impl_->convolveLab : impl_->convolve;
  p.use();
  if (field || drives) labUniforms(*impl_, p, field, drives);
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
  if (impl_->labTexture) bytes += 8 * static_cast<size_t>(impl_->labN) * impl_->labN;  // RG32F
  return bytes;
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

int GpuWater::labUploads() const { return impl_->labUploads; }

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

// The wave lab's medium (issue 22, item 2), as water-bench's row: the lab pass with s = 0.5
// over the square's west half (every row half slowed), ms a pass, timed as benchmarkPass.
double GpuWater::benchmarkMediumPass(int iterations) {
  if (!ok() || iterations < 1) return 0.0;
  LabItem half;
  half.kind = LabKind::Medium;
  half.shape = MediumShape::Box;
  half.x0 = -0.5 * size_, half.z0 = -0.5 * size_, half.x1 = 0, half.z1 = 0.5 * size_, half.s = 0.5;
  LabField field = rasterizeLab({half}, n_, size_);
  StepOptions options;  // as benchmarkPass's, with the field
  options.lab = &field;
  float pixel[4];
  convolve(options);  // uploads the field
  readPixel(impl_->curState(), pixel);
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < iterations; ++i) convolve(options);
  readPixel(impl_->curState(), pixel);
  auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::milli>(t1 - t0).count() / iterations;
}

}  // namespace sumyeon
