// Issue 22, item 4: the wave lab's time-averaged intensity in the page (src/core/intensity.h):
// p.startIntensity(), p.intensity(), p.intensityLine() and p.intensityCSV() on both backends
// (the GPU's sums against the CPU's), the intensity view (the water's colour by the mean of
// h^2, the d sin(theta) = m lambda lines for a double slit and none for one source), the
// panel's checkbox, the share link, and bad input refused with the core's message.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers, keepFrame } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// The gallery's tank (20 m, Dp 1, absorbing) at grid 80 (cells of 0.25 m), its double slit
// made again for that grid (labSlits): at grid 80 the setup's 3 Hz waves are 4.3 m long, more
// than its slits' 2.5 m; 6 Hz on slits 4 m apart gives m = 0 and +-1.
const SLIT = '?setup=double-slit&grid=80&sponge=8&caustics=off';
function labSlits() {
  const p = window.playground;
  p.clearLab();
  p.lineSource({ x0: -10, z0: -9.6, x1: 10, z1: -9.6, f: 6, a: 0.1 });
  p.slits({ x0: -10, z0: -6, x1: 10, z1: -6, n: 2, w: 0.8, d: 4 });
}
const VIEWPORT = { viewport: { width: 720, height: 720 } };
const ARC = { x0: -7, z0: 2, x1: 7, z1: 2, samples: 57 };  // across the fringes, 8 m past the slits

// From rest, the setup's lab: the mean over steps 120..360 (240 steps), read every way.
function measure(arc) {
  const p = window.playground;
  p.pause();
  labSlits();
  p.reset();
  p.startIntensity({ from: 120 });
  p.step(360);
  const I = p.intensity();
  return { backend: p.stats().backend, on: I.on, from: I.from, steps: I.steps, field: Array.from(I.field),
    lines: I.lines, reference: I.reference, grid: p.get().grid,
    line: Array.from(p.intensityLine(arc)), row: Array.from(p.intensityLine({ row: 50 })), csv: p.intensityCSV(arc) };
}

test('intensity(), intensityLine() and intensityCSV() on the gpu and cpu backends: the same mean', async () => {
  const got = {};
  for (const backend of ['gpu', 'cpu']) {
    const { page, console } = await openPage(browser, SLIT + '&backend=' + backend);
    got[backend] = await page.evaluate(`(() => { ${labSlits}; return (${measure})(${JSON.stringify(ARC)}); })()`);
    assert.equal(got[backend].backend, backend);
    assert.deepEqual(problems(console), []);
    await page.context().close();
  }
  for (const r of [got.gpu, got.cpu]) {
    assert.equal(r.on, true);
    assert.equal(r.from, 120);
    assert.equal(r.steps, 240);
    assert.equal(r.field.length, 80 * 80);
    assert.equal(r.reference, 0.5 * 0.1 * 0.1, 'a^2 / 2 of the setup\'s 0.1 m plane wave');
    // A row is the field's own floats.
    assert.deepEqual(r.row, r.field.slice(50 * 80, 51 * 80));
    // The CSV: its columns, each row the line's sample at its point.
    const rows = r.csv.trim().split('\n');
    assert.equal(rows[0], 'distance_m,x_m,z_m,mean_h2_m2');
    assert.equal(rows.length, ARC.samples + 1);
    for (let k = 0; k < ARC.samples; ++k) {
      const [d, x, z, v] = rows[k + 1].split(',').map(Number);
      const u = k / (ARC.samples - 1);
      assert.ok(Math.abs(x - (ARC.x0 + u * (ARC.x1 - ARC.x0))) < 1e-6 && Math.abs(z - ARC.z0) < 1e-6, rows[k + 1]);
      assert.ok(Math.abs(d - u * 14) < 1e-6, rows[k + 1]);
      assert.equal(v, r.line[k], 'row ' + k);
    }
  }
  let peak = 0, diff = 0;
  for (let i = 0; i < got.cpu.field.length; ++i) {
    peak = Math.max(peak, got.cpu.field[i]);
    diff = Math.max(diff, Math.abs(got.cpu.field[i] - got.gpu.field[i]));
  }
  console.log(`[intensity] grid 80, 240 steps: peak mean ${peak.toExponential(3)} m^2, gpu against cpu ${(diff / peak).toExponential(2)} of it`);
  assert.ok(peak > 1e-4, 'the plane wave came through the slits');
  assert.ok(diff <= 1e-5 * peak, `gpu against cpu: ${diff} of ${peak}`);
  // The fringes: brighter along the drawn lines (m = 0, +-1) than halfway between them, where
  // d sin(theta) = (m + 1/2) lambda; the lines from the slits' centre (0, -6), away from the source.
  const lines = got.cpu.lines;
  assert.deepEqual(lines.map((l) => l.m), [-1, 0, 1]);
  const sinOf = (l) => (l.x1 - l.x0) / Math.hypot(l.x1 - l.x0, l.z1 - l.z0);
  for (const l of lines) assert.deepEqual([l.x0, l.z0, Math.sign(l.z1 - l.z0)], [0, -6, 1]);
  const s1 = sinOf(lines[2]);
  assert.ok(s1 > 0.4 && s1 < 0.7, `sin(theta_1) = lambda / d = ${s1} for lambda near 2.1 m, d 4 m`);
  const along = (s, R) => {  // the mean at angle asin(s) from the centre, R metres out, by the core's line
    const x = R * s, z = -6 + R * Math.sqrt(1 - s * s);
    const c = (x + 10) * 79 / 20, rr = (z + 10) * 79 / 20, i = Math.round(rr) * 80 + Math.round(c);
    return got.cpu.field[i];
  };
  for (const R of [8, 10]) {
    const bright = along(0, R), dark = along(s1 / 2, R), bright1 = along(s1, R);
    console.log(`[intensity] R ${R} m: m = 0 ${bright.toExponential(2)}, m = 1/2 ${dark.toExponential(2)}, m = 1 ${bright1.toExponential(2)}`);
    assert.ok(bright > 3 * dark, `R ${R}: bright ${bright} against dark ${dark}`);
    assert.ok(bright1 > 2 * dark, `R ${R}: m = 1 ${bright1} against dark ${dark}`);
  }
});

