// Issue 4 item 6: a lost WebGL context (WEBGL_lose_context) is restored without reloading:
// programs and textures are rebuilt, the water continues from a state at most one second old,
// and the bodies in flight go on. Checked against the cpu backend step by step.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// Loses the canvas's context and gets it back, waiting for both events.
async function loseAndRestore(page) {
  return page.evaluate(async () => {
    const canvas = window.playground.canvas, gl = canvas.getContext('webgl2');
    const ext = gl.getExtension('WEBGL_lose_context');
    const event = (type) => new Promise((resolve) => canvas.addEventListener(type, resolve, { once: true }));
    const lost = event('webglcontextlost');
    ext.loseContext();
    await lost;
    const wasLost = gl.isContextLost();
    // NOTE: Chromium ignores a restore asked for too soon after the loss was delivered.
    await new Promise((resolve) => setTimeout(resolve, 200));
    const restored = event('webglcontextrestored');
    ext.restoreContext();
    await restored;
    await new Promise((resolve) => setTimeout(resolve, 100));
    return { wasLost, isLost: gl.isContextLost() };
  });
}

// Chromium's own notes about the context the test took away; not the project's.
const browserNotes = (list) => problems(list).filter((m) => !/^WebGL: CONTEXT_LOST_WEBGL/.test(m.text));

function maxDiff(a, b) {
  let d = 0, peak = 0;
  for (let i = 0; i < a.length; ++i) { d = Math.max(d, Math.abs(a[i] - b[i])); peak = Math.max(peak, Math.abs(b[i])); }
  return { d, peak };
}

test('a shell in flight goes on after a context loss; the field matches the cpu run', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8');
  assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
  await page.evaluate(() => { const p = window.playground; p.pause(); p.reset(); p.fire(); p.step(25); });
  assert.equal(await page.evaluate(() => window.playground.stats().bodies), 1, 'the shell is in flight');
  const ctx = await loseAndRestore(page);
  assert.deepEqual(ctx, { wasLost: true, isLost: false });
  const gpu = await page.evaluate(() => {
    const p = window.playground;
    p.step(60);
    return { h: Array.from(p.heights()), s: p.stats() };
  });
  assert.equal(gpu.s.backend, 'gpu');
  assert.equal(gpu.s.steps, 85);
  const cpu = await page.evaluate(() => {
    const p = window.playground;
    p.set({ backend: 'cpu' });
    p.fire();
    p.step(85);
    return Array.from(p.heights());
  });
  const { d, peak } = maxDiff(gpu.h, cpu);
  assert.ok(peak > 0.01, `the shell hit the water after the restore (peak ${peak} m)`);
  assert.ok(d <= 1e-5 * peak, `gpu after restore vs cpu: max diff ${d} for peak ${peak}`);
  assert.deepEqual(browserNotes(console), []);
  await page.context().close();
});

test('while running, the water continues from a snapshot at most one second old, and draws', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8');
  const run = await page.evaluate(async () => {
    const p = window.playground;
    p.pause();
    p.drop({ x: 1, z: -1, radius: 0.4 });
    p.resume();
    while (p.stats().steps < 140) await new Promise((r) => setTimeout(r, 50));
    p.pause();
    return { steps: p.stats().steps, dt: p.get().dt };
  });
  const ctx = await loseAndRestore(page);
  const restored = await page.evaluate(() => Array.from(window.playground.heights()));
  const info = await page.evaluate(() => JSON.stringify(window.playground.stats()));
  // The cpu backend from the same start, step by step: which step does the restored field match?
  const match = await page.evaluate(({ restored, steps }) => {
    const p = window.playground;
    p.set({ backend: 'cpu' });
    p.drop({ x: 1, z: -1, radius: 0.4 });
    let best = { err: Infinity, at: -1 };
    for (let k = 1; k <= steps; ++k) {
      p.step(1);
      const h = p.heights();
      let d = 0, peak = 0;
      for (let i = 0; i < h.length; ++i) { d = Math.max(d, Math.abs(h[i] - restored[i])); peak = Math.max(peak, Math.abs(h[i])); }
      if (d / peak < best.err) best = { err: d / peak, at: k };
    }
    return best;
  }, { restored, steps: run.steps });
  const age = (run.steps - match.at) * run.dt;
  assert.ok(match.err <= 1e-5, `the restored field is a state of the run (relative diff ${match.err}; peak ${Math.max(...restored.map(Math.abs))}; ${JSON.stringify(ctx)} ${info})`);
  assert.ok(age >= 0 && age <= 1.0, `snapshot age ${age.toFixed(3)} s (step ${match.at} of ${run.steps})`);
  // Programs and textures were rebuilt: the view draws again.
  await page.evaluate(() => { window.playground.set({ backend: 'gpu' }); window.playground.resume(); });
  await page.waitForFunction(() => window.playground.stats().steps > 30);
  const shot = await page.locator('#view').screenshot();
  assert.ok(shot.length > 20000, 'the restored view is drawn');
  assert.deepEqual(browserNotes(console), []);
  await page.context().close();
});

