// The browser benchmarks, for a person (open bench.html) and for `npm run bench` (which
// reads window.benchResult): the GPU convolution pass against a pass-through copy over the
// same targets at 256, 512 and 1024, and the frame time split into simulation and drawing
// at grid 256 and 512 on both backends. The renderer string goes with the figures.
(function () {
  'use strict';
  const out = document.getElementById('out');
  const stage = document.querySelector('.stage');
  const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));
  const lines = [];
  const print = (text) => { lines.push(text); out.textContent = lines.join('\n'); };

  // A fresh canvas for each run: a canvas keeps its first WebGL context for good.
  function freshCanvas() {
    stage.querySelectorAll('canvas').forEach((c) => c.remove());
    const canvas = document.createElement('canvas');
    canvas.setAttribute('aria-label', 'Benchmark view');
    stage.appendChild(canvas);
    return canvas;
  }

  async function gpuStep(results) {
    const p = await Sumyeon.create(freshCanvas(), { backend: 'gpu', grid: 256, paused: true });
    results.renderer = p.stats().renderer;
    print('renderer: ' + results.renderer);
    print('GPU step vs pass-through copy (ms per pass)');
    for (const grid of [256, 512, 1024]) {
      p.set({ grid });
      const r = p.benchmark(grid >= 1024 ? 20 : 50);
      const row = { grid, convolveMs: r.convolveMs, copyMs: r.copyMs, ratio: r.ratio,
        mcellsPerS: (grid * grid) / (r.convolveMs * 1000) };
      results.gpuStep.push(row);
      print(`  ${grid}: convolve ${r.convolveMs.toFixed(3)}  copy ${r.copyMs.toFixed(3)}  ratio ${r.ratio.toFixed(2)}  (${row.mcellsPerS.toFixed(0)} Mcells/s)`);
    }
    p.destroy();
  }

  async function frameBudget(results, backend, grid) {
    const p = await Sumyeon.create(freshCanvas(), { backend, grid });
    p.syncTiming(true);  // waits for the GPU after each half, so the split is true
    p.fire();
    p.jumpFish();
    await sleep(1500);
    const samples = [];
    for (let i = 0; i < 12; ++i) { await sleep(250); samples.push(p.stats()); }
    const mean = (list, key) => list.reduce((sum, s) => sum + s[key], 0) / list.length;
    // The cost of one wait with nothing to wait for: the paused frame's "simulation".
    p.pause();
    await sleep(600);
    const idle = [];
    for (let i = 0; i < 6; ++i) { await sleep(150); idle.push(p.stats()); }
    const waitMs = mean(idle, 'simMs');
    const row = { backend: p.stats().backend, grid, simMs: mean(samples, 'simMs') - waitMs,
      drawMs: mean(samples, 'drawMs') - waitMs, frameMs: mean(samples, 'frameMs') - 2 * waitMs,
      stepMs: mean(samples, 'stepMs'),
      fps: mean(samples, 'fps'), waitMs };
    results.frame.push(row);
    print(`  ${row.backend} ${grid}: sim ${row.simMs.toFixed(2)}  draw ${row.drawMs.toFixed(2)}  frame ${row.frameMs.toFixed(2)} ms` +
      `  (${row.fps.toFixed(1)} fps; each GPU wait ${waitMs.toFixed(1)} ms, taken out)`);
    p.destroy();
  }

  // The wave lab's varying speed (issue 22, item 2), as water-bench's "medium" row: the step
  // with a medium of s = 0.5 over half the square against the uniform step (no lab). The gpu
  // backend's pass: p.benchmark()'s mediumMs against its convolveMs (the passes alone, no
  // snapshot); the WASM step: p.step() on the cpu backend, ms a step over 300 steps; each the
  // fastest of 7 alternating runs (the least disturbed by the machine's other load).
  async function mediumCost(results) {
    print('Wave lab medium (s = 0.5 over half the square) against the uniform step (ms per step)');
    const fastest = (a) => Math.min(...a);
    for (const backend of ['gpu', 'cpu']) {
      for (const grid of [256, 512]) {
        const p = await Sumyeon.create(freshCanvas(), { backend, grid, paused: true });
        const size = p.get().size, uniform = [], medium = [];
        const time = () => {
          p.step(2);
          const t0 = performance.now();
          p.step(300);
          return (performance.now() - t0) / 300;
        };
        for (let k = 0; k < 7; ++k) {
          if (backend === 'gpu') {
            const r = p.benchmark(grid >= 512 ? 20 : 40);
            uniform.push(r.convolveMs);
            medium.push(r.mediumMs);
          } else {
            p.clearLab();
            uniform.push(time());
            p.medium({ shape: 'box', x0: -size / 2, z0: -size / 2, x1: 0, z1: size / 2, s: 0.5 });
            medium.push(time());
          }
          await sleep(0);
        }
        const row = { backend: p.stats().backend, grid, uniformMs: fastest(uniform), mediumMs: fastest(medium) };
        row.ratio = row.mediumMs / row.uniformMs;
        results.medium.push(row);
        print(`  ${row.backend} ${grid}: uniform ${row.uniformMs.toFixed(3)}  medium ${row.mediumMs.toFixed(3)}  medium/uniform ${row.ratio.toFixed(2)} (target at most 1.5)`);
        p.destroy();
      }
    }
  }

  async function main() {
    const results = { renderer: '', userAgent: navigator.userAgent, gpuStep: [], frame: [], medium: [],
      canvas: { width: stage.clientWidth, height: stage.clientHeight, dpr: devicePixelRatio } };
    try {
      // bench.html?only=medium: the medium's cost alone (npm run bench -- medium).
      const onlyMedium = new URLSearchParams(location.search).get('only') === 'medium';
      if (!onlyMedium) await gpuStep(results);
      await mediumCost(results);
      if (onlyMedium) { window.benchResult = results; return; }
      print('Frame time, simulation and drawing (ms per frame, GPU waited for)');
      for (const grid of [256, 512]) for (const backend of ['gpu', 'cpu']) await frameBudget(results, backend, grid);
    } catch (error) {
      results.error = String(error.message || error);
      print('error: ' + results.error);
    }
    window.benchResult = results;
  }

  main();
})();