const grab = keepFrame;  // page_helpers.mjs

// Of a kept frame: pixels of the theory lines' magenta (no water, ramp or sky has it), the
// ramp's bright (yellow to white) and dark (navy) pixels; and the mean luminance difference of two.
function census(page, a, b) {
  return page.evaluate(([a, b]) => {
    const A = window.__shots[a], B = b ? window.__shots[b] : null, d = A.data;
    const lum = (d, i) => 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
    let magenta = 0, bright = 0, dark = 0, diff = 0;
    for (let i = 0; i < d.length; i += 4) {
      const [r, g, bl] = [d[i], d[i + 1], d[i + 2]];
      if (r > 170 && g < 140 && bl > 150 && r - g > 80) magenta++;
      if (r > 200 && g > 170 && bl < 150) bright++;
      if (r < 40 && g < 50 && bl < 90) dark++;
      if (B) diff += Math.abs(lum(d, i) - lum(B.data, i));
    }
    return { magenta, bright, dark, diff: B ? diff / (d.length / 4) : 0 };
  }, [a, b]);
}

test('the intensity view colours the fringes and draws d sin(theta) = m lambda for a double slit, none for one source', async () => {
  const { page, console: notes } = await openPage(browser, SLIT + '&backend=gpu', VIEWPORT);
  await page.evaluate(`(() => { ${labSlits}; labSlits(); })()`);
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.reset();
    p.setCamera({ yaw: 0, pitch: 89, distance: 21 });
    p.startIntensity({ from: 120 });
    p.step(360);
  });
  await grab(page, 'plain');
  assert.equal((await page.evaluate(() => window.playground.view({ intensity: true }))).intensity, true);
  await grab(page, 'slits', 'intensity-double-slit.png');
  const plain = await census(page, 'plain'), slits = await census(page, 'slits', 'plain');
  console.log(`[intensity] view: plain ${JSON.stringify(plain)}, intensity ${JSON.stringify(slits)}`);
  assert.equal(plain.magenta, 0, 'no theory lines without the view');
  assert.ok(slits.magenta > 150, `the theory lines drawn: ${slits.magenta} magenta pixels`);
  assert.ok(slits.bright > 500 && slits.dark > 500, `bright and dark fringes: ${slits.bright} bright, ${slits.dark} dark pixels`);
  assert.ok(slits.diff > 8, `the view changes the water's pixels: mean luminance difference ${slits.diff}`);
  // One source: no lines (the mean goes on; the view stays on).
  await page.evaluate(() => {
    const p = window.playground;
    p.clearLab();
    p.reset();
    p.source({ x: 0, z: 0, f: 3, a: 0.05 });
    p.step(200);
  });
  assert.deepEqual(await page.evaluate(() => window.playground.intensity().lines), []);
  await grab(page, 'one');
  const one = await census(page, 'one');
  assert.equal(one.magenta, 0, 'no theory lines for one source');
  assert.ok(one.bright > 100, `the source's own ring is bright: ${one.bright}`);
  // Two in phase: lines again, to both sides of their axis.
  const two = await page.evaluate(() => {
    const p = window.playground;
    p.source({ x: 3, z: 0, f: 3, a: 0.05 });
    return p.intensity().lines;
  });
  assert.ok(two.length >= 2 && two.every((l) => l.x0 === 1.5 && l.z0 === 0), JSON.stringify(two));
  assert.deepEqual(problems(notes), []);
  await page.context().close();
});