// Issue 11: the periodic snapshot is read asynchronously, a band of rows a frame behind a
// fence, from a copy packed at one step. Here the band is 4 rows of a 64 grid (16 bands, one
// a frame), so the water moves on while the bands come in; restored after a loss, the field
// must be the state of the step the snapshot was packed at, every row of it.
test('the chunked async snapshot restores the state of the step it was taken at', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&boundary=reflect&dp=1');
  const run = await page.evaluate(async () => {
    const p = window.playground;
    p._core.setSnapshotBand(4 * 64);
    p.pause();
    p.reset();
    p.drop({ x: 1, z: -1, radius: 0.4 });
    p.drop({ x: -2, z: 2.5, radius: 0.3 });
    const before = p.memory().snapshots;
    p.resume();
    // Two chunked snapshots complete while the water runs (the first may have begun before the drop).
    while (p.memory().snapshots < before + 2) await new Promise((r) => setTimeout(r, 20));
    p.pause();
    const m = p.memory();
    return { steps: p.stats().steps, snapshotStep: m.snapshotStep, snapshots: m.snapshots - before };
  });
  assert.ok(run.snapshotStep > 0 && run.snapshotStep < run.steps, `the snapshot is of a step before the last (${JSON.stringify(run)})`);
  const ctx = await loseAndRestore(page);
  assert.deepEqual(ctx, { wasLost: true, isLost: false });
  const restored = await page.evaluate(() => Array.from(window.playground.heights()));
  const cpu = await page.evaluate((steps) => {
    const p = window.playground;
    p.set({ backend: 'cpu' });
    p.drop({ x: 1, z: -1, radius: 0.4 });
    p.drop({ x: -2, z: 2.5, radius: 0.3 });
    p.step(steps);
    return Array.from(p.heights());
  }, run.snapshotStep);
  const { d, peak } = maxDiff(restored, cpu);
  assert.ok(peak > 0.01, `waves to compare (peak ${peak})`);
  // Every row band: rows of another step would differ by far more than rounding.
  assert.ok(d <= 1e-5 * peak, `restored vs cpu at step ${run.snapshotStep}: max diff ${d} for peak ${peak}`);
  assert.deepEqual(browserNotes(console), []);
  await page.context().close();
});

test('cpu backend: the view is rebuilt after a context loss and the water never stops', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8');
  await page.evaluate(() => { const p = window.playground; p.pause(); p.drop({ x: 0, z: 0, radius: 0.4 }); p.step(60); });
  const before = await page.evaluate(() => Array.from(window.playground.heights()));
  await loseAndRestore(page);
  const after = await page.evaluate(() => Array.from(window.playground.heights()));
  assert.equal(maxDiff(after, before).d, 0, 'the CPU field is untouched by the loss');
  await page.evaluate(() => window.playground.resume());
  await page.waitForFunction(() => window.playground.stats().steps > 90);
  const s = await page.evaluate(() => window.playground.stats());
  assert.equal(s.backend, 'cpu');
  assert.ok(s.drawMs > 0, 'frames are drawn again');
  assert.deepEqual(browserNotes(console), []);
  await page.context().close();
});
