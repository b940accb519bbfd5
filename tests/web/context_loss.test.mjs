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

// Both sources of the snapshot (issue 11): read back from the GPU, or the CPU copy that follows
// every step (the default on a software rasteriser up to grid 1024).
for (const source of ['read', 'mirror']) {
test(`snapshot=${source}: a shell in flight goes on after a context loss; the field matches the cpu run`, async () => {
  const { page, console } = await openPage(browser, `?backend=gpu&grid=64&sponge=8&snapshot=${source}`);
  assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
  assert.equal(await page.evaluate(() => window.playground.memory().snapshotSource), source);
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

test(`snapshot=${source}: while running, the water continues from a snapshot at most one second old, and draws`, async () => {
  const { page, console } = await openPage(browser, `?backend=gpu&grid=64&sponge=8&snapshot=${source}`);
  const run = await page.evaluate(async () => {
    const p = window.playground;
    p.pause();
    p.reset();  // the clock at zero: the cpu run below drops at its step 0 too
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
  // The copy never saw the context go: the water goes on from the very step it was paused at.
  if (source === 'mirror') assert.equal(match.at, run.steps, `the copy's state is the last step's (${JSON.stringify(match)})`);
  // Programs and textures were rebuilt: the view draws again.
  await page.evaluate(() => { window.playground.set({ backend: 'gpu' }); window.playground.resume(); });
  await page.waitForFunction(() => window.playground.stats().steps > 30);
  const shot = await page.locator('#view').screenshot();
  assert.ok(shot.length > 20000, 'the restored view is drawn');
  assert.deepEqual(browserNotes(console), []);
  await page.context().close();
});
}

test('snapshot: auto mirrors on a software rasteriser up to grid 1024, reads above; bad values are refused', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=256&sponge=8');
  const r = await page.evaluate(() => {
    const p = window.playground, out = {};
    p.pause();  // a 2048 grid's GPU steps on a software rasteriser take seconds a frame
    const software = /swiftshader|llvmpipe|software/i.test(p.stats().renderer);
    out.software = software;
    out.at256 = p.memory().snapshotSource;
    p.set({ grid: 2048 });
    out.at2048 = p.memory().snapshotSource;
    p.set({ grid: 1024 });
    out.at1024 = p.memory().snapshotSource;
    out.bytesMirror = p.memory().snapshotBytes;
    p.set({ snapshot: 'read' });
    out.read1024 = p.memory().snapshotSource;
    out.bytesRead = p.memory().snapshotBytes;
    p.set({ snapshot: 'mirror', grid: 2048 });
    out.mirror2048 = p.memory().snapshotSource;
    p.set({ grid: 64 });
    p.set({ backend: 'cpu' });
    out.cpu = p.memory().snapshotSource;
    out.errors = [];
    for (const v of ['copy', 3, -1, true]) {
      try { p.set({ snapshot: v }); out.errors.push('accepted ' + v); } catch (e) { out.errors.push(e.message); }
    }
    out.kept = p.get().snapshot;
    return out;
  });
  if (r.software) {
    assert.equal(r.at256, 'mirror');
    assert.equal(r.at1024, 'mirror');
    assert.equal(r.at2048, 'read');
  } else {
    assert.deepEqual([r.at256, r.at1024, r.at2048], ['read', 'read', 'read']);
  }
  assert.equal(r.read1024, 'read');
  // The copy's fields (h[t-1], h[t], h[t+1], fixHeight: 16 B a cell) count in snapshotBytes.
  if (r.software) {
    const cells = 1024 * 1024, extra = r.bytesMirror - r.bytesRead;
    assert.ok(extra >= 16 * cells && extra <= 17 * cells, `the copy holds ${extra / cells} B a cell`);
  }
  assert.equal(r.mirror2048, 'mirror');
  assert.equal(r.cpu, '', 'the cpu water needs no snapshot');
  assert.match(r.errors[0], /^snapshot: 'copy' is not one of auto\|read\|mirror$/);
  assert.match(r.errors[1], /^snapshot: '3' is not one of auto\|read\|mirror$/);
  assert.match(r.errors[2], /^snapshot: '-1' is not one of auto\|read\|mirror$/);
  assert.equal(r.errors[3], "snapshot: a boolean ('true') is not one of the labels auto|read|mirror");
  assert.equal(r.kept, 'mirror', 'a refused value changes nothing');
  assert.deepEqual(problems(console), []);
  await page.context().close();
  // In the URL: the page starts with the default and says which value was refused.
  const bad = await openPage(browser, '?backend=gpu&grid=64&sponge=8&snapshot=fast');
  const text = await bad.page.textContent('#messages');
  assert.match(text, /snapshot: 'fast' is not one of auto\|read\|mirror/);
  await bad.page.context().close();
});

// Issue 11: the periodic snapshot is read asynchronously, a band of rows a frame behind a
// fence, from a copy packed at one step. Here the band is 4 rows of a 64 grid (16 bands, one
// a frame), so the water moves on while the bands come in; restored after a loss, the field
// must be the state of the step the snapshot was packed at, every row of it.
test('the chunked async snapshot restores the state of the step it was taken at', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&boundary=reflect&dp=1&snapshot=read');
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
