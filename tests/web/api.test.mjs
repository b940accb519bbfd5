// Issue 5 item 4: the JavaScript API. Bad values are refused with a RangeError naming the
// parameter and its range, and change nothing (all-or-nothing); step(n) runs n steps while
// paused; heights() is a copy; reset() and destroy() do what they say.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems } from './page_helpers.mjs';

let browser, page, console;
before(async () => {
  browser = await launch();
  ({ page, console } = await openPage(browser, '?backend=cpu&grid=64'));
  await page.evaluate(() => window.playground.pause());
});
after(async () => { await browser.close(); });

// Calls fn(playground) in the page; returns {name, message} of what it threw, or null.
function thrown(fn) {
  return page.evaluate(`(() => { try { (${fn})(window.playground); return null; }
    catch (e) { return { name: e.name, message: e.message }; } })()`);
}

test('set() refuses each bad value with a RangeError naming it and its range, changing nothing', async () => {
  const before = await page.evaluate(() => JSON.stringify(window.playground.get()));
  const cases = [
    ['p => p.set({ dp: 2 })', 'dp', '[0, 1]'],
    ['p => p.set({ dp: NaN })', 'dp', '[0, 1]'],
    ['p => p.set({ af: -1.5 })', 'af', '[-1, 1]'],
    ['p => p.set({ elevation: 95 })', 'elevation', '[0, 89]'],
    ['p => p.set({ grid: 100.5 })', 'grid', '[8, 4096]'],
    ['p => p.set({ kernel: 5 })', 'kernel', '4|8'],
    ['p => p.set({ boundary: "wall" })', 'boundary', 'reflect|absorb'],
    ['p => p.set({ backend: "quantum" })', 'backend', 'auto|gpu|cpu'],
    ['p => p.set({ force: "lots" })', 'force', '[10, 5000]'],
    ['p => p.set({ radius: true })', 'radius', '[0.05, 1]'],
    ['p => p.set({ af: 0.5, dp: 7 })', 'dp', '[0, 1]'],          // all or nothing: af stays
    ['p => p.set({ grid: 32, sponge: 16 })', 'sponge', 'grid/4'],  // consistency of the pair
    ['p => p.set({ nope: 1 })', 'nope', 'parameters:'],
  ];
  for (const [fn, name, range] of cases) {
    const e = await thrown(fn);
    assert.ok(e, `${fn} throws`);
    assert.equal(e.name, 'RangeError', fn);
    assert.ok(e.message.includes(name) && e.message.includes(range), `${fn}: "${e.message}"`);
  }
  assert.equal(await page.evaluate(() => JSON.stringify(window.playground.get())), before);
});

test('actions refuse bad options without adding a body or touching the water', async () => {
  const cases = [
    ['p => p.fire({ elevation: 100 })', 'elevation'],
    ['p => p.fire({ force: -3 })', 'force'],
    ['p => p.fire({ colour: 1 })', 'colour'],
    ['p => p.jumpFish({ x: 1e6 })', 'x'],
    ['p => p.jumpFish({ speed: 99 })', 'speed'],
    ['p => p.drop({ x: 0, z: 0, radius: 5 })', 'radius'],
    ['p => p.drop({ x: "middle" })', 'x'],
    ['p => p.step(-1)', 'step'],
    ['p => p.step(1.5)', 'step'],
  ];
  const steps = await page.evaluate(() => window.playground.stats().steps);
  for (const [fn, name] of cases) {
    const e = await thrown(fn);
    assert.ok(e && e.name === 'RangeError' && e.message.includes(name), `${fn}: ${JSON.stringify(e)}`);
  }
  const s = await page.evaluate(() => window.playground.stats());
  assert.equal(s.bodies, 0);
  assert.equal(s.steps, steps);
  const peak = await page.evaluate(() => Math.max(...window.playground.heights().map(Math.abs)));
  assert.equal(peak, 0);
});

test('set() applies valid values; step(n) runs exactly n steps while paused; heights() is a copy', async () => {
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.set({ dp: 0.9, af: -0.3, kernel: 4, boundary: 'reflect' });
    const got = p.get();
    const s0 = p.stats().steps;
    p.drop({ x: 0, z: 0, radius: 0.4 });
    p.step(80);
    const s1 = p.stats().steps;
    const a = p.heights();
    a.fill(123);
    const b = p.heights();
    let peak = 0;
    for (const v of b) peak = Math.max(peak, Math.abs(v));
    return { got, ran: s1 - s0, length: b.length, changedCopy: b[0] === 123, peak, paused: p.stats().paused };
  });
  assert.equal(r.got.dp, 0.9);
  assert.equal(r.got.af, -0.3);
  assert.equal(r.got.kernel, 4);
  assert.equal(r.got.boundary, 'reflect');
  assert.equal(r.ran, 80);
  assert.equal(r.paused, true);
  assert.equal(r.length, 64 * 64);
  assert.equal(r.changedCopy, false, 'heights() returns a copy');
  assert.ok(r.peak > 1e-3, `the drop disturbed the water (peak ${r.peak} m)`);
});

test('reset() returns the water to rest and the clock to zero; the spec table comes from the core', async () => {
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.fire();
    p.step(10);
    p.reset();
    const specs = p.specs();
    return { s: p.stats(), peak: Math.max(...p.heights().map(Math.abs)), specs };
  });
  assert.equal(r.s.steps, 0);
  assert.equal(r.s.bodies, 0);
  assert.equal(r.peak, 0);
  const names = r.specs.map((s) => s.name);
  for (const key of ['grid', 'size', 'dt', 'dp', 'kernel', 'boundary', 'sponge', 'af', 'afMode', 'afCoeff',
    'elevation', 'azimuth', 'force', 'radius', 'density', 'fishSpeed', 'fishAngle', 'stepsPerFrame', 'backend']) {
    assert.ok(names.includes(key), key);
  }
  const dp = r.specs.find((s) => s.name === 'dp');
  assert.deepEqual([dp.min, dp.max, dp.default], [0, 1, 0.99]);
  assert.deepEqual(r.specs.find((s) => s.name === 'kernel').choices, ['4', '8', 'iso', 'custom', 'iwave']);
});

test('create() embeds in any element; destroy() frees it and later calls throw', async () => {
  const r = await page.evaluate(async () => {
    const host = document.createElement('div');
    host.style.cssText = 'width:200px;height:150px';
    document.body.appendChild(host);
    const p = await Sumyeon.create(host, { grid: 32, sponge: 4, backend: 'cpu', paused: true });
    p.step(5);
    const s = p.stats();
    const hadCanvas = host.querySelectorAll('canvas').length;
    p.destroy();
    let after = null;
    try { p.stats(); } catch (e) { after = e.message; }
    let bad = null;
    try { await Sumyeon.create(host, { dp: 3 }); } catch (e) { bad = { name: e.name, message: e.message }; }
    return { s, hadCanvas, left: host.querySelectorAll('canvas').length, after, bad };
  });
  assert.equal(r.s.grid, 32);
  assert.equal(r.s.steps, 5);
  assert.equal(r.hadCanvas, 1);
  assert.equal(r.left, 0);
  assert.match(r.after, /destroyed/);
  assert.equal(r.bad.name, 'RangeError');
  assert.match(r.bad.message, /dp.*\[0, 1\]/);
  assert.deepEqual(problems(console), []);
});
