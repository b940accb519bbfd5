// The default page beside its peers in one browser, at 1024 x 768 (issue 20, item 2): the
// playground as a student opens it (adaptive resolution, a shell fired every 2.5 s), an
// empty WebGL2 page that only clears its canvas (the renderer's own floor) and, when
// SUMYEON_WEBGL_WATER names a folder holding Evan Wallace's webgl-water (not part of this
// repository), that page served over http (it refuses its textures from file://). Each: the
// median interval between animation frames over the last two thirds of at least 10 s and 10
// frames (at most 120 s). `npm run bench -- peers` runs only this.
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo, serveFolder } from '../page_helpers.mjs';

const VIEWPORT = { width: 1024, height: 768 };
const webDir = process.env.SUMYEON_WEB || path.join(repo, 'build/web');

// The median frame interval of `url`; `fire`: the playground fires a shell every 2.5 s.
async function frames(browser, url, ready, fire) {
  const page = await browser.newPage({ viewport: VIEWPORT });
  await page.goto(url);
  await page.waitForFunction(ready, null, { timeout: 120000 });
  const f = await page.evaluate((shoot) => new Promise((resolve) => {
    const gaps = [];
    let last = 0, start = 0, shot = 0;
    const tick = (t) => {
      if (last) gaps.push(t - last); else start = t;
      last = t;
      if (shoot && t - shot > 2500) { window.playground.fire(); shot = t; }
      const enough = t - start >= 10000 && gaps.length >= 10;
      if (!enough && t - start < 120000) requestAnimationFrame(tick);
      else {
        const settled = gaps.slice(Math.floor(gaps.length / 3)).sort((a, b) => a - b);
        const out = { medianMs: settled[Math.floor(settled.length / 2)], frames: gaps.length };
        if (window.playground) {
          const s = window.playground.stats();
          Object.assign(out, { scale: s.resolution, meshCells: s.meshCells, backend: s.backend, grid: s.grid });
        }
        resolve(out);
      }
    };
    // The playground's controller settles in its first seconds; the others need no wait.
    setTimeout(() => requestAnimationFrame(tick), shoot ? 4000 : 500);
  }), fire);
  await page.close();
  return f;
}

export async function peerFrames() {
  const browser = await launch();
  const out = {};
  try {
    out.playground = await frames(browser, pathToFileURL(path.join(webDir, 'index.html')).href,
      () => window.playground && window.playground.stats().steps > 0, true);
    out.blank = await frames(browser, pathToFileURL(path.join(repo, 'tests/web/bench/blank.html')).href, () => window.blankReady, false);
    const peer = process.env.SUMYEON_WEBGL_WATER;
    if (peer) {
      const server = await serveFolder(path.resolve(peer));
      try {
        out.webglWater = await frames(browser, server.url + 'index.html', () => document.querySelector('canvas'), false);
      } finally {
        server.close();
      }
    }
  } finally {
    await browser.close();
  }
  return out;
}

export function formatPeers(f) {
  const row = (name, x) => `${name}: median frame ${x.medianMs.toFixed(1)} ms (${x.frames} frames` +
    (x.scale !== undefined ? `, scale ${x.scale.toFixed(2)}, water mesh ${x.meshCells}², ${x.backend}, grid ${x.grid}` : '') + ')';
  const lines = [row('default page (adaptive)', f.playground), row('empty WebGL2 page', f.blank)];
  lines.push(`default page / empty page: ${(f.playground.medianMs / f.blank.medianMs).toFixed(2)}`);
  if (f.webglWater) {
    lines.push(row('webgl-water', f.webglWater));
    lines.push(`default page / webgl-water: ${(f.playground.medianMs / f.webglWater.medianMs).toFixed(3)} (target: at most 0.25)`);
  } else {
    lines.push('webgl-water: not measured (set SUMYEON_WEBGL_WATER to its folder)');
  }
  return lines.join('\n');
}
