// Issue 20, item 10: screenshots as tests. The standard views (tests/web/shots/shots.mjs:
// load, the column after the default shot, the fish at its apex, underwater, a phone, the
// page in Korean) against the references committed in tests/web/shots/, within a tolerance
// (pixelmatch), so a change that blanks or breaks a view fails; and, at every step of the
// adaptive frame budget, the water around the default shot's landing differs visibly from
// the water before it (the budget never coarsens the crater away).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { launch, openPage, artifacts, repo, closeLeftovers } from './page_helpers.mjs';
import { VIEWS, openView, stepUntil } from './shots/shots.mjs';

let browser;
before(async () => { browser = await launch(); });
after(async () => { await browser.close(); });
afterEach(closeLeftovers);

// NOTE: the same renderer (SwiftShader) draws the same pixels; the tolerance takes in what a
// font's hinting or a driver's rounding may move, far less than a view that changed.
const PIXEL_THRESHOLD = 0.12;   // pixelmatch's per-pixel colour distance
const MAX_CHANGED = 0.015;      // share of the image's pixels that may differ

// {changed, share}: the pixels that differ between two PNG buffers of one size; the diff
// image goes to `diffPath` when given. `box` ({x0, y0, x1, y1} in pixels): count only there.
function compare(a, b, diffPath, box) {
  const x = PNG.sync.read(a), y = PNG.sync.read(b);
  assert.deepEqual([x.width, x.height], [y.width, y.height], 'the same size');
  const diff = new PNG({ width: x.width, height: x.height });
  const all = pixelmatch(x.data, y.data, diff.data, x.width, x.height, { threshold: PIXEL_THRESHOLD, diffMask: !!box });
  if (diffPath) writeFileSync(diffPath, PNG.sync.write(diff));
  if (!box) return { changed: all, share: all / (x.width * x.height) };
  let changed = 0, area = 0;
  for (let j = Math.max(0, box.y0); j < Math.min(x.height, box.y1); ++j) {
    for (let i = Math.max(0, box.x0); i < Math.min(x.width, box.x1); ++i) {
      area++;
      if (diff.data[4 * (j * x.width + i) + 3] > 0) changed++;
    }
  }
  return { changed, share: area ? changed / area : 0 };
}

// Where a world point appears in a view of w x h pixels, from the camera's eye and target:
// a perspective of 45 degrees vertically, widened for a view taller than 4:3 (render/camera.h).
function project(camera, point, w, h) {
  const sub = (a, b) => a.map((v, i) => v - b[i]), dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
  const norm = (a) => { const l = Math.hypot(...a); return a.map((v) => v / l); };
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const forward = norm(sub(camera.target, camera.eye)), right = norm(cross(forward, [0, 1, 0])), up = cross(right, forward);
  const d = sub(point, camera.eye), depth = dot(d, forward), aspect = w / h;
  const tanHalf = Math.tan(22.5 * Math.PI / 180) * Math.max(1, 1.33 / aspect);
  return { x: (0.5 + 0.5 * dot(d, right) / (depth * tanHalf * aspect)) * w, y: (0.5 - 0.5 * dot(d, up) / (depth * tanHalf)) * h };
}

for (const view of VIEWS) {
  test(`the ${view[0]} view matches its reference`, async () => {
    const reference = path.join(repo, 'tests/web/shots', view[0] + '.png');
    assert.ok(existsSync(reference), `${reference} exists (npm run shots -- --update writes it)`);
    const { page } = await openView(browser, view);
    const shot = await page.screenshot();
    writeFileSync(path.join(artifacts, 'shot-' + view[0] + '.png'), shot);
    const { changed, share } = compare(readFileSync(reference), shot, path.join(artifacts, 'shot-' + view[0] + '-diff.png'));
    assert.ok(share <= MAX_CHANGED, `${view[0]}: ${changed} pixels (${(share * 100).toFixed(2)}%) differ from the reference; ` +
      `see build/test-artifacts/shot-${view[0]}.png and -diff.png`);
  });
}

