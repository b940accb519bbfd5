// Issue 2 item 8: the first page opens from file://, has WebGL2 (or says it has not), logs no
// console error, and a click on the water changes the field.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { launch, openPage, problems, fieldStats, pageUrl, webDir } from './page_helpers.mjs';

test('page opens from file://, a click on the water disturbs the field, no console errors', async () => {
  const browser = await launch();
  try {
    const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
    const state = await page.evaluate(() => ({
      error: window.playgroundError || null,
      webgl2: !!document.createElement('canvas').getContext('webgl2'),
      fallback: !!document.querySelector('.sumyeon-message'),
      stats: window.playground && window.playground.stats(),
    }));
    assert.equal(state.error, null);
    assert.ok(state.webgl2 || state.fallback, 'WebGL2, or the page says it has none');
    assert.equal(state.stats.backend, 'cpu');
    assert.equal(state.stats.grid, 64);
    const before = await fieldStats(page);
    assert.equal(before.n, 64 * 64);
    assert.equal(before.rms, 0, 'the water starts at rest');

    const box = await page.locator('#view').boundingBox();
    await page.mouse.click(box.x + box.width / 2, box.y + box.height / 2);
    await page.waitForFunction(() => window.playground.stats().steps > 150, null, { timeout: 30000 });
    const after = await fieldStats(page);
    assert.equal(after.bad, 0, 'no NaN or Inf in the field');
    assert.ok(after.rms > 1e-4, `the click's sphere disturbed the water (rms ${after.rms} m)`);
    assert.ok(after.min < -1e-3, `a dent at least 1 mm deep (min ${after.min} m)`);
    assert.deepEqual(problems(console), []);
  } finally {
    await browser.close();
  }
});

test('the same page from a static HTTP server: no console errors; a drag turns, not drops', async () => {
  const root = webDir;
  const types = { '.html': 'text/html', '.js': 'text/javascript', '.css': 'text/css' };
  const server = createServer(async (req, res) => {
    try {
      const file = path.join(root, path.normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)));
      const body = await readFile(file.endsWith(path.sep) ? path.join(file, 'index.html') : file);
      res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream' });
      res.end(body);
    } catch {
      res.writeHead(404);
      res.end();
    }
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const browser = await launch();
  try {
    const context = await browser.newContext({ viewport: { width: 900, height: 600 }, deviceScaleFactor: 2 });
    const page = await context.newPage();
    const console = [];
    page.on('console', (m) => console.push({ type: m.type(), text: m.text() }));
    page.on('pageerror', (e) => console.push({ type: 'error', text: e.message }));
    await page.goto(`http://127.0.0.1:${server.address().port}/index.html?backend=cpu&grid=64&sponge=8&resolution=1`);
    await page.waitForFunction(() => window.playground && window.playground.stats().steps > 5);
    // The drawing buffer follows the element's size times devicePixelRatio (resolution 1).
    const measure = () => page.evaluate(() => {
      const c = window.playground.canvas;
      return { w: c.width, h: c.height, cw: c.clientWidth, ch: c.clientHeight, dpr: devicePixelRatio,
        scale: window.playground.stats().resolution };
    });
    const size = await measure();
    assert.equal(size.dpr, 2);
    assert.equal(size.scale, 1);
    assert.ok(Math.abs(size.w - size.cw * 2) <= 1 && Math.abs(size.h - size.ch * 2) <= 1, JSON.stringify(size));
    // A fixed resolution of 0.5: half of that in each direction.
    await page.evaluate(() => window.playground.set({ resolution: 0.5 }));
    await page.waitForFunction(() => window.playground.canvas.width < window.playground.canvas.clientWidth * 1.5);
    const half = await measure();
    assert.ok(Math.abs(half.w - half.cw) <= 1 && Math.abs(half.h - half.ch) <= 1, JSON.stringify(half));
    await page.evaluate(() => window.playground.set({ resolution: 1 }));
    const box = await page.locator('#view').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 150, box.y + box.height / 2 + 20, { steps: 8 });
    await page.mouse.up();
    assert.equal(await page.evaluate(() => window.playground.stats().bodies), 0, 'a drag drops nothing');
    assert.deepEqual(problems(console), []);
  } finally {
    await browser.close();
    server.close();
  }
});

test('touch works: a tap on the water drops a sphere', async () => {
  const browser = await launch();
  try {
    const context = await browser.newContext({ viewport: { width: 800, height: 600 }, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    const console = [];
    page.on('console', (m) => console.push({ type: m.type(), text: m.text() }));
    await page.goto(pageUrl + '?backend=cpu&grid=64&sponge=8');
    await page.waitForFunction(() => window.playground && window.playground.stats().steps > 2);
    await page.evaluate(() => window.playground.pause());
    const box = await page.locator('#view').boundingBox();
    await page.touchscreen.tap(box.x + box.width / 2, box.y + box.height / 2);
    assert.equal(await page.evaluate(() => window.playground.stats().bodies), 1, 'the tap dropped a sphere');
    assert.deepEqual(problems(console), []);
  } finally {
    await browser.close();
  }
});

test('adaptive resolution (the default): a slow renderer gets a smaller drawing buffer, never under the floor (0.4)', async () => {
  const browser = await launch();
  try {
    // SwiftShader at devicePixelRatio 2 and 1200 x 800: far slower than 40 fps at full size.
    const context = await browser.newContext({ viewport: { width: 1200, height: 800 }, deviceScaleFactor: 2 });
    const page = await context.newPage();
    await page.goto(pageUrl + '?grid=128');
    await page.waitForFunction(() => window.playground);
    await page.waitForFunction(() => window.playground.stats().resolution < 0.99, null, { timeout: 20000 });
    await new Promise((r) => setTimeout(r, 3000));
    const r = await page.evaluate(() => {
      const c = window.playground.canvas, s = window.playground.stats();
      return { scale: s.resolution, w: c.width, cw: c.clientWidth, dpr: devicePixelRatio };
    });
    assert.ok(r.scale >= 0.4 && r.scale < 1, JSON.stringify(r));
    assert.ok(Math.abs(r.w - Math.round(r.cw * r.dpr * r.scale)) <= 1, JSON.stringify(r));
    assert.match(await page.textContent('#readouts'), /resolution \d+%/);
  } finally {
    await browser.close();
  }
});
