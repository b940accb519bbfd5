// `npm run bench`: opens build/web/bench.html in headless Chromium (SwiftShader), waits for
// its figures and prints them; also writes build/test-artifacts/bench.json. Not a test.
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo, artifacts } from '../page_helpers.mjs';
import { largeGrid, formatLargeGrid } from './large_grid.mjs';
import { peerFrames, formatPeers } from './peers.mjs';

// The default page at 1024 x 768 with `query`, the default scene with a shell fired every
// 2.5 s: after 4 s of frames (the adaptive controller's settling; the same for a fixed run),
// the median interval between frames over the last two thirds of at least 8 s and 24 frames
// (a loaded machine draws few frames a second), at most 400 frames or 90 s.
// SUMYEON_WEB: another build's folder (a base commit's build/web), for a before/after.
const webDir = process.env.SUMYEON_WEB || path.join(repo, 'build/web');
async function pageFrames(browser, query) {
  const p = await browser.newPage({ viewport: { width: 1024, height: 768 } });
  await p.goto(pathToFileURL(path.join(webDir, 'index.html')).href + query);
  await p.waitForFunction(() => window.playground);
  const f = await p.evaluate(() => new Promise((resolve) => {
    const pg = window.playground, gaps = [];
    let last = 0, shot = 0, start = 0;
    const tick = (t) => {
      if (last) gaps.push(t - last);
      else start = t;
      last = t;
      if (t - shot > 2500) { pg.fire(); shot = t; }
      const enough = t - start >= 8000 && gaps.length >= 24;
      if (gaps.length < 400 && !enough && t - start < 90000) requestAnimationFrame(tick);
      else {
        const settled = gaps.slice(Math.floor(gaps.length / 3)).sort((a, b) => a - b);
        const s = pg.stats();
        resolve({ medianMs: settled[Math.floor(settled.length / 2)], frames: gaps.length, scale: s.resolution,
          meshCells: s.meshCells, adaptStep: s.adaptStep, backend: s.backend, drawMs: s.drawMs });
      }
    };
    setTimeout(() => requestAnimationFrame(tick), 4000);
  }));
  await p.close();
  return f;
}
const line = (name, f) => `${name}: median frame ${f.medianMs.toFixed(1)} ms (${f.frames} frames, scale ${f.scale.toFixed(2)}, ` +
  `water mesh ${f.meshCells}², ${f.backend}, draw ${Number(f.drawMs).toFixed(1)} ms)`;
// The default page (backend auto) at fixed resolution 1 and adaptive, and adaptive with the
// GPU path asked for (auto takes the cpu core on a software rasteriser such as SwiftShader).
const adaptiveRuns = [['fixed resolution 1', '?resolution=1'], ['adaptive resolution', '?resolution=0'],
  ['adaptive, backend=gpu', '?resolution=0&backend=gpu'],
  ['adaptive, backend=gpu, snapshot=read', '?resolution=0&backend=gpu&snapshot=read']];
async function adaptiveFrames(browser) {
  const frames = {};
  for (const [name, query] of adaptiveRuns) frames[name] = await pageFrames(browser, query);
  return frames;
}
const adaptiveText = (frames) => adaptiveRuns.map(([name]) => line(name, frames[name])).join('\n') + '\n';

