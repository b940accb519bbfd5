// The standard views of the playground, as a student first sees them: the page on load; the
// column just after the default shot; the fish at the top of its leap; underwater; a phone;
// the page in Korean. Each is made the same way every time: the page at resolution 1 with
// the clock paused, the scene advanced by whole fixed steps, then one frame drawn, so a
// screenshot depends only on the code (and the renderer), not on how fast the machine is.
//
// `npm run shots` writes them to build/shots/<name>.png; tests/web/shots.test.mjs compares
// them with the references in tests/web/shots/ (tests/web/shots/README.md).
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openUrl, pageUrl, repo } from '../page_helpers.mjs';

const DESKTOP = { width: 1024, height: 640 };
const PHONE = { width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true };
const BASE = '?grid=128&resolution=1&backend=cpu';

// Steps the paused scene until `done(state)` holds (at most `limit` steps); state is
// {stats, fish} (fish: the fish body's centre height, or null).
async function stepUntil(page, done, limit) {
  for (let k = 0; k < limit; ++k) {
    const state = await page.evaluate(() => {
      const p = window.playground, fish = p.bodies().find((b) => b.kind === 'fish');
      return { stats: p.stats(), fish: fish ? fish.y : null };
    });
    if (done(state)) return true;
    await page.evaluate(() => window.playground.step(1));
  }
  throw new Error('shots: the scene never reached its moment in ' + limit + ' steps');
}

// The views: [name, viewport, query, prepare(page)]. prepare leaves the scene paused.
export const VIEWS = [
  ['load', DESKTOP, BASE, async () => {}],
  ['column', DESKTOP, BASE, async (page) => {
    await page.evaluate(() => window.playground.fire());
    // The shell lands; 10 steps (0.17 s) later the column stands over the crater.
    await stepUntil(page, ({ stats }) => stats.impacts > 0, 600);
    await page.evaluate(() => window.playground.step(10));
  }],
  ['fish', DESKTOP, BASE, async (page) => {
    await page.evaluate(() => window.playground.jumpFish());
    // The apex: the fish's height stops growing (the bodies' list gives its centre).
    let top = -Infinity;
    await stepUntil(page, ({ fish }) => {
      if (fish === null) return false;
      const past = fish < top;
      top = Math.max(top, fish);
      return past;
    }, 600);
  }],
  ['underwater', DESKTOP, BASE + '&underwater=on', async (page) => {
    await page.evaluate(() => { window.playground.fire(); window.playground.setCamera({ pitch: -25, distance: 6 }); });
    await stepUntil(page, ({ stats }) => stats.impacts > 0, 600);
    await page.evaluate(() => window.playground.step(30));
  }],
  ['phone', PHONE, BASE, async (page) => {
    await page.evaluate(() => window.playground.fire());
    await stepUntil(page, ({ stats }) => stats.impacts > 0, 600);
    await page.evaluate(() => window.playground.step(10));
  }],
  ['korean', DESKTOP, BASE + '&lang=ko', async (page) => {
    await page.evaluate(() => window.playground.fire());
    await stepUntil(page, ({ stats }) => stats.impacts > 0, 600);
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
      console.log(file);
    }
  } finally {
    await browser.close();
  }
}
