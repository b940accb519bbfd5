// Issue 4 item 5 through the page: the same start on the gpu and the cpu backend gives the
// same h[t] to float rounding (max diff <= 1e-5 of the field's peak), for each filter, each
// border, and the paper's cannon and fish presets. Headless Chromium runs the GPU path on
// SwiftShader. The figures go to build/test-artifacts/equivalence.json.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { launch, openPage, problems, artifacts, closeLeftovers } from './page_helpers.mjs';

const CASES = [
  { name: '4-neighbour, absorb', params: { kernel: 4, boundary: 'absorb' }, action: 'drop' },
  { name: '8-neighbour, absorb', params: { kernel: 8, boundary: 'absorb' }, action: 'drop' },
  { name: '4-neighbour, reflect', params: { kernel: 4, boundary: 'reflect' }, action: 'drop' },
  { name: '8-neighbour, reflect', params: { kernel: 8, boundary: 'reflect' }, action: 'drop' },
  { name: 'cannon preset (AF 0, Dp 0.95)', params: { af: 0, dp: 0.95 }, action: 'fire', steps: 100 },
  { name: 'fish preset (AF -0.3, Dp 0.90)', params: { af: -0.3, dp: 0.9 }, action: 'jumpFish', steps: 80 },
];
// Drops: the 8-neighbour front travels ~130 cells in 150 steps, so the border is reached.
// Presets: just after the shell's crater and the fish's dive, before Dp erases them.
const DROP_STEPS = 150;

let browser;
const results = [];
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => {
  writeFileSync(path.join(artifacts, 'equivalence.json'), JSON.stringify(results, null, 2) + '\n');
  await browser.close();
});

test('gpu and cpu backends agree through the page for each filter, border and preset', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8');
  assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
  for (const c of CASES) {
    const r = await page.evaluate(({ c, steps }) => {
      const p = window.playground;
      p.pause();
      const run = (backend) => {
        p.set(Object.assign({ backend, dp: 0.99, af: 0 }, c.params));
        p.reset();
        if (c.action === 'drop') p.drop({ x: 1.3, z: -0.7, radius: 0.5 });
        else p[c.action]();
        p.step(steps);
        return { h: p.heights(), backend: p.stats().backend };
      };
      const gpu = run('gpu'), cpu = run('cpu');
      let diff = 0, peak = 0;
      for (let i = 0; i < cpu.h.length; ++i) {
        diff = Math.max(diff, Math.abs(gpu.h[i] - cpu.h[i]));
        peak = Math.max(peak, Math.abs(cpu.h[i]));
      }
      return { diff, peak, backends: [gpu.backend, cpu.backend] };
    }, { c, steps: c.steps || DROP_STEPS });
    results.push({ case: c.name, steps: c.steps || DROP_STEPS, grid: 64, maxDiff: r.diff, peak: r.peak, relative: r.diff / r.peak });
    assert.deepEqual(r.backends, ['gpu', 'cpu'], c.name);
    assert.ok(r.peak > 1e-4, `${c.name}: the water moved (peak ${r.peak} m)`);
    assert.ok(r.diff <= 1e-5 * r.peak, `${c.name}: max diff ${r.diff} m for peak ${r.peak} m`);
  }
  assert.deepEqual(problems(console), []);
});
