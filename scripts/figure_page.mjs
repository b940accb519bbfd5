// The figure scripts' shared start (figure_look.mjs, figure_caustics.mjs): the playground in
// headless Chromium (tests/web/page_helpers.mjs's launch and openPage) at 1100 x 640 with the
// readouts and the cross-section strip hidden; prepare() runs in the page, then each shot
// [name, apply, arg]: apply(arg) in the page, two frames drawn, the view saved as
// web/figures/<name>.png.
import path from 'node:path';
import { launch, openPage, repo } from '../tests/web/page_helpers.mjs';

export async function figures(query, prepare, shots) {
  const browser = await launch();
  try {
    const { page } = await openPage(browser, query, { viewport: { width: 1100, height: 640 } });
    await page.addStyleTag({ content: '#readouts, #section-strip { display: none !important; }' });
    await page.evaluate(prepare);
    for (const [name, apply, arg] of shots) {
      await page.evaluate(apply, arg);
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
      await page.locator('#view').screenshot({ path: path.join(repo, 'web/figures', name + '.png') });
    }
  } finally {
    await browser.close();
  }
}
