// Makes web/figures/caustics.png and web/figures/underwater.png: the playground in headless
// Chromium (SwiftShader), a shell's crater ringing out, seen from above (the caustics on the
// floor) and from under the water. usage: node scripts/figure_caustics.mjs (needs build/web)
import path from 'node:path';
import { launch, openPage, repo } from '../tests/web/page_helpers.mjs';

const browser = await launch();
try {
  const { page } = await openPage(browser, '?backend=gpu&grid=256&resolution=1', { viewport: { width: 1100, height: 640 } });
  await page.addStyleTag({ content: '#readouts, #section-strip { display: none !important; }' });
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.view({ trajectory: false });
    p.dent({ x: 1, z: 1, depth: 0.3, radius: 0.9 });
    p.dent({ x: -3, z: 2.5, depth: 0.2, radius: 0.6 });
    p.step(40);
  });
  const views = [['caustics', { yaw: 200, pitch: 55, distance: 16 }], ['underwater', { yaw: 200, pitch: -25, distance: 7 }]];
  for (const [name, camera] of views) {
    await page.evaluate((c) => window.playground.setCamera(c), camera);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.locator('#view').screenshot({ path: path.join(repo, 'web/figures', name + '.png') });
  }
} finally {
  await browser.close();
}
