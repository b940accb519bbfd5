// `npm run bench`: opens build/web/bench.html in headless Chromium (SwiftShader), waits for
// its figures and prints them; also writes build/test-artifacts/bench.json. Not a test.
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo, artifacts } from '../page_helpers.mjs';

// The default page at 1024 x 768 with `query`, the default scene with a shell fired every
// 2.5 s: the median interval between frames over the last two thirds of about 6 s.
async function pageFrames(browser, query) {
  const p = await browser.newPage({ viewport: { width: 1024, height: 768 } });
  await p.goto(pathToFileURL(path.join(repo, 'build/web/index.html')).href + query);
  await p.waitForFunction(() => window.playground);
  const f = await p.evaluate(() => new Promise((resolve) => {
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
          backend: pg.stats().backend, drawMs: pg.stats().drawMs });
      }
    };
    setTimeout(() => requestAnimationFrame(tick), 500);
  }));
  await p.close();
  return f;
}
const line = (name, f) => `${name}: median frame ${f.medianMs.toFixed(1)} ms (${f.frames} frames, scale ${f.scale.toFixed(2)}, ${f.backend}, draw ${Number(f.drawMs).toFixed(1)} ms)`;

// `npm run bench -- caustics`: only the caustics comparison (below).
const only = process.argv[2];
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
    const frames = {};
    for (const resolution of [1, 0]) frames[resolution] = await pageFrames(browser, '?resolution=' + resolution);
    process.stdout.write('\ndefault page at 1024 x 768 (' + result.renderer + ')\n' + line('fixed resolution 1', frames[1]) + '\n' +
      line('adaptive resolution', frames[0]) + '\n');
    result.adaptive = { fixed: frames[1], adaptive: frames[0] };
  }
  // Caustics on against off at the same quality: the fixed full-size buffer, same scene;
  // each pair twice, interleaved, so a drift of the machine shows.
  const runs = { on: [], off: [] };
  for (let k = 0; k < 2; ++k)
    for (const c of ['off', 'on']) runs[c].push(await pageFrames(browser, '?resolution=1&caustics=' + c));
  const median = (list) => list.map((f) => f.medianMs).sort((a, b) => a - b)[Math.floor(list.length / 2)];
  const ratio = median(runs.on) / median(runs.off);
  process.stdout.write('\ncaustics at 1024 x 768, resolution 1 (' + (result.renderer || 'SwiftShader') + ')\n' +
    runs.off.map((f) => line('caustics off', f)).join('\n') + '\n' + runs.on.map((f) => line('caustics on ', f)).join('\n') +
    '\nratio on / off (medians of the runs): ' + ratio.toFixed(3) + '\n');
  result.caustics = { off: runs.off, on: runs.on, ratio };
  writeFileSync(path.join(artifacts, only === 'caustics' ? 'bench-caustics.json' : 'bench.json'), JSON.stringify(result, null, 2) + '\n');
} finally {
  await browser.close();
}
