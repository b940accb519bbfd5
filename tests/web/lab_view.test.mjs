// Issue 22: the wave lab's top view in the panel (web/lab_view.js). Drags with the mouse on
// the canvas at coordinates computed here from the canvas's box (the square of the water,
// x right, z down), and what p.lab() gains; move, delete, a refused placement; the tape in
// metres and wavelengths (the wavelength solved here from the filter's weights); the drawn
// cross-section's CSV against p.line(); probes where p.probe exists; the gpu backend's reads.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { launch, openPage, problems, closeLeftovers, artifacts } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(async () => { await closeLeftovers(); });
after(async () => { await browser.close(); });

// Opens the page, the Wave lab group, and the top view in sight; returns helpers that turn
// metres into page pixels from the canvas's own box.
async function openTopView(query, options = {}) {
  const opened = await openPage(browser, query, { viewport: { width: 1366, height: 900 }, ...options });
  const { page } = opened;
  await page.waitForFunction(() => window.panel && document.querySelector('#top-view'));
  await page.evaluate(() => {
    document.querySelector('#group-waveLab').open = true;
    document.querySelector('#top-view').scrollIntoView({ block: 'center' });
  });
  const measure = () => page.evaluate(() => {
    const r = document.querySelector('#top-view').getBoundingClientRect();
    return { left: r.left, top: r.top, width: r.width, height: r.height, size: window.playground.get().size };
  });
  let box = await measure();
  assert.ok(box.width > 100 && Math.abs(box.width - box.height) < 1, `a square view: ${box.width} x ${box.height}`);
  // x from the left edge, z from the top edge: the cannon's wall (z = -size/2) at the top.
  const at = (x, z) => [box.left + (x / box.size + 0.5) * box.width, box.top + (z / box.size + 0.5) * box.height];
  const pixel = box.size / box.width;  // metres a CSS pixel
  const tool = async (name) => { await page.click('#top-tool-' + name); box = await measure(); };
  const drag = async (a, b) => {
    box = await measure();  // filling a field may have scrolled the panel
    await page.mouse.move(...at(...a));
    await page.mouse.down();
    await page.mouse.move(...at(...b), { steps: 5 });
    await page.mouse.up();
  };
  const click = async (a) => { box = await measure(); await page.mouse.move(...at(...a)); await page.mouse.down(); await page.mouse.up(); };
  const lab = () => page.evaluate(() => window.playground.lab());
  const status = () => page.textContent('#top-status');
  return { ...opened, at, pixel, tool, drag, click, lab, status };
}

function near(actual, expected, tol, what) {
  assert.ok(Math.abs(actual - expected) <= tol, `${what}: ${actual} against ${expected} (±${tol})`);
}

