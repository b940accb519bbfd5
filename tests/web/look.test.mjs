// Issue 20, item 1 (the looks), read from the canvas's own pixels (savePNG: no readouts or
// strip over them): the height exaggeration option (its range and errors, view(), stats(),
// the URL), an exaggerated crater changes the picture more than the true one, a droplet of
// the spray is a round sprite (its square's corners untouched), and a floating body's shadow
// darkens the floor beside it, where the sun puts it.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers, keepFrame } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

const VIEWPORT = { viewport: { width: 480, height: 360 } };

const grab = keepFrame;  // page_helpers.mjs

// The mean absolute luminance difference of two kept frames over the middle half of the view
// in each direction (where the default camera puts the landing point).
function meanDiff(page, a, b) {
  return page.evaluate(([a, b]) => {
    const A = window.__shots[a], B = window.__shots[b];
    const lum = (d, i) => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
    let sum = 0, n = 0;
    for (let y = Math.floor(A.height / 4); y < Math.floor(3 * A.height / 4); y++) {
      for (let x = Math.floor(A.width / 4); x < Math.floor(3 * A.width / 4); x++) {
        const i = 4 * (y * A.width + x);
        sum += Math.abs(lum(A.data, i) - lum(B.data, i));
        n++;
      }
    }
    return sum / n;
  }, [a, b]);
}

test('exaggeration: 1 to 10, a RangeError naming it and its range otherwise, in view() and stats()', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&resolution=1', VIEWPORT);
  const r = await page.evaluate(() => {
    const p = window.playground, out = { start: p.stats().exaggeration, view: p.view().exaggeration, errors: [] };
    for (const v of [0, 11, NaN, 'x', -1, Infinity, '', null, true, [4]]) {
      try { p.view({ exaggeration: v }); out.errors.push(['accepted', String(v)]); } catch (e) { out.errors.push([e.name, e.message]); }
    }
    out.afterErrors = p.stats().exaggeration;
    out.set = p.view({ exaggeration: 4 });
    out.stats = p.stats().exaggeration;
    out.text = p.view({ exaggeration: '2.5' }).exaggeration;
    out.ends = [p.view({ exaggeration: 1 }).exaggeration, p.view({ exaggeration: 10 }).exaggeration];
    out.link = p.shareLink('https://example.org/index.html');
    return out;
  });
  assert.equal(r.start, 1, 'the default is 1');
  assert.equal(r.view, 1);
  for (const [name, message] of r.errors) {
    assert.equal(name, 'RangeError', message);
    assert.match(message, /^exaggeration: .* is out of range \[1, 10\]/);
  }
  assert.equal(r.afterErrors, 1, 'a refused value changes nothing');
  assert.equal(r.set.exaggeration, 4);
  assert.equal(r.set.trajectory, true, 'view() still gives the other options');
  assert.equal(r.stats, 4, 'stats().exaggeration');
  assert.equal(r.text, 2.5, 'a number as text is taken');
  assert.deepEqual(r.ends, [1, 10]);
  assert.match(r.link, /exaggeration=10/, 'a share link keeps it');
  assert.deepEqual(problems(console), []);
  await page.context().close();

  // From the URL (lenient, as the parameters): a good value is used, a bad one reported.
  const good = await openPage(browser, '?backend=cpu&grid=64&exaggeration=4', VIEWPORT);
  assert.equal(await good.page.evaluate(() => window.playground.stats().exaggeration), 4);
  await good.page.context().close();
  const bad = await openPage(browser, '?backend=cpu&grid=64&exaggeration=20', VIEWPORT);
  const b = await bad.page.evaluate(() => ({ x: window.playground.stats().exaggeration, messages: window.playground.messages }));
  assert.equal(b.x, 1);
  assert.ok(b.messages.some((m) => /exaggeration: '20' is out of range \[1, 10\]/.test(m)), JSON.stringify(b.messages));
  await bad.page.context().close();
});

