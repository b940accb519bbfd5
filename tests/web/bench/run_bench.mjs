// `npm run bench`: opens build/web/bench.html in headless Chromium (SwiftShader), waits for
// its figures and prints them; also writes build/test-artifacts/bench.json. Not a test.
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo, artifacts } from '../page_helpers.mjs';
import { largeGrid, formatLargeGrid } from './large_grid.mjs';

const browser = await launch();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  page.on('console', (m) => { if (m.type() === 'error') process.stderr.write('console: ' + m.text() + '\n'); });
  await page.goto(pathToFileURL(path.join(repo, 'build/web/bench.html')).href);
  await page.waitForFunction(() => window.benchResult, null, { timeout: 300000 });
  const result = await page.evaluate(() => window.benchResult);
  process.stdout.write(await page.textContent('#out') + '\n');
  writeFileSync(path.join(artifacts, 'bench.json'), JSON.stringify(result, null, 2) + '\n');
  if (result.error) process.exitCode = 1;
  // Adaptive resolution against a fixed full-size buffer: the default page at 1024 x 768,
  // the default scene with a shell in flight, the median interval between frames over 6 s.
  const frames = {};
  for (const resolution of [1, 0]) {
    const p = await browser.newPage({ viewport: { width: 1024, height: 768 } });
    await p.goto(pathToFileURL(path.join(repo, 'build/web/index.html')).href + '?resolution=' + resolution);
    await p.waitForFunction(() => window.playground);
    frames[resolution] = await p.evaluate(() => new Promise((resolve) => {
      const pg = window.playground, gaps = [];
      let last = 0, shot = 0;
      const tick = (t) => {
        if (last) gaps.push(t - last);
        last = t;
        if (t - shot > 2500) { pg.fire(); shot = t; }
        if (gaps.length < 400 && t < 9000 + gaps.length) requestAnimationFrame(tick);
        else {
          const settled = gaps.slice(Math.floor(gaps.length / 3)).sort((a, b) => a - b);
          resolve({ medianMs: settled[Math.floor(settled.length / 2)], frames: gaps.length, scale: pg.stats().resolution,
            backend: pg.stats().backend });
        }
      };
      setTimeout(() => requestAnimationFrame(tick), 500);
    }));
    await p.close();
  }
  const line = (name, f) => `${name}: median frame ${f.medianMs.toFixed(1)} ms (${f.frames} frames, scale ${f.scale.toFixed(2)}, ${f.backend})`;
  process.stdout.write('\ndefault page at 1024 x 768 (' + result.renderer + ')\n' + line('fixed resolution 1', frames[1]) + '\n' +
    line('adaptive resolution', frames[0]) + '\n');
  result.adaptive = { fixed: frames[1], adaptive: frames[0] };
  writeFileSync(path.join(artifacts, 'bench.json'), JSON.stringify(result, null, 2) + '\n');
} finally {
  await browser.close();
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
