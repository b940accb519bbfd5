// Issue 5 item 5: the paper's experiments through the page. Fire digs a dent near the
// predicted landing point, the fish jump disturbs the water, the presets set AF and Dp (each
// after any other: issue 20), a dying wave ends in exact zeros, and a screenshot of the scene
// is saved and is not blank.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { launch, openPage, problems, artifacts, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

test('Fire digs a crater near the predicted landing point (cannon preset, cpu, grid 128)', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=128');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.set({ af: 0, dp: 0.95 });
    p.reset();
    const landing = p.shotLine().landing;
    const { grid: n, size, radius } = p.get();
    p.fire();
    let deepest = { h: 0, x: 0, z: 0, step: -1 };
    for (let k = 0; k < 150; ++k) {
      p.step(1);
      const h = p.heights();
      for (let i = 0; i < h.length; ++i) {
        if (h[i] >= deepest.h) continue;
        const x = (i % n) / (n - 1) * size - size / 2, z = Math.floor(i / n) / (n - 1) * size - size / 2;
        deepest = { h: h[i], x, z, step: k };
      }
    }
    return { landing, deepest, radius, spacing: size / (n - 1) };
  });
  assert.ok(r.landing, 'the default shot lands in the water');
  const miss = Math.hypot(r.deepest.x - r.landing.x, r.deepest.z - r.landing.z);
  assert.ok(miss <= 2 * r.radius + r.spacing, `deepest point ${miss.toFixed(3)} m from the predicted landing`);
  assert.ok(-r.deepest.h >= 0.5 * r.radius, `crater depth ${(-r.deepest.h).toFixed(3)} m >= half the shell radius`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('the fish jump disturbs the water: a bulge rising, a dent diving (fish preset)', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=128');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.set({ af: -0.3, dp: 0.9 });
    p.reset();
    p.jumpFish();
    let max = 0, min = 0, bodiesAtStart = p.stats().bodies, rms = 0;
    for (let k = 0; k < 150; ++k) {
      p.step(1);
      const h = p.heights();
      let sum2 = 0;
      for (const v of h) { max = Math.max(max, v); min = Math.min(min, v); sum2 += v * v; }
      if (k === 90) rms = Math.sqrt(sum2 / h.length);
    }
    return { max, min, rms, bodiesAtStart, bodiesAfter: p.stats().bodies };
  });
  assert.equal(r.bodiesAtStart, 1);
  assert.ok(r.max > 0.01, `the rising fish lifts the water (max ${r.max} m)`);
  assert.ok(r.min < -0.01, `the diving fish dents it (min ${r.min} m)`);
  assert.ok(r.rms > 1e-4, `waves remain 1.5 s later (rms ${r.rms} m)`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('the presets buttons set AF and Dp, and change the waves they make', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  const values = [];
  for (const id of ['#preset-0', '#preset-1']) {
    await page.click(id);
    values.push(await page.evaluate(() => {
      const p = window.playground, g = p.get();
      p.pause();
      p.reset();
      p.drop({ x: 0, z: 0, radius: 0.5 });
      p.step(120);
      let sum2 = 0;
      for (const v of p.heights()) sum2 += v * v;
      return { af: g.af, dp: g.dp, energy: sum2 };
    }));
  }
  assert.deepEqual([values[0].af, values[0].dp], [0, 0.95]);
  assert.deepEqual([values[1].af, values[1].dp], [-0.3, 0.9]);
  assert.equal(await page.inputValue('#p-af'), '-0.3');
  assert.equal(await page.inputValue('#p-dp'), '0.9');
  // Dp 0.90 with AF -0.3 leaves less wave after 2 s than Dp 0.95 with AF 0.
  assert.ok(values[1].energy < 0.5 * values[0].energy, JSON.stringify(values));
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('each preset after any other (or any values) gives the paper\'s AF, Dp and AF mode', async () => {
  // Issue 20 item 9: the cannon preset after the fish's kept AF -0.3 (it listed only what
  // differs from the defaults). The paper: cannon AF 0, Dp 0.95; fish AF -0.3, Dp 0.90; AF fixed.
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
  const r = await page.evaluate(() => {
    const p = window.playground, presets = p.presets(), got = [];
    p.pause();
    const starts = [null, { af: 0.7, dp: 0.5, afMode: 'physical' }, ...presets.map((q) => q.values)];
    for (const start of starts)
      for (const before of presets)
        for (const preset of presets) {
          if (start) p.set(start);
          p.set(before.values);
          p.set(preset.values);
          const g = p.get();
          got.push({ name: preset.name, after: before.name, start, af: g.af, dp: g.dp, afMode: g.afMode });
        }
    return { names: presets.map((q) => q.name), got };
  });
  assert.deepEqual(r.names, ['cannon', 'fish']);
  const paper = { cannon: { af: 0, dp: 0.95, afMode: 'fixed' }, fish: { af: -0.3, dp: 0.9, afMode: 'fixed' } };
  assert.equal(r.got.length, 4 * 2 * 2);
  for (const g of r.got)
    assert.deepEqual({ af: g.af, dp: g.dp, afMode: g.afMode }, paper[g.name], JSON.stringify(g));
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('a dying wave ends in exact zeros: no height between 0 and 2^-64 (Dp 0.95, WASM step)', async () => {
  // Issue 20: equation (2)'s flush, here through the WebAssembly step (its SIMD128 loop).
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64');
  const r = await page.evaluate(() => {
    const p = window.playground, tiny = 2 ** -64;
    p.pause();
    p.set({ dp: 0.95, boundary: 'reflect', kernel: 8 });
    p.reset();
    p.dent({ x: 0, z: 0, depth: 0.3, radius: 2 });
    let bad = 0, peak = 0;
    for (let k = 0; k < 30; ++k) {
      p.step(100);
      for (const v of p.heights()) if (v !== 0 && Math.abs(v) < tiny) ++bad;
      if (k === 0) for (const v of p.heights()) peak = Math.max(peak, Math.abs(v));
    }
    let nonzero = 0;
    for (const v of p.heights()) nonzero += v !== 0;
    return { bad, peak, nonzero };
  });
  assert.ok(r.peak > 1e-3, `the dent made waves (peak ${r.peak} m after 100 steps)`);
  assert.equal(r.bad, 0, 'no height below 2^-64 but 0');
  assert.equal(r.nonzero, 0, 'after 3000 steps every height is exactly 0');
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('a screenshot of the scene is saved and is not blank', async () => {
  const { page, console } = await openPage(browser, '?grid=128', { viewport: { width: 1280, height: 760 } });
  await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.view({ spheres: true });
    p.fire();
    p.jumpFish();
    p.step(36);
  });
  await page.waitForTimeout(600);
  const file = path.join(artifacts, 'playground.png');
  await page.screenshot({ path: file });
  const view = await page.locator('#view').screenshot();
  const stats = await page.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sum2 = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const y = 0.2126 * d[i] + 0.7152 * d[i + 1] + 0.0722 * d[i + 2];
      sum += y;
      sum2 += y * y;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | d[i + 2] >> 3);
    }
    const n = d.length / 4;
    return { std: Math.sqrt(sum2 / n - (sum / n) ** 2), colours: colours.size, n };
  }, view.toString('base64'));
  assert.ok(readFileSync(file).length > 10000, 'the artefact was written');
  assert.ok(stats.std > 20, `luminance varies (std ${stats.std.toFixed(1)} of 255)`);
  assert.ok(stats.colours > 200, `${stats.colours} distinct colours`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

// dent() with no options is the documented one: depth 0.2 m, radius 0.5 m (the core's action
// spec; the dent's struct once said 0.5 while the spec said 1). The closed form of the cosine
// dent, h = -A (1 + cos(pi d / R)) / 2 inside d < R, at every vertex of a 64 grid on 8 m.
test('dent() with no options: the cosine dent of depth 0.2 m and radius 0.5 m, at every vertex', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&size=8');
  await page.waitForFunction(() => window.playground);
  const worst = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.reset();
    p.dent();
    const h = p.heights(), n = 64, L = 8;
    let err = 0, inside = 0;
    for (let row = 0; row < n; ++row)
      for (let col = 0; col < n; ++col) {
        const x = -L / 2 + col * L / (n - 1), z = -L / 2 + row * L / (n - 1), d = Math.hypot(x, z);
        const want = d < 0.5 ? -0.2 * 0.5 * (1 + Math.cos(Math.PI * d / 0.5)) : 0;
        if (d < 0.5) ++inside;
        err = Math.max(err, Math.abs(h[row * n + col] - want));
      }
    return { err, inside };
  });
  assert.ok(worst.inside >= 40 && worst.err < 1e-5, JSON.stringify(worst));
  assert.deepEqual(problems(console), []);
});
