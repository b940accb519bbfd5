// Makes web/figures/look.png and web/figures/look-x4.png: the default view in headless
// Chromium (SwiftShader), grid 256, full resolution, the default shot 40 steps after it lands
// (the crater, its rings, the caustics under them), drawn at the true heights and at
// exaggeration 4. usage: node scripts/figure_look.mjs (needs build/web, or SUMYEON_WEB)
import { figures } from './figure_page.mjs';

const exaggerate = (x) => window.playground.view({ exaggeration: x });
await figures('?backend=cpu&grid=256&resolution=1', () => {
  const p = window.playground;
  p.pause();
  p.view({ trajectory: false });
  p.fire();
  for (let n = 0; p.stats().impacts === 0 && n < 2000; n++) p.step(1);
  p.step(40);
}, [['look', exaggerate, 1], ['look-x4', exaggerate, 4]]);