test('the pointer places a wall, slits, a disc and a source where it meant; move, delete, a refusal', async () => {
  const v = await openTopView('?backend=cpu&grid=64&dp=1&caustics=off');
  const tol = v.pixel + 0.01;  // a pixel, and the centimetre the view rounds to
  await v.tool('wall');
  assert.equal(await v.page.getAttribute('#top-tool-wall', 'aria-pressed'), 'true');
  await v.drag([-5, 2], [4, 3]);
  await v.tool('slits');
  assert.equal(await v.page.getAttribute('#top-tool-wall', 'aria-pressed'), 'false');
  await v.page.fill('#top-field-n', '3');
  await v.page.fill('#top-field-w', '0.6');
  await v.page.fill('#top-field-d', '1.5');
  await v.drag([-6, -3], [6, -3]);
  await v.tool('disc');
  await v.drag([3, -7], [5, -7]);
  await v.tool('source');
  await v.page.fill('#top-field-f', '1.5');
  await v.page.fill('#top-field-a', '0.05');
  await v.click([-4, 6]);
  let lab = await v.lab();
  assert.deepEqual(lab.map((it) => it.kind), ['wall', 'slits', 'disc', 'source']);
  const [wall, slits, disc, source] = lab;
  for (const [k, e] of [['x0', -5], ['z0', 2], ['x1', 4], ['z1', 3]]) near(wall[k], e, tol, 'wall ' + k);
  for (const [k, e] of [['x0', -6], ['z0', -3], ['x1', 6], ['z1', -3]]) near(slits[k], e, tol, 'slits ' + k);
  assert.deepEqual([slits.n, slits.w, slits.d], [3, 0.6, 1.5]);
  near(disc.x, 3, tol, 'disc x'); near(disc.z, -7, tol, 'disc z'); near(disc.r, 2, 2 * tol, 'disc r');
  near(source.x, -4, tol, 'source x'); near(source.z, 6, tol, 'source z');
  assert.deepEqual([source.f, source.a, source.wave], [1.5, 0.05, 'sine']);

  // Move the disc by dragging its centre; delete the wall by a click on its middle.
  await v.tool('move');
  await v.drag([3, -7], [1, -5]);
  await v.tool('delete');
  await v.click([-0.5, 2.5]);
  lab = await v.lab();
  assert.deepEqual(lab.map((it) => it.kind), ['slits', 'disc', 'source']);
  const moved = lab[1];
  near(moved.x, 1, 2 * tol, 'moved disc x'); near(moved.z, -5, 2 * tol, 'moved disc z');
  assert.equal(moved.r, disc.r);

  // A source too high for the grid: the core's own message, and nothing added.
  const expected = await v.page.evaluate(() => {
    try { window.playground.source({ x: 2, z: 6, f: 20, a: 0.05 }); return 'accepted'; } catch (e) { return e.message; }
  });
  assert.match(expected, /^f: 20 Hz makes waves shorter than 4 cells/);
  await v.tool('source');
  await v.page.fill('#top-field-f', '20');
  await v.click([2, 6]);
  assert.equal(await v.status(), expected);
  assert.equal((await v.lab()).length, 3);
  assert.equal(await v.page.getAttribute('#top-status', 'aria-live'), 'polite');
  // A shallow box of speed factor 0.6, dragged corner to corner the other way round.
  await v.tool('mediumBox');
  await v.page.fill('#top-field-s', '0.6');
  await v.drag([7, 8], [4, 5]);
  const box = (await v.lab())[3];
  assert.deepEqual([box.kind, box.shape, box.s], ['medium', 'box', 0.6]);
  for (const [k, e] of [['x0', 4], ['z0', 5], ['x1', 7], ['z1', 8]]) near(box[k], e, tol, 'medium ' + k);
  assert.deepEqual(problems(v.console), []);
});

// The wavelength of f Hz by hand: at Dp 1 equation (2) gives 2 cos(w) = S(k), S the filter's
// symbol along x from its nine weights, w = 2 pi f dt a step; k solved by bisection.
function wavelengthByHand(weights, f, dt, spacing) {
  const S = (k) => weights.reduce((sum, c, i) => sum + c * Math.cos(k * ((i % 3) - 1)), 0);
  const target = 2 * Math.cos(2 * Math.PI * f * dt);
  let lo = 1e-6, hi = Math.PI;  // S falls from 2 as k grows
  for (let i = 0; i < 100; i++) { const mid = (lo + hi) / 2; if (S(mid) > target) lo = mid; else hi = mid; }
  return 2 * Math.PI / lo * spacing;
}

