// Issue 13, the filter lab, through the page: any 3x3 filter through set() (custom weights,
// iso, iwave) on both backends; bad weights refused naming the weight; an unstable filter
// refused naming its growing mode, and when allowed, stopped before any NaN; the dispersion
// module's numbers equal the core's; the panel's 3x3 grid of weights.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

const EIGHT = [0.25, 0.25, 0.25, 0.25, 0, 0.25, 0.25, 0.25, 0.25];
// Symmetric under the half turn only (sum 2, stable at Dp 1): a swapped index shows.
const SKEW = [0.1, 0.3, 0.2, 0.35, 0.1, 0.35, 0.2, 0.3, 0.1];

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

function thrown(page, fn) {
  return page.evaluate(`(() => { try { (${fn})(window.playground); return null; }
    catch (e) { return { name: e.name, message: e.message }; } })()`);
}

test('custom weights through set() and get(); custom with the weights of 8 is kernel 8; gpu = cpu for every new filter', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8');
  assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
  const r = await page.evaluate(({ EIGHT, SKEW }) => {
    const p = window.playground;
    p.pause();
    p.set({ kernel: 'custom', weights: SKEW });
    const got = p.get();
    const run = (backend, values) => {
      p.set(Object.assign({ backend, dp: 0.99, boundary: 'reflect' }, values));
      p.reset();
      p.drop({ x: 1.3, z: -0.7, radius: 0.5 });
      p.step(120);
      return p.heights();
    };
    const compare = (a, b) => {
      let diff = 0, peak = 0;
      for (let i = 0; i < a.length; ++i) { diff = Math.max(diff, Math.abs(a[i] - b[i])); peak = Math.max(peak, Math.abs(a[i])); }
      return { diff, peak };
    };
    const out = { kernel: got.kernel, weights: got.weights, w12: got.w12, filterWeights: p.filter().weights, cases: {} };
    for (const backend of ['cpu', 'gpu']) {
      out.cases['custom8-' + backend] = compare(run(backend, { kernel: 8 }), run(backend, { kernel: 'custom', weights: EIGHT }));
    }
    const filters = { iso: { kernel: 'iso', isoSpeed: 0.7 }, iwave: { kernel: 'iwave', iwaveGain: 1 },
      skew: { kernel: 'custom', weights: SKEW } };
    for (const [name, values] of Object.entries(filters)) out.cases['gpu-cpu-' + name] = compare(run('cpu', values), run('gpu', values));
    return out;
  }, { EIGHT, SKEW });
  assert.equal(r.kernel, 'custom');
  assert.deepEqual(r.weights, SKEW);
  assert.equal(r.w12, 0.35);
  assert.deepEqual(r.filterWeights.map((v) => Number(v.toFixed(6))), SKEW);
  for (const [name, c] of Object.entries(r.cases)) {
    assert.ok(c.peak > 1e-4, `${name}: the water moved (peak ${c.peak})`);
    assert.ok(c.diff <= 1e-6 * c.peak, `${name}: max diff ${c.diff} for peak ${c.peak}`);
  }
  assert.deepEqual(problems(console), []);
});

