// Issue 5 item 5: the paper's experiments through the page. Fire digs a dent near the
// predicted landing point, the fish jump disturbs the water, the presets set AF and Dp, and
// a screenshot of the scene is saved and is not blank.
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
