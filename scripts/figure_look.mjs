// Makes web/figures/look.png and web/figures/look-x4.png: the default view in headless
// Chromium (SwiftShader), grid 256, full resolution, the default shot 40 steps after it lands
// (the crater, its rings, the caustics under them), drawn at the true heights and at
// exaggeration 4. usage: node scripts/figure_look.mjs (needs build/web, or SUMYEON_WEB)
import path from 'node:path';
import { launch, openPage, repo } from '../tests/web/page_helpers.mjs';

const browser = await launch();
try {
  const { page } = await openPage(browser, '?backend=cpu&grid=256&resolution=1', { viewport: { width: 1100, height: 640 } });
  await page.addStyleTag({ content: '#readouts, #section-strip { display: none !important; }' });
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.view({ trajectory: false });
    p.fire();
    for (let n = 0; p.stats().impacts === 0 && n < 2000; n++) p.step(1);
    p.step(40);
  });
  for (const [name, exaggeration] of [['look', 1], ['look-x4', 4]]) {
    await page.evaluate((x) => window.playground.view({ exaggeration: x }), exaggeration);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await page.locator('#view').screenshot({ path: path.join(repo, 'web/figures', name + '.png') });
  }
} finally {
  await browser.close();
}