test('bad weights and unstable filters are refused by name; an allowed blow-up stops before NaN', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  await page.evaluate(() => window.playground.pause());
  const before = await page.evaluate(() => JSON.stringify(window.playground.get()));
  const cases = [
    ['p => p.set({ kernel: "custom", weights: [0, 0.5, 0, 0.5, NaN, 0.5, 0, 0.5, 0] })', /weights: weight 4 \(w11\)/],
    ['p => p.set({ kernel: "custom", weights: [0, 0.5, 0, 0.5, 0, 5, 0, 0.5, 0] })', /weights: weight 5 \(w12: '5' is out of range \[-4, 4\]/],
    ['p => p.set({ kernel: "custom", weights: [0, 0.5, 0, 0.5, 0, 0.5, 0, 0.5] })', /weights: expected 9 numbers.*got 8/],
    ['p => p.set({ weights: "many" })', /weights: expected 9 numbers .*got 1/],
    // Only an array is a list of weights: an array-like object, and a string among numbers, are refused.
    ['p => p.set({ kernel: "custom", weights: { length: 9, 0: 0, 1: 0.5, 2: 0, 3: 0.5, 4: 0, 5: 0.5, 6: 0, 7: 0.5, 8: 0 } })', /^weights: an object \('\[object Object\]'\) is not a list of 9 numbers/],
    ['p => p.set({ kernel: "custom", weights: [0, "0.5", 0, 0.5, 0, 0.5, 0, 0.5, 0] })', /^weights: weight 1 \(w01\) '0\.5' is not a number in \[-4, 4\]/],
    // A boolean stands for a yes/no choice only; for any other choice it is refused naming the choices.
    ['p => p.set({ boundary: true })', /^boundary: a boolean \('true'\) is not one of the labels reflect\|absorb/],
    ['p => p.set({ volume: false })', /^volume: a boolean \('false'\) is not one of the labels keep\|free/],
    ['p => p.set({ w21: Infinity })', /w21: 'inf' is out of range \[-4, 4\]/],
    ['p => p.set({ kernel: "iso", isoSpeed: 1, dp: 1 })', /kernel: the filter iso is unstable: the checkerboard mode .* grows by a factor 3\.0000 per step at Dp 1/],
    ['p => p.set({ kernel: "custom", weights: [0.25, 0.25, 0.25, 0.25, 0.5, 0.25, 0.25, 0.25, 0.25], dp: 1 })', /the uniform mode .* S = 2\.5000/],
  ];
  for (const [fn, pattern] of cases) {
    const e = await thrown(page, fn);
    assert.ok(e, `${fn} throws`);
    assert.equal(e.name, 'RangeError', fn);
    assert.match(e.message, pattern, fn);
  }
  assert.equal(await page.evaluate(() => JSON.stringify(window.playground.get())), before, 'nothing changed');
  const run = await page.evaluate(() => {
    const p = window.playground;
    p.set({ kernel: 'iso', isoSpeed: 1, dp: 1, allowUnstable: true });
    const f = p.filter();
    p.reset();
    p.drop({ x: 0, z: 0, radius: 0.4 });
    let bad = 0, steps = 0;
    while (!p.stats().stopped && steps < 400) {
      p.step(1);
      ++steps;
      for (const v of p.heights()) if (!Number.isFinite(v)) bad++;
    }
    const stopped = p.stats().stopped;
    const at = p.stats().steps;
    p.step(5);
    return { f, stopped, bad, steps, still: p.stats().steps === at, allow: p.get().allowUnstable };
  });
  assert.equal(run.allow, 'yes');
  assert.equal(run.f.stable, false);
  assert.ok(Math.abs(run.f.growth - 3) < 1e-4, `predicted growth ${run.f.growth}`);
  assert.match(run.stopped, /^stopped at step \d+: the peak \|h\| reached .* grew by [0-9.]+ per step .*\(predicted 3\.0000\)/);
  const measured = Number(/grew by ([0-9.]+)/.exec(run.stopped)[1]);
  assert.ok(Math.abs(measured - 3) < 0.3, `measured ${measured} per step`);
  assert.equal(run.bad, 0, 'no NaN or infinity before the stop');
  assert.ok(run.still, 'a stopped scene does not step');
  assert.deepEqual(problems(console), []);
});

