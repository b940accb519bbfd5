// The GPU water's insides, shared by its files: gpu_water.cpp (the passes), gpu_readback.cpp
// (the reads back to the CPU: the whole state, the heights, the line read's corners and the
// chunked snapshot, with their fences) and gpu_intensity.cpp (the intensity's sums); the
// async read's pieces also with gpu_probes.cpp (the probes' ring). Not for use outside src/gpu.
#pragma once

#include <cstdint>
#include <vector>

#include "gpu/gl.h"
#include "gpu/gl_program.h"
#include "gpu/glsl_shared.h"
#include "gpu/gpu_gather.h"
#include "gpu/gpu_probes.h"
#include "gpu/gpu_targets.h"
#include "gpu/gpu_water.h"

namespace sumyeon {

// The async read's pieces (gpu_readback.cpp), shared with the probes' ring (gpu_probes.cpp):
// a pixel-pack buffer's bytes into `out`; rows [row, row + rows) of `t` into `buffer` (RGBA
// floats) without waiting; whether `fence` has passed (never waits).
void readPackBuffer(GLuint buffer, size_t bytes, void* out);
void readRowsAsync(const RenderTarget& t, int row, int rows, GLuint buffer);
bool fencePassed(GLsync fence);

constexpr int kProgramCount = 12;  // GpuWater::Impl::programs, named in gpu_water.cpp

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
  bool ready(int patience, bool now = false);  // gpu_readback.cpp
};

struct GpuWater::Impl {
  RenderTarget state[2], fix[2];
  RenderTarget aux, rows, total;  // the imprint's working texels, the rim's row and total sums
  RenderTarget gather;            // the line read's corners (RGBA), sized to the last request
  GLuint cellsTexture = 0;        // RG32I: the cells the gather pass reads
  // RG32F: the wave lab's field (r = s^2, g = wall), n x n; uploaded when its version changes.
  GLuint labTexture = 0;
  uint64_t labVersion = 0;  // the LabField::version it holds (0: none, or one to upload anew)
  int labN = 0;
  int labUploads = 0;       // uploads so far (GpuWater::labUploads)
  GLuint lineBuffer = 0, snapBuffer = 0;  // pixel-pack buffers of the async reads
  IdleRead lineRead, snapRead;  // the line's texels, the snapshot's band in flight
  size_t lineCount = 0;
  size_t lineTexels = 0;  // the pack buffer's texels: the rows the request read
  int snapRow = -1, snapRows = 0, snapNext = 0;  // band in flight (snapRow, snapRows), next to ask
  unsigned imprints = 0, packedAt = 0;           // aux generation: an imprint overwrites the pack
  int cur = 0, fixCur = 0;
  GlProgram programs[kProgramCount];
  GlProgram &convolve = programs[0], &capture = programs[1], &imprint = programs[2],
            &copy = programs[3], &imprintPrev = programs[4], &imprintRows = programs[5],
            &imprintTotal = programs[6], &imprintRim = programs[7], &gatherProgram = programs[8],
            &snapshotPack = programs[9], &convolveLab = programs[10], &displace = programs[11];
  GLuint vertexArray = 0;
  GpuGather floatSamples;  // the floaters' water samples (gpu_gather.h)
  GpuProbeRing probeRing;  // the probes' corners, every step (gpu_probes.h)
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
    lineTexels = 0;
    snapRow = -1;
    snapNext = 0;
  }
  // The lab's texture gone (deleteObject: deleted; else a lost context took it): the next
  // step with a lab uploads its field anew.
  void dropLab(bool deleteObject) {
    if (deleteObject && labTexture) glDeleteTextures(1, &labTexture);
    labTexture = 0;
    labVersion = 0;
    labN = 0;
  }
  // The intensity's sums of h^2 (gpu_intensity.cpp), made at the first add: ping-ponged.
  RenderTarget squares[2];
  int squaresCur = 0, squareSteps = 0;
  GlProgram squaresProgram;
  void dropSquares(bool deleteObjects);  // deleteObjects false: a lost context took them
  RenderTarget& curState() { return state[cur]; }
  RenderTarget& nextState() { return state[1 - cur]; }
};

}  // namespace sumyeon