test('bad input is refused with the core\'s message; the share link and the panel carry the view', async () => {
  const { page, console } = await openPage(browser, SLIT + '&backend=cpu');
  const r = await page.evaluate(() => {
    const p = window.playground, errors = [];
    p.pause();
    const tryIt = (fn) => { try { fn(); errors.push('accepted'); } catch (e) { errors.push(e.name + ': ' + e.message); } };
    tryIt(() => p.intensityLine({ row: 3 }));  // not started yet
    p.reset();
    p.step(5);
    tryIt(() => p.startIntensity({ from: 2 }));
    tryIt(() => p.startIntensity({ from: -3 }));
    tryIt(() => p.startIntensity({ start: 9 }));
    tryIt(() => p.startIntensity('soon'));
    p.startIntensity();
    tryIt(() => p.intensityLine({ row: 80 }));
    tryIt(() => p.intensityLine({ x0: 0, z0: 0, x1: 1 }));
    tryIt(() => p.intensityCSV(7));
    tryIt(() => p.view({ intensty: true }));
    return { errors, from: p.intensity().from };
  });
  assert.deepEqual(r.errors, [
    'RangeError: intensityLine: the intensity is not being measured; start it first (startIntensity)',
    'RangeError: from: step 2 has passed (the water is at step 5); give -1 (now) or a step from 5',
    "RangeError: from: '-3' is out of range [-1, 1000000000] (an integer)",
    "RangeError: 'start' is not a known key; known: from",
    r.errors[4],
    "RangeError: intensityLine: row '80' is out of range: an integer in [0, 79] (the grid is 80)",
    'RangeError: intensityLine: z1 is missing (give {row}, {column} or {x0, z0, x1, z1, samples})',
    'TypeError: intensityCSV: expected {row}, {column} or {x0, z0, x1, z1, samples}',
    "RangeError: view: 'intensty' is not spheres, trajectory, exaggeration or intensity",
  ]);
  assert.match(r.errors[4], /^TypeError: startIntensity/);
  assert.equal(r.from, 5);
  // The share link carries the view's toggle; the link's page opens with it (and the mean on).
  const link = await page.evaluate(() => { window.playground.view({ intensity: true }); return window.playground.shareLink(); });
  assert.equal(new URL(link).searchParams.get('intensity'), '1');
  await page.context().close();
  const opened = await openPage(browser, '?' + new URL(link).search.slice(1));
  assert.deepEqual(await opened.page.evaluate(() => [window.playground.view().intensity, window.playground.intensity().on]), [true, true]);
  // The panel's Wave lab group: the checkbox turns the view off, Restart averaging starts the mean now.
  const p2 = opened.page;
  await p2.click('[id$="group-waveLab"] > summary');
  const box = p2.locator('input[type=checkbox][id$="intensityView"]');
  assert.equal(await box.isChecked(), true);
  await box.click();
  assert.equal(await p2.evaluate(() => window.playground.view().intensity), false);
  await p2.evaluate(() => { window.playground.pause(); window.playground.step(3); });
  await p2.click('button[id$="intensity-restart"]');
  assert.deepEqual(await p2.evaluate(() => { const p = window.playground, i = p.intensity(); return [i.from === p.stats().steps, i.steps]; }), [true, 0]);
  assert.deepEqual(problems(console).concat(problems(opened.console)), []);
  await opened.page.context().close();
});