test('the dispersion module draws the core\'s speeds and measures the ring; the panel edits the weights', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=128&sponge=8');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    const D = window.SumyeonDispersion;
    const worst = (values) => {
      p.set(values);
      const f = p.filter();
      let e = 0;
      for (const s of f.speeds) {
        const a = D.speeds(f.weights, f.dp, s.wavelength, 0), d = D.speeds(f.weights, f.dp, s.wavelength, Math.PI / 4);
        e = Math.max(e, Math.abs(a.phase - s.axis), Math.abs(d.phase - s.diagonal), Math.abs(a.group - s.groupAxis), Math.abs(d.group - s.groupDiagonal));
      }
      return e;
    };
    const errors = [worst({ kernel: 4, dp: 1 }), worst({ kernel: 8, dp: 0.95 }), worst({ kernel: 'iso', isoSpeed: 0.6, dp: 1 }),
      worst({ kernel: 'iwave', dp: 0.9 })];
    const canvas = document.createElement('canvas');
    canvas.width = 320; canvas.height = 300;
    document.body.appendChild(canvas);
    p.set({ kernel: 'iso', isoSpeed: 0.7, dp: 1, boundary: 'reflect' });
    const lab = D.attach(p, canvas, { wavelength: 4, every: 1e6 });
    lab.ringTest({ radius: 0.3 });
    p.step(40);
    const first = lab.draw().ring;
    p.step(20);
    const drawn = lab.draw();
    lab.destroy();
    return { errors, axis: drawn.axis.length, polar: drawn.polar.length, first, ring: drawn.ring };
  });
  for (const e of r.errors) assert.ok(e < 1e-6, `module vs core speeds: ${e}`);
  assert.ok(r.axis > 50 && r.polar > 100);
  assert.ok(r.ring.measured && r.first.measured, 'the ring was measured');
  const { axis, diagonal } = r.ring.measured;
  // The ring moves out at the long-wave speed 0.7 cells/step in every direction, and is round.
  assert.equal(r.ring.steps - r.first.steps, 20);
  for (const dir of ['axis', 'diagonal']) {
    assert.ok(Math.abs(r.ring.speed[dir] - 0.7) < 0.07, `${dir}: measured ${r.ring.speed[dir]} cells/step`);
    assert.ok(Math.abs(r.ring.predictedSpeed[dir] - 0.7) < 1e-3);
  }
  assert.ok(Math.abs(diagonal / axis - 1) < 0.03, `diagonal / axis ${diagonal / axis}`);
  // The panel: the grid of weights shows get().weights; a typed weight sets it; a bad one
  // shows a message naming the weight; "Use these weights" selects kernel custom.
  assert.ok(await page.locator('#filter-lab').isVisible());
  assert.equal(await page.getAttribute('#filter-lab', 'open'), null, 'the lab waits closed');
  await page.click('#filter-lab > summary');
  await page.evaluate(() => window.playground.set({ dp: 0.99 }));
  await page.fill('#p-w11', '0.5');
  await page.press('#p-w11', 'Enter');
  assert.equal(await page.evaluate(() => window.playground.get().w11), 0.5);
  await page.fill('#p-w11', '9');
  await page.press('#p-w11', 'Enter');
  assert.match(await page.textContent('#p-weights-error'), /w11: '9' is out of range \[-4, 4\]/);
  assert.equal(await page.getAttribute('#p-w11', 'aria-invalid'), 'true');
  // The field's text goes to the core as typed: '0x1' is no number there (JS's Number() read 1).
  await page.fill('#p-w11', '0x1');
  await page.press('#p-w11', 'Enter');
  assert.match(await page.textContent('#p-weights-error'), /w11/);
  assert.equal(await page.evaluate(() => window.playground.get().w11), 0.5, 'the refused text changed nothing');
  await page.fill('#p-w11', '-0.5');
  await page.press('#p-w11', 'Enter');
  await page.click('#use-custom');
  const v = await page.evaluate(() => window.playground.get());
  assert.equal(v.kernel, 'custom');
  assert.equal(v.weights[4], -0.5);
  assert.equal(await page.inputValue('#p-w00'), '0.25');
  assert.ok(await page.locator('#dispersion').isVisible());
  assert.deepEqual(problems(console), []);
});

// The URL's weights read as water-sim --weights reads them (one syntax, one message): hex, an
// empty entry and a wrong count are each refused naming the weight (an empty entry used to
// become 0, '0x10' 16), and the default filter is kept; a good list is used.
test('weights from the URL: the documented number syntax, nine entries, or a message and the default', async () => {
  const good = '0.125,0.25,0.125,0.25,-0.5,0.25,0.125,0.25,0.125';
  for (const [list, message] of [
    ['0x10,0,0,0,0,0,0,0,0', /weights: weight 0 \(w00\) '0x10' is not a number/],
    ['0,,0,0,0,0,0,0,0', /weights: weight 1 \(w01\) '' is not a number/],
    ['0,0,0,0,0,0,0,0', /weights: expected 9 numbers .*got 8/],
    [good, null]]) {
    const { page, console } = await openPage(browser, '?backend=cpu&grid=64&kernel=custom&weights=' + encodeURIComponent(list));
    await page.waitForFunction(() => window.playground);
    const r = await page.evaluate(() => ({ messages: window.playground.messages.join('\n'), weights: window.playground.get().weights }));
    if (message) {
      assert.match(r.messages, message, list);
      assert.notDeepEqual(r.weights, good.split(',').map(Number), list);
    } else {
      assert.equal(r.messages, '', list);
      assert.deepEqual(r.weights, good.split(',').map(Number));
    }
    assert.deepEqual(problems(console).filter((m) => !/URL: /.test(m.text || m)), []);
    await page.context().close();
  }
});