test('compare(): a view that changed fails it, the same view passes', async () => {
  const { page } = await openView(browser, VIEWS[0]);
  const a = await page.screenshot();
  assert.equal(compare(a, a).changed, 0);
  await page.evaluate(() => { document.getElementById('view').style.visibility = 'hidden'; });
  const blank = await page.screenshot();
  assert.ok(compare(a, blank).share > MAX_CHANGED, 'a blanked view is caught');
});

test('at every adaptive step the default shot visibly changes the water where it lands', async () => {
  const { page } = await openPage(browser, '?backend=cpu', { viewport: { width: 720, height: 450 } });
  await page.waitForFunction(() => window.panel && window.playground.stats().steps > 0);
  // Only the water and the bodies may change between the two pictures: no strip, readouts or
  // trajectory.
  await page.evaluate(() => {
    for (const sel of ['#section-strip', '#readouts', '#messages']) document.querySelector(sel).style.visibility = 'hidden';
    window.playground.view({ trajectory: false });
  });
  const steps = await page.evaluate(() => window.playground._adaptState.wait.length);
  assert.ok(steps >= 5, `${steps} adaptive steps`);
  const frames = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const seen = [];
  for (let k = 0; k < steps; ++k) {
    await page.evaluate((step) => {
      const p = window.playground;
      p._fakeFrameMs = 21;  // between the controller's fast and slow marks: it stays put
      p._adaptReset();      // (and forgets the real frames it has averaged so far)
      if (step > 0) p._adaptTo(step);
      p.pause();
      p.reset();
    }, k);
    await frames();
    await frames();
    const state = await page.evaluate(() => { const s = window.playground.stats(); return { step: s.adaptStep, scale: s.resolution, mesh: s.meshCells }; });
    assert.equal(state.step, k);
    const before = await page.locator('#view').screenshot();
    await page.evaluate(() => window.playground.fire());
    await stepUntil(page, 'impact', 600);
    await page.evaluate(() => window.playground.step(12));
    await frames();
    await frames();
    const after = await page.locator('#view').screenshot();
    writeFileSync(path.join(artifacts, `adaptive-shot-${k}.png`), after);
    // The square a metre either side of where the shell came down, as the view shows it.
    const where = await page.evaluate(() => {
      const p = window.playground, c = p.canvas;
      return { camera: p.camera(), hit: p.stats().lastImpact, w: c.clientWidth, h: c.clientHeight };
    });
    const corners = [[-1, -1], [-1, 1], [1, -1], [1, 1]].map(([dx, dz]) =>
      project(where.camera, [where.hit.x + dx, 0, where.hit.z + dz], where.w, where.h));
    const box = { x0: Math.floor(Math.min(...corners.map((c) => c.x))), x1: Math.ceil(Math.max(...corners.map((c) => c.x))),
      y0: Math.floor(Math.min(...corners.map((c) => c.y))), y1: Math.ceil(Math.max(...corners.map((c) => c.y))) };
    assert.ok(box.x1 > 0 && box.x0 < where.w && box.y1 > 0 && box.y0 < where.h, `the landing is in view: ${JSON.stringify(box)}`);
    const { share } = compare(before, after, path.join(artifacts, `adaptive-shot-${k}-diff.png`), box);
    seen.push(Object.assign(state, { changed: Number((share * 100).toFixed(1)), box }));
    assert.ok(share > 0.04, `step ${k} (scale ${state.scale}, mesh ${state.mesh}²): ${(share * 100).toFixed(1)}% of the ` +
      `landing's square changed (${JSON.stringify(box)})`);
    // The water mesh keeps the 0.25 m shell's crater: cells no wider than half its radius, or the full mesh.
    const p = await page.evaluate(() => window.playground.get());
    assert.ok(state.mesh === p.grid - 1 || p.size / state.mesh <= p.radius / 2, JSON.stringify(state));
  }
  writeFileSync(path.join(artifacts, 'adaptive-shot.json'), JSON.stringify(seen, null, 2));
});
