import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, repo } from '../page_helpers.mjs';
const browser = await launch();
for (const q of process.argv.slice(2)) {
  const p = await browser.newPage({ viewport: { width: 1024, height: 768 } });
  await p.goto(pathToFileURL(path.join(repo, 'build/web/index.html')).href + q);
  await p.waitForFunction(() => window.playground);
  const r = await p.evaluate(() => new Promise((resolve) => {
    const pg = window.playground; const gaps = []; let last = 0, start = 0, shot = 0;
    const tick = (t) => {
      if (!start) start = t;
      if (last && t - start > 5000) gaps.push(t - last);
      last = t;
      if (t - shot > 2500) { pg.fire(); shot = t; }
      if (t - start < 9000) requestAnimationFrame(tick);
      else {
        const s = pg.stats(); pg.syncTiming(true);
        setTimeout(() => { const s2 = pg.stats(); gaps.sort((a,b)=>a-b);
          resolve({ median: gaps[gaps.length>>1], n: gaps.length, step: s.adaptStep, res: s.resolution, mesh: s.meshCells,
            sim: s2.simMs, draw: s2.drawMs, frame: s2.frameMs, backend: s.backend }); }, 3000);
      }
    };
    requestAnimationFrame(tick);
  }));
  console.log(q, JSON.stringify(r));
  await p.close();
}
await browser.close();
