// The large-grid figures of issue 11 (part of `npm run bench`; also runs alone:
// `node tests/web/bench/large_grid.mjs [grid] [backends]`): the default page at ?grid=N
// (default 4096) in a 480 x 360 viewport on each backend, stepsPerFrame 1 (default; argument 4), the default scene with a shell fired
// every 3 s, for about 20 s of frames. Reports the worst and median interval between frames,
// the memory (the renderer and GPU processes' peak resident size from /proc, and the page's
// own memory() figures where the build has them), the cost of the context-loss snapshot per
// second, and the cross-section read (the old path: heights() of the whole field; the new:
// line() and lineAsync()). Not a test: figures only.
import { readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo } from '../page_helpers.mjs';

const MiB = 1024 * 1024;

// Peak and current resident size (kB) of Chromium's processes of one --type, summed.
function processMemory(type) {
  let hwm = 0, rss = 0;
  for (const pid of readdirSync('/proc')) {
    if (!/^\d+$/.test(pid)) continue;
    let cmd = '';
    try { cmd = readFileSync(`/proc/${pid}/cmdline`, 'utf8'); } catch { continue; }
    if (!cmd.includes('chromium') || !cmd.includes('--type=' + type)) continue;
    const status = readFileSync(`/proc/${pid}/status`, 'utf8');
    hwm += Number((/VmHWM:\s+(\d+)/.exec(status) || [0, 0])[1]);
    rss += Number((/VmRSS:\s+(\d+)/.exec(status) || [0, 0])[1]);
  }
  return { hwmMiB: hwm / 1024, rssMiB: rss / 1024 };
}

export async function largeGrid(grid = 4096, backends = ['gpu', 'cpu'], stepsPerFrame = 1) {
  const results = [];
  for (const backend of backends) {
    const browser = await launch();
    try {
      const page = await browser.newPage({ viewport: { width: 480, height: 360 } });
      const url = pathToFileURL(path.join(process.env.SUMYEON_WEB || path.join(repo, 'build/web'), 'index.html')).href + `?grid=${grid}&backend=${backend}&stepsPerFrame=${stepsPerFrame}`;
      await page.goto(url);
      await page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 400000 });
      const r = await page.evaluate(() => new Promise((resolve) => {
        const pg = window.playground, gaps = [];
        let last = 0, shot = 0, t0 = 0;
        const tick = (t) => {
          if (!t0) t0 = t;
          if (last) gaps.push(t - last);
          last = t;
          if (t - shot > 3000) { pg.fire(); shot = t; }
          if (t - t0 < 20000) requestAnimationFrame(tick);
          else {
            const sorted = gaps.slice().sort((a, b) => a - b);
            resolve({ frames: gaps.length, worstMs: sorted[sorted.length - 1], medianMs: sorted[Math.floor(sorted.length / 2)],
              p95Ms: sorted[Math.floor(sorted.length * 0.95)], backend: pg.stats().backend, renderer: pg.stats().renderer,
              steps: pg.stats().steps, memory: pg.memory ? pg.memory() : null,
              jsHeapMiB: performance.memory ? performance.memory.usedJSHeapSize / 1048576 : null,
              wasmMiB: pg._parts.module.HEAPU8.buffer.byteLength / 1048576 });
          }
        };
        setTimeout(() => requestAnimationFrame(tick), 1000);
      }));
      // The page's heap through the DevTools protocol: the JS heap, and the ArrayBuffer backing
      // stores (the WebAssembly memory among them) where this Chromium reports them.
      try {
        const cdp = await page.context().newCDPSession(page);
        r.cdpHeap = await cdp.send('Runtime.getHeapUsage');
      } catch (e) { r.cdpHeap = null; }
      r.renderer_ = processMemory('renderer');
      r.gpuProcess = processMemory('gpu-process');
      // The cross-section read: the old path (the whole field) and the new one (the line).
      Object.assign(r, await page.evaluate(async () => {
        const pg = window.playground, out = {};
        const time = (fn) => { const a = performance.now(); fn(); return performance.now() - a; };
        // Idle: paused, the GPU's queue drained (a one-texel read), so each figure is the read alone.
        pg.pause();
        for (let k = 0; k < 3; ++k) await new Promise((r) => requestAnimationFrame(r));
        if (pg.line) pg.line({ row: 0 }); else pg.heights();
        out.heightsMs = time(() => pg.heights());
        const spec = { x0: -10, z0: -10, x1: 10, z1: 10, samples: 241 };
        if (pg.line) {
          out.lineMs = time(() => pg.line(spec));
          const a = performance.now();
          let js = 0;
          const t = performance.now(); const p = pg.lineAsync(spec); js += performance.now() - t;
          await p;
          out.lineAsyncMs = performance.now() - a;
          out.lineAsyncFrames = pg.lineFrames;
          out.lineAsyncRequestMs = js;
        }
        // A snapshot taken now, synchronously (the old path, twice a second in the old loop).
        if (pg._core && pg._core.snapshotNow) out.snapshotNowMs = time(() => pg._core.snapshotNow());
        if (pg.memory) out.memoryAfter = pg.memory();
        out.jsHeapAfterMiB = performance.memory ? performance.memory.usedJSHeapSize / 1048576 : null;
        out.wasmAfterMiB = pg._parts.module.HEAPU8.buffer.byteLength / 1048576;
        return out;
      }));
      results.push(Object.assign({ grid }, r));
    } finally {
      await browser.close();
    }
  }
  return results;
}

