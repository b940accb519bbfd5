// Which water backend a front end runs, and why: `auto` takes the GPU path where float render
// targets work, except on a software rasteriser, else the CPU core; every choice comes with a
// reason in words for the page.
#pragma once

#include <string>

#include "core/params.h"

namespace sumyeon {

// What the GL context offers (probed by the platform glue).
struct GlCaps {
  bool webgl2 = true;             // a GL ES 3.0 / WebGL2 context exists at all
  bool floatTargets = false;      // EXT_color_buffer_float: RG32F / R32F render targets
  bool halfFloatTargets = false;  // EXT_color_buffer_half_float (or float): RG16F targets
  std::string renderer;           // the GPU's name, for the readouts
};

struct BackendChoice {
  Backend backend = Backend::Cpu;  // Gpu or Cpu, never Auto
  bool halfFloat = false;          // the GPU path on 16-bit float targets
  std::string reason;
};

// Whether GL_RENDERER (or WebGL's unmasked renderer) names a software rasteriser: SwiftShader
// (Chromium without GPU drivers, or with the GPU blocked), Mesa's llvmpipe and softpipe,
// Microsoft's Basic Render Driver. The page also draws without multisampling there.
bool isSoftwareRenderer(const std::string& renderer);

// gpuBuilt: this build contains the GPU path (src/gpu).
// NOTE: `auto` takes the CPU core on a software rasteriser: its fragment passes run on the same
// CPU cores as the page, 10-20x slower than the WASM core's step (about 70 Mcells/s against
// 1 Gcells/s on SwiftShader here), and every read-back waits for a whole frame of them.
// `gpu` still takes the GPU path there.
BackendChoice chooseBackend(Backend requested, const GlCaps& caps, bool gpuBuilt);

// The largest grid whose GPU water `snapshot=auto` mirrors on a software rasteriser: the
// largest whose snapshot interval is 0.5 s (snapshot_policy.cpp), where reads cost the most.
constexpr int kMirrorMaxGrid = 1024;

// Whether the GPU water's context-loss snapshot comes from a CPU copy of the water that follows
// every step (core/mirrored_water.h) rather than from read-backs: `mirror` always, `read`
// never, `auto` on a software rasteriser at grids up to kMirrorMaxGrid.
// NOTE: there every read-back waits for the frames in flight (the GPU process is never idle):
// with backend=gpu on SwiftShader the reads cost 58-113 ms a second at grids 128 and 256,
// 211-262 at 512 and 325-468 at 1024 (measured), the copy 2-7, 15-17 and 17. The copy costs
// the CPU step's cells a second (grid 256 at 60 steps a second is 3.9 Mcells/s, a few ms at
// the WASM core's 1 Gcells/s). On a hardware GPU the fenced read at a frame's start finds it
// idle; above 1024 the interval grows with the cells (4x at 2048) and the copy's steps do not.
bool mirrorSnapshot(SnapshotSource requested, const std::string& renderer, int grid);

}  // namespace sumyeon
