// The standard views of the playground, as a student first sees them: the page on load; the
// column just after the default shot; the fish at the top of its leap; underwater; a phone;
// the page in Korean. Each is made the same way every time: the page at resolution 1 with
// the clock paused, the scene advanced by whole fixed steps, then one frame drawn, so a
// screenshot depends only on the code (and the renderer), not on how fast the machine is.
//
// `npm run shots -- --figure` also writes the README's first picture, web/figures/first-view.png:
// the default view just after the default shot, beside webgl-water's first frame in the same
// browser when SUMYEON_WEBGL_WATER names a folder that holds it (it is not part of this
// repository; it is served over http, as it refuses its textures from file://).
// `npm run shots` writes them to build/shots/<name>.png; `npm run shots -- --update` also
// makes them the references in tests/web/shots/, which tests/web/shots.test.mjs compares with
// (after a change that is meant to change a view: look at every picture before committing).
import { copyFileSync, mkdirSync, writeFileSync } from 'node:fs';
import { PNG } from 'pngjs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, openUrl, pageUrl, repo, serveFolder } from '../page_helpers.mjs';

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
export async function openView(browser, [, screen, query, prepare]) {
  // A phone's screen: its size as the viewport, and a touch screen at its pixel ratio.
  const { width, height, ...device } = screen;
  const { page, context } = await openUrl(browser, pageUrl + query, { viewport: { width, height }, ...device });
  await page.waitForFunction(() => window.playground && window.playground.stats().steps > 0 && window.panel, null, { timeout: 60000 });
  await page.evaluate(() => { window.playground.pause(); window.playground.reset(); });
  await prepare(page);
  // Two frames after the last change, so the drawing and the readouts show the same state.
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  await page.waitForTimeout(250);  // the readouts' 200 ms tick
  return { page, context };
}

const shotsDir = path.join(repo, 'build/shots');

// webgl-water's view at `viewport` after its first few frames, as a PNG buffer.
async function peerShot(browser, folder, viewport) {
  const server = await serveFolder(folder);
  try {
    const context = await browser.newContext({ viewport });
    const page = await context.newPage();
    await page.goto(server.url + 'index.html');
    // Its first frames at under 1 fps on a software rasteriser: let it draw a few.
    await page.evaluate(() => new Promise((resolve) => {
      let n = 0;
      const tick = () => (++n >= 4 ? resolve() : requestAnimationFrame(tick));
      requestAnimationFrame(tick);
    }));
    const shot = await page.screenshot();
    await context.close();
    return shot;
  } finally {
    server.close();
  }
}

// Two PNG buffers of one height side by side, with a gap.
function besides(a, b) {
  const x = PNG.sync.read(a), y = PNG.sync.read(b), gap = 8;
  const out = new PNG({ width: x.width + gap + y.width, height: Math.max(x.height, y.height) });
  out.data.fill(255);
  PNG.bitblt(x, out, 0, 0, x.width, x.height, 0, 0);
  PNG.bitblt(y, out, 0, 0, y.width, y.height, x.width + gap, 0);
  return PNG.sync.write(out);
}

async function figure(browser) {
  const viewport = { width: 800, height: 600 };
  const { page, context } = await openView(browser, ['figure', viewport, '?resolution=1&backend=cpu', VIEWS[1][3]]);
  // The view alone, over the whole page, with the cross-section strip a student sees on it.
  await page.addStyleTag({ content: '#panel, #readouts, .actionbar { display: none !important; } '
    + '.layout { display: block !important; } .stage { position: fixed !important; inset: 0; width: 100vw; height: 100vh; }' });
  await page.evaluate(() => window.dispatchEvent(new Event('resize')));
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  const ours = await page.screenshot();
  await context.close();
  const peer = process.env.SUMYEON_WEBGL_WATER;
  const out = path.join(repo, 'web/figures/first-view.png');
  writeFileSync(out, peer ? besides(ours, await peerShot(browser, path.resolve(peer), viewport)) : ours);
  console.log(out + (peer ? ' (beside webgl-water)' : ''));
}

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
    if (process.argv.includes('--figure')) await figure(browser);
  } finally {
    await browser.close();
  }
}