export function formatLargeGrid(results) {
  return results.map((r) => {
    const m = r.memory || {};
    return `grid ${r.grid}, ${r.backend} (${r.renderer}): ${r.frames} frames in 20 s, median ${r.medianMs.toFixed(0)} ms, ` +
      `p95 ${r.p95Ms.toFixed(0)} ms, worst ${r.worstMs.toFixed(0)} ms; renderer process peak ${r.renderer_.hwmMiB.toFixed(0)} MiB ` +
      `(now ${r.renderer_.rssMiB.toFixed(0)}), GPU process peak ${r.gpuProcess.hwmMiB.toFixed(0)} MiB` +
      (r.memory ? `; WASM heap ${(m.wasmBytes / MiB).toFixed(0)} MiB (snapshot ${(m.snapshotBytes / MiB).toFixed(0)} MiB, every ` +
        `${m.snapshotSeconds.toFixed(1)} s), GPU targets ${(m.gpuBytes / MiB).toFixed(0)} MiB` +
        (m.snapshotMsPerSecond !== undefined ? `, snapshot ${m.snapshotMsPerSecond.toFixed(2)} ms/s (${m.snapshots} taken, ` +
          `worst frame ${m.snapshotWorstMs.toFixed(1)} ms)` : '') : '') + `; JS heap ${r.jsHeapMiB === null ? '?' : r.jsHeapMiB.toFixed(0)} MiB, WASM memory ${r.wasmMiB.toFixed(0)} MiB` +
      (r.cdpHeap ? `; CDP heap used ${(r.cdpHeap.usedSize / MiB).toFixed(0)} MiB` +
        (r.cdpHeap.backingStorageSize !== undefined ? `, backing stores ${(r.cdpHeap.backingStorageSize / MiB).toFixed(0)} MiB` : '') : '') +
      `; heights() ${r.heightsMs.toFixed(0)} ms` +
      (r.lineMs !== undefined ? `, line() ${r.lineMs.toFixed(2)} ms, lineAsync ${r.lineAsyncFrames} frames (request ${r.lineAsyncRequestMs.toFixed(2)} ms)` : '') +
      (r.snapshotNowMs !== undefined ? `, one synchronous snapshot ${r.snapshotNowMs.toFixed(0)} ms` : '') +
      `; after these reads: WASM memory ${r.wasmAfterMiB.toFixed(0)} MiB, JS heap ${r.jsHeapAfterMiB.toFixed(0)} MiB`;
  }).join('\n');
}

if (process.argv[1] && import.meta.url === pathToFileURL(process.argv[1]).href) {
  const grid = Number(process.argv[2] || 4096);
  const backends = process.argv[3] ? process.argv[3].split(',') : ['gpu', 'cpu'];
  const results = await largeGrid(grid, backends, Number(process.argv[4] || 1));
  process.stdout.write(formatLargeGrid(results) + '\n' + JSON.stringify(results) + '\n');
}