test('exaggeration: after a shot the view around the landing point differs more from the calm one at x4 than at x1', async (t) => {
  // NOTE: without the caustics, which keep the true heights: the surface's own look is read.
  const { page, console } = await openPage(browser, '?backend=cpu&grid=128&resolution=1&caustics=off', VIEWPORT);
  await page.evaluate(() => { const p = window.playground; p.pause(); p.view({ trajectory: false }); });
  await grab(page, 'calm');
  const steps = await page.evaluate(() => {
    const p = window.playground;
    p.fire();
    let n = 0;
    while (p.stats().impacts === 0 && n < 1000) { p.step(1); n++; }
    p.step(25);
    return n;
  });
  assert.ok(steps < 1000, 'the shell lands');
  await grab(page, 'x1');
  await page.evaluate(() => window.playground.view({ exaggeration: 4 }));
  await grab(page, 'x4');
  const d1 = await meanDiff(page, 'x1', 'calm'), d4 = await meanDiff(page, 'x4', 'calm');
  t.diagnostic(`mean |dY| from the calm view: ${d1.toFixed(2)} at x1, ${d4.toFixed(2)} at x4`);
  assert.ok(d1 > 0.5, `the shot shows at x1 (mean |dY| ${d1.toFixed(2)})`);
  assert.ok(d4 > 1.5 * d1, `x4 changes the view more: mean |dY| ${d4.toFixed(2)} against ${d1.toFixed(2)} at x1`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('a droplet of the spray is round: the corners of its square sprite are left untouched', async (t) => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&resolution=1', VIEWPORT);
  await page.evaluate(() => { const p = window.playground; p.pause(); p.view({ trajectory: false }); });
  await grab(page, 'bare');
  // 3 m in front of the eye, 0.2 m in radius: its sprite takes the largest size (32 px).
  await page.evaluate(() => {
    const p = window.playground, c = p.camera();
    const f = c.target.map((t, i) => t - c.eye[i]), l = Math.hypot(...f);
    const at = c.eye.map((e, i) => e + 3 * f[i] / l);
    p._core.addDroplet(at[0], at[1], at[2], 0.2);
  });
  await grab(page, 'drop');
  const shape = await page.evaluate(() => {
    const A = window.__shots.bare, B = window.__shots.drop, w = A.width;
    const changed = (x, y) => { const i = 4 * (y * w + x); return Math.abs(A.data[i] - B.data[i]) + Math.abs(A.data[i + 1] - B.data[i + 1]) + Math.abs(A.data[i + 2] - B.data[i + 2]) > 12; };
    let x0 = w, y0 = A.height, x1 = -1, y1 = -1, count = 0;
    for (let y = 0; y < A.height; y++) for (let x = 0; x < w; x++) if (changed(x, y)) { count++; x0 = Math.min(x0, x); x1 = Math.max(x1, x); y0 = Math.min(y0, y); y1 = Math.max(y1, y); }
    // NOTE: a k x k block at a corner of a disc's square lies outside the disc while
    // k < (1 - 1 / sqrt 2) r, 0.15 of the side.
    const side = Math.min(x1 - x0 + 1, y1 - y0 + 1), k = Math.floor(0.12 * side);
    let corners = 0;
    for (const [cx, cy] of [[x0, y0], [x1 - k + 1, y0], [x0, y1 - k + 1], [x1 - k + 1, y1 - k + 1]]) {
      for (let y = cy; y < cy + k; y++) for (let x = cx; x < cx + k; x++) if (changed(x, y)) corners++;
    }
    return { width: x1 - x0 + 1, height: y1 - y0 + 1, count, corners, k, centre: changed((x0 + x1) >> 1, (y0 + y1) >> 1) };
  });
  t.diagnostic(`droplet: ${JSON.stringify(shape)}`);
  assert.ok(shape.width >= 20 && shape.width <= 34 && shape.height >= 20 && shape.height <= 34, `one droplet of about 32 px: ${JSON.stringify(shape)}`);
  assert.ok(shape.centre, 'its middle is drawn');
  assert.equal(shape.corners, 0, `its square's corners (${shape.k} px) are untouched: ${JSON.stringify(shape)}`);
  const fill = shape.count / (shape.width * shape.height);
  assert.ok(fill > 0.6 && fill < 0.9, `it fills about a disc's share of its square (pi/4): ${fill.toFixed(3)}`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('shadows: a floating buoy darkens the floor beside it, where the sun puts its shadow', async (t) => {
  // NOTE: the default viewport (1000 x 640): the view is large enough for the shadow's pixels.
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&resolution=1');
  // Looking down on the camera's target: the buoy floats there (in the view's middle) and
  // nothing else changes (paused: no wave); its shadow is the floor that darkens away from it.
  const eye = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.view({ trajectory: false });
    p.setCamera({ pitch: 85, distance: 6 });
    return p.camera();
  });
  await grab(page, 'empty');
  await page.evaluate((t) => window.playground.add({ kind: 'buoy', x: t[0], z: t[2] }), eye.target);
  assert.equal(await page.evaluate(() => window.playground.bodies().length), 1);
  await grab(page, 'buoy');
  const shade = await page.evaluate(() => {
    const A = window.__shots.empty, B = window.__shots.buoy, w = A.width, h = A.height;
    const lum = (d, i) => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
    // The buoy (0.3 m) and its mast in the middle: 0.5 m around it left out; at 6 m and 45
    // degrees of view (a view wider than 4:3 keeps its height's) 0.5 m is 0.5 / (2 * 6 *
    // tan 22.5) of the view's height.
    const skip = 0.5 / (2 * 6 * Math.tan(Math.PI / 8)) * h;
    let darker = 0, sum = 0, sx = 0, sy = 0;
    for (let y = 0; y < h; y++) {
      for (let x = 0; x < w; x++) {
        if (Math.hypot(x - w / 2, y - h / 2) < skip) continue;
        const i = 4 * (y * w + x), d = lum(B.data, i) - lum(A.data, i);
        if (d < -15) { darker++; sum += d; sx += x; sy += y; }
      }
    }
    return { darker, meanDrop: darker ? sum / darker : 0, at: darker ? [sx / darker - w / 2, sy / darker - h / 2] : null, skip };
  });
  t.diagnostic(`shadow: ${JSON.stringify(shade)}`);
  assert.ok(shade.darker > 800, `the floor darkens beside the buoy: ${JSON.stringify(shade)}`);
  assert.ok(shade.meanDrop < -25, `by a shadow's share: ${JSON.stringify(shade)}`);
  assert.ok(Math.hypot(...shade.at) > shade.skip, `away from the buoy itself: ${JSON.stringify(shade)}`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});
