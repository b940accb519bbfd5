// Makes web/figures/caustics.png and web/figures/underwater.png: the playground in headless
// Chromium (SwiftShader), a shell's crater ringing out, seen from above (the caustics on the
// floor) and from under the water. usage: node scripts/figure_caustics.mjs (needs build/web)
import { figures } from './figure_page.mjs';

const camera = (c) => window.playground.setCamera(c);
await figures('?backend=gpu&grid=256&resolution=1', () => {
  const p = window.playground;
  p.pause();
  p.view({ trajectory: false });
  p.dent({ x: 1, z: 1, depth: 0.3, radius: 0.9 });
  p.dent({ x: -3, z: 2.5, depth: 0.2, radius: 0.6 });
  p.step(40);
}, [['caustics', camera, { yaw: 200, pitch: 55, distance: 16 }], ['underwater', camera, { yaw: 200, pitch: -25, distance: 7 }]]);