test('the tape reads metres and wavelengths of the first sine source', async () => {
  const v = await openTopView('?backend=cpu&grid=96&dp=1&kernel=8&caustics=off');
  const info = await v.page.evaluate(() => {
    const p = window.playground;
    p.source({ x: 0, z: 0, f: 1.5, a: 0.02, wave: 'pulse' });  // not sine: not the tape's
    p.source({ x: 1, z: 1, f: 3, a: 0.02 });
    return { weights: p.filter().weights, dt: p.get().dt, size: p.get().size, grid: p.get().grid, lab: p.lab() };
  });
  const lambda = wavelengthByHand(info.weights, 3, info.dt, info.size / (info.grid - 1));
  // kernel 8's symbol is 1.5 cos k + 0.5 (src/core/README.md): the same by its closed form.
  const closed = 2 * Math.PI / Math.acos((Math.cos(2 * Math.PI * 3 * info.dt) - 0.25) / 0.75) * info.size / (info.grid - 1);
  near(lambda, closed, 1e-9 * closed, 'kernel 8 by its closed form');
  near(info.lab[1].wavelength, lambda, 1e-6 * lambda, "the core's predicted wavelength");
  await v.tool('tape');
  await v.drag([-6, -2], [6, 3]);
  const text = await v.status();
  const m = text.match(/^([\d.]+) m = ([\d.]+) wavelengths \(λ = ([\d.]+) m/);
  assert.ok(m, text);
  near(Number(m[1]), 13, 2 * v.pixel + 0.005, 'metres');
  near(Number(m[3]), lambda, 0.0005, 'λ shown');
  near(Number(m[2]), 13 / lambda, (2 * v.pixel + 0.01) / lambda + 0.005, 'wavelengths');
  assert.ok(lambda > 1 && 13 / lambda > 3, `λ ${lambda}`);
});

test('the drawn cross-section: its CSV has distance, x, z, h and h is p.line() along it', async () => {
  const v = await openTopView('?backend=cpu&grid=64&dp=1&caustics=off');
  await v.page.evaluate(() => { const p = window.playground; p.pause(); p.source({ x: 0, z: 0, f: 1, a: 0.05 }); p.step(120); });
  await v.tool('section');
  await v.drag([-7, -4], [6, 5]);
  await v.page.waitForSelector('#top-section-block:not([hidden])');
  const [download] = await Promise.all([v.page.waitForEvent('download'), v.page.click('#top-csv')]);
  const file = path.join(artifacts, 'lab_view_section.csv');
  await download.saveAs(file);
  const rows = (await readFile(file, 'utf8')).trim().split('\n');
  assert.equal(rows[0], 'distance_m,x_m,z_m,h_m');
  const data = rows.slice(1).map((r) => r.split(',').map(Number));
  const first = data[0], last = data[data.length - 1];
  const tol = v.pixel + 0.01;
  near(first[1], -7, tol, 'x0'); near(first[2], -4, tol, 'z0'); near(last[1], 6, tol, 'x1'); near(last[2], 5, tol, 'z1');
  near(first[0], 0, 0, 'first distance');
  near(last[0], Math.hypot(last[1] - first[1], last[2] - first[2]), 1e-9, 'last distance');
  assert.ok(data.length >= 20, `${data.length} samples`);
  const line = await v.page.evaluate((s) => Array.from(window.playground.line(s)),
    { x0: first[1], z0: first[2], x1: last[1], z1: last[2], samples: data.length });
  let peak = 0;
  data.forEach((row, k) => { near(row[3], line[k], 1e-9, 'h at ' + k); peak = Math.max(peak, Math.abs(row[3])); });
  assert.ok(peak > 1e-3, `waves on the line: ${peak}`);
  // The table, on request.
  await v.page.click('#top-table-show');
  await v.page.waitForSelector('#top-table table');
  assert.equal(await v.page.getAttribute('#top-table-show', 'aria-expanded'), 'true');
  assert.match(await v.page.textContent('#top-table caption'), /drawn line/);
  assert.ok(await v.page.locator('#top-table tbody tr').count() >= 10);
  await v.page.screenshot({ path: path.join(artifacts, 'lab_view_section.png') });
  assert.deepEqual(problems(v.console), []);
});

test('the probe tool places a probe by a click (p.probe) and draws it numbered; delete removes it', async () => {
  const v = await openTopView('?backend=cpu&grid=64&caustics=off');
  assert.equal(await v.page.isHidden('#top-tool-probe'), false, 'the probe tool is there with the probe API');
  await v.tool('probe');
  await v.click([2, 3]);
  const probes = await v.page.evaluate(() => window.playground.probes());
  assert.equal(probes.length, 1, await v.status());
  near(probes[0].x, 2, v.pixel + 0.01, 'probe x'); near(probes[0].z, 3, v.pixel + 0.01, 'probe z');
  // Its marker (#ff4fa3) is drawn there, off the number's white.
  const [cx, cy] = v.at(2 - 5 * v.pixel, 3);
  await v.page.waitForFunction(([x, y]) => {
    const c = document.querySelector('#top-view'), r = c.getBoundingClientRect(), s = c.width / r.width;
    const d = c.getContext('2d').getImageData(Math.round((x - r.left) * s), Math.round((y - r.top) * s), 1, 1).data;
    return d[0] > 200 && d[1] < 130 && d[2] > 120 && d[2] < 210;
  }, [cx, cy]);
  // The delete tool removes a probe under the pointer (p.removeProbe) when no lab item is there.
  await v.tool('delete');
  await v.click([2, 3]);
  assert.equal(await v.page.evaluate(() => window.playground.probes().length), 0);
});

// The keyboard (web/lab_view_keys.js): arrows move the cross-hair by size/40 (Shift size/8)
// from the centre, Enter starts and ends a drawing tool's gesture, Space places a point tool,
// Escape lets go; the status line says where the cross-hair is.
test('by keyboard: arrows, Enter and Space draw a wall, place a source and a probe; Escape lets go', async () => {
  const v = await openTopView('?backend=cpu&grid=64&caustics=off');
  const size = await v.page.evaluate(() => window.playground.get().size), step = size / 40, far = size / 8;
  const keys = async (...list) => { for (const k of list) await v.page.keyboard.press(k); };
  await v.tool('wall');
  await v.page.focus('#top-view');
  assert.equal(await v.page.getAttribute('#top-view', 'role'), 'application');
  await keys('ArrowLeft', 'ArrowLeft', 'ArrowUp', 'Enter');           // (-2, -1) steps
  assert.match(await v.status(), new RegExp('x ' + (-2 * step).toFixed(2) + ' m, z ' + (-step).toFixed(2) + ' m'));
  await keys('Shift+ArrowRight', 'ArrowDown', 'ArrowDown', 'Enter');  // to (-2 steps + size/8, +1 step)
  let lab = await v.lab();
  assert.deepEqual(lab.map((it) => it.kind), ['wall'], await v.status());
  for (const [k, e] of [['x0', -2 * step], ['z0', -step], ['x1', -2 * step + far], ['z1', step]]) near(lab[0][k], e, 0.011, 'wall ' + k);
  // Escape lets a started wall go: nothing is added.
  await keys('Enter', 'ArrowUp', 'Escape', 'Enter');
  assert.equal((await v.lab()).length, 1, 'Escape, then Enter starts again rather than ending');
  await keys('Escape');
  await v.tool('source');
  await v.page.focus('#top-view');
  await keys('ArrowDown', ' ');
  lab = await v.lab();
  assert.equal(lab[1].kind, 'source');
  near(lab[1].x, -2 * step + far, 0.011, 'source x'); near(lab[1].z, step, 0.011, 'source z');  // the Escape'd start went up a step
  await v.tool('probe');
  await v.page.focus('#top-view');
  await keys('ArrowLeft', 'Enter');
  const probes = await v.page.evaluate(() => window.playground.probes());
  assert.equal(probes.length, 1);
  near(probes[0].x, -3 * step + far, 0.011, 'probe x'); near(probes[0].z, step, 0.011, 'probe z');
  // The cross-hair never leaves the square.
  for (let k = 0; k < 12; k++) await keys('Shift+ArrowUp');
  assert.match(await v.status(), new RegExp('z ' + (-size / 2).toFixed(2) + ' m'));
});

test('a touch screen: a tap places a source where the finger meant', async () => {
  const v = await openTopView('?backend=cpu&grid=64&caustics=off', { hasTouch: true, isMobile: true });
  await v.tool('source');
  const [x, y] = v.at(3, -4);
  await v.page.touchscreen.tap(x, y);
  const lab = await v.lab();
  assert.equal(lab.length, 1, await v.status());
  near(lab[0].x, 3, v.pixel + 0.01, 'x'); near(lab[0].z, -4, v.pixel + 0.01, 'z');
});

test('gpu backend: the view reads the whole field at most every ~500 ms, and draws a wall', async () => {
  const v = await openTopView('?backend=gpu&grid=64&caustics=off');
  assert.equal(await v.page.evaluate(() => window.playground.stats().backend), 'gpu');
  await v.page.evaluate(() => {
    const p = window.playground, heights = p.heights.bind(p);
    window.reads = [];
    p.heights = () => { window.reads.push(performance.now()); return heights(); };
  });
  await v.page.waitForFunction(() => window.reads.length >= 4, null, { timeout: 30000 });
  const reads = await v.page.evaluate(() => window.reads);
  for (let i = 1; i < reads.length; i++) assert.ok(reads[i] - reads[i - 1] >= 450, `reads ${reads[i] - reads[i - 1]} ms apart`);
  await v.tool('wall');
  await v.drag([-3, 0], [3, 0]);
  const lab = await v.lab();
  assert.equal(lab.length, 1);
  near(lab[0].x0, -3, v.pixel + 0.01, 'x0'); near(lab[0].z1, 0, v.pixel + 0.01, 'z1');
  assert.deepEqual(problems(v.console), []);
});

test('lang=ko: the tools, the hint and the tape in Korean', async () => {
  const v = await openTopView('?backend=cpu&grid=64&lang=ko&caustics=off');
  const texts = await v.page.evaluate(() => [...document.querySelectorAll('.top-tools button, .top-block .explain')]
    .map((b) => b.textContent).concat(document.querySelector('#top-view').getAttribute('aria-label')));
  assert.ok(texts.length >= 14);
  // x, z and the keys' names as their caps print them (Shift, Enter, Space, Escape) stay.
  for (const text of texts) assert.doesNotMatch(text.replace(/\b[xz]\b|Shift|Enter|Space|Escape/g, ''), /[A-Za-z]{2,}/, text);
  await v.page.evaluate(() => window.playground.source({ x: 0, z: 0, f: 1 }));
  await v.tool('tape');
  await v.drag([-4, 0], [4, 0]);
  assert.match(await v.status(), /^[\d.]+ m = 파장 [\d.]+개/);
  await v.page.screenshot({ path: path.join(artifacts, 'lab_view_ko.png') });
});
