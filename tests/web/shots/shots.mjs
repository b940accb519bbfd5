// The standard views of the playground, as a student first sees them: the page on load; the
// column just after the default shot; the fish at the top of its leap; underwater; a phone;
// the page in Korean. Each is made the same way every time: the page at resolution 1 with
// the clock paused, the scene advanced by whole fixed steps, then one frame drawn, so a
// screenshot depends only on the code (and the renderer), not on how fast the machine is.
//
// `npm run shots` writes them to build/shots/<name>.png; `npm run shots -- --update` also
// makes them the references in tests/web/shots/, which tests/web/shots.test.mjs compares with
// (after a change that is meant to change a view: look at every picture before committing).
import { copyFileSync, mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openUrl, pageUrl, repo } from '../page_helpers.mjs';

const DESKTOP = { width: 960, height: 600 };
const PHONE = { width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true };
const BASE = '?grid=128&resolution=1&backend=cpu';

// Steps the paused scene, in the page, until its moment: 'impact' (the first shell or body
// meets the water) or 'apex' (the fish's centre stops rising); at most `limit` steps.
export async function stepUntil(page, moment, limit) {
  const ok = await page.evaluate(([when, most]) => {
    const p = window.playground;
    let top = -Infinity;
    const reached = () => {
      if (when === 'impact') return p.stats().impacts > 0;
      const fish = p.bodies().find((b) => b.kind === 'fish');
      if (!fish) return false;
      const past = fish.y < top;
      top = Math.max(top, fish.y);
      return past;
    };
    for (let k = 0; k < most; ++k) {
      if (reached()) return true;
      p.step(1);
    }
    return false;
  }, [moment, limit]);
  if (!ok) throw new Error('shots: the scene never reached its ' + moment + ' in ' + limit + ' steps');
}

// The views: [name, viewport, query, prepare(page)]. prepare leaves the scene paused.
export const VIEWS = [
  ['load', DESKTOP, BASE, async () => {}],
  ['column', DESKTOP, BASE, async (page) => {
    await page.evaluate(() => window.playground.fire());
    // The shell lands; 10 steps (0.17 s) later the column stands over the crater.
    await stepUntil(page, 'impact', 600);
    await page.evaluate(() => window.playground.step(10));
  }],
  ['fish', DESKTOP, BASE, async (page) => {
    await page.evaluate(() => window.playground.jumpFish());
    // The apex: the fish's height stops growing (the bodies' list gives its centre).
    await stepUntil(page, 'apex', 600);
  }],
  ['underwater', DESKTOP, BASE + '&underwater=on', async (page) => {
    await page.evaluate(() => { window.playground.fire(); window.playground.setCamera({ pitch: -25, distance: 6 }); });
    await stepUntil(page, 'impact', 600);
    await page.evaluate(() => window.playground.step(30));
  }],
  ['phone', PHONE, BASE, async (page) => {
    await page.evaluate(() => window.playground.fire());
    await stepUntil(page, 'impact', 600);
    await page.evaluate(() => window.playground.step(10));
  }],
  ['korean', DESKTOP, BASE + '&lang=ko', async (page) => {
    await page.evaluate(() => window.playground.fire());
    await stepUntil(page, 'impact', 600);
    await page.evaluate(() => window.playground.step(10));
  }],
];

// Opens one view, prepares it and draws it once; resolves the page (the caller screenshots
// and closes it).
export async function openView(browser, [, viewport, query, prepare]) {
  const { page, context } = await openUrl(browser, pageUrl + query, { viewport });
  await page.waitForFunction(() => window.playground && window.playground.stats().steps > 0 && window.panel, null, { timeout: 60000 });
  await page.evaluate(() => { window.playground.pause(); window.playground.reset(); });
  await prepare(page);
  // Two frames after the last change, so the drawing and the readouts show the same state.
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.waitForTimeout(250);  // the readouts' 200 ms tick
  return { page, context };
}

export const shotsDir = path.join(repo, 'build/shots');

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  mkdirSync(shotsDir, { recursive: true });
  const browser = await launch();
  try {
    for (const view of VIEWS) {
      const { page, context } = await openView(browser, view);
      const file = path.join(shotsDir, view[0] + '.png');
      await page.screenshot({ path: file });
      await context.close();
      if (process.argv.includes('--update')) copyFileSync(file, path.join(repo, 'tests/web/shots', view[0] + '.png'));
      console.log(file);
    }
  } finally {
    await browser.close();
  }
}