// `npm run bench -- caustics`: only the caustics comparison (below); `npm run bench --
// adaptive`: only the default page's adaptive resolution against a fixed one.
const only = process.argv[2];
if (only === 'peers') {
  const peers = await peerFrames();
  process.stdout.write('beside its peers at 1024 x 768 (tests/web/bench/peers.mjs)\n' + formatPeers(peers) + '\n');
  writeFileSync(path.join(artifacts, 'bench-peers.json'), JSON.stringify(peers, null, 2) + '\n');
  process.exit(0);
}
if (only === 'medium') {  // the wave lab's medium against the uniform step (bench.html?only=medium)
  const browser = await launch();
  try {
    const page = await browser.newPage({ viewport: { width: 640, height: 480 } });
    await page.goto(pathToFileURL(path.join(webDir, 'bench.html')).href + '?only=medium');
    await page.waitForFunction(() => window.benchResult, null, { timeout: 300000 });
    process.stdout.write(await page.textContent('#out') + '\n');
    writeFileSync(path.join(artifacts, 'bench-medium.json'), JSON.stringify(await page.evaluate(() => window.benchResult), null, 2) + '\n');
  } finally {
    await browser.close();
  }
  process.exit(0);
}
if (only === 'adaptive') {
  const browser = await launch();
  try {
    const frames = await adaptiveFrames(browser);
    process.stdout.write('default page at 1024 x 768\n' + adaptiveText(frames));
    writeFileSync(path.join(artifacts, 'bench-adaptive.json'), JSON.stringify(frames, null, 2) + '\n');
  } finally {
    await browser.close();
  }
  process.exit(0);
}
const browser = await launch();
try {
  let result = {};
  if (only !== 'caustics') {
    const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
    page.on('console', (m) => { if (m.type() === 'error') process.stderr.write('console: ' + m.text() + '\n'); });
    await page.goto(pathToFileURL(path.join(repo, 'build/web/bench.html')).href);
    await page.waitForFunction(() => window.benchResult, null, { timeout: 300000 });
    result = await page.evaluate(() => window.benchResult);
    process.stdout.write(await page.textContent('#out') + '\n');
    writeFileSync(path.join(artifacts, 'bench.json'), JSON.stringify(result, null, 2) + '\n');
    if (result.error) process.exitCode = 1;
    // Adaptive resolution against a fixed full-size buffer.
    const frames = await adaptiveFrames(browser);
    process.stdout.write('\ndefault page at 1024 x 768 (' + result.renderer + ')\n' + adaptiveText(frames));
    result.adaptive = frames;
  }
  // Caustics on against off at the same quality: one page (1024 x 768, resolution 1, the
  // default scene with two dents ringing out) that switches caustics every 6 frames, so both
  // see the same scene and the same load of the machine; the 2 intervals after each switch
  // are left out, the median of the rest per setting.
  // NOTE: no shell every 2.5 s here: at 0.4 s a frame that is nearly the switching period, and
  // the shots' own work would fall on one setting more than the other.
  const c = await browser.newPage({ viewport: { width: 1024, height: 768 } });
  await c.goto(pathToFileURL(path.join(repo, 'build/web/index.html')).href + '?resolution=1');
  await c.waitForFunction(() => window.playground);
  const caustics = await c.evaluate(() => new Promise((resolve) => {
    const pg = window.playground, gaps = { on: [], off: [] };
    pg.set({ dp: 0.999 });
    pg.dent({ x: 1, z: 1, depth: 0.3, radius: 0.9 });
    pg.dent({ x: -3, z: 2.5, depth: 0.2, radius: 0.6 });
    let last = 0, start = 0, frame = 0, mode = 'on';
    const tick = (t) => {
      if (last && frame % 6 >= 2) gaps[mode].push(t - last);
      if (!last) start = t;
      last = t;
      if (++frame % 6 === 0) { mode = mode === 'on' ? 'off' : 'on'; pg.set({ caustics: mode }); }
      const enough = t - start >= 30000 && gaps.on.length >= 80 && gaps.off.length >= 80;
      if (!enough && t - start < 240000) requestAnimationFrame(tick);
      else {
        const median = (a) => a.slice().sort((x, y) => x - y)[Math.floor(a.length / 2)];
        resolve({ onMs: median(gaps.on), offMs: median(gaps.off), frames: { on: gaps.on.length, off: gaps.off.length },
          backend: pg.stats().backend, scale: pg.stats().resolution });
      }
    };
    setTimeout(() => requestAnimationFrame(tick), 1000);
  }));
  await c.close();
  caustics.ratio = caustics.onMs / caustics.offMs;
  process.stdout.write('\ncaustics at 1024 x 768, resolution 1 (' + (result.renderer || 'SwiftShader') + ', ' + caustics.backend + ')\n' +
    `caustics off: median frame ${caustics.offMs.toFixed(1)} ms (${caustics.frames.off} frames)\n` +
    `caustics on:  median frame ${caustics.onMs.toFixed(1)} ms (${caustics.frames.on} frames)\n` +
    `ratio on / off: ${caustics.ratio.toFixed(3)}\n`);
  result.caustics = caustics;
  writeFileSync(path.join(artifacts, only === 'caustics' ? 'bench-caustics.json' : 'bench.json'), JSON.stringify(result, null, 2) + '\n');
} finally {
  await browser.close();
}
// Issue 20: the default page beside an empty WebGL2 page and webgl-water (SUMYEON_WEBGL_WATER).
if (only !== 'caustics') {
  const peers = await peerFrames();
  process.stdout.write('\nbeside its peers at 1024 x 768 (tests/web/bench/peers.mjs)\n' + formatPeers(peers) + '\n');
  const all = JSON.parse(readFileSync(path.join(artifacts, 'bench.json'), 'utf8'));
  all.peers = peers;
  writeFileSync(path.join(artifacts, 'bench.json'), JSON.stringify(all, null, 2) + '\n');
}
// Issue 11: large grids (SUMYEON_BENCH_GRID, default 4096; 0 skips): memory, worst frame,
// the snapshot's cost per second, the cross-section's read (tests/web/bench/large_grid.mjs).
const bigGrid = Number(process.env.SUMYEON_BENCH_GRID ?? 4096);
if (bigGrid > 0) {
  const large = await largeGrid(bigGrid);
  process.stdout.write('\nlarge grid (tests/web/bench/large_grid.mjs)\n' + formatLargeGrid(large) + '\n');
  const all = JSON.parse(readFileSync(path.join(artifacts, 'bench.json'), 'utf8'));
  all.largeGrid = large;
  writeFileSync(path.join(artifacts, 'bench.json'), JSON.stringify(all, null, 2) + '\n');
}
