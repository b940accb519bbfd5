// Issue 11 item 1: the adaptive frame budget. The controller (web/sumyeon_adaptive.js, _adapt) is given
// made-up frame intervals through its test hook (_fakeFrameMs): slow frames take it down its
// steps (drawing-buffer scale and water-mesh level) to the floor, fast ones bring it back to
// the full view, a machine where only a middle step is fast enough keeps it there (it may
// try the next step up, less and less often, never swinging back and forth), and a fixed
// `resolution` stays fixed with the full mesh whatever the frames cost.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

const VIEWPORT = { viewport: { width: 640, height: 480 } };
const state = (page) => page.evaluate(() => {
  const p = window.playground, s = p.stats(), c = p.canvas;
  return { step: s.adaptStep, scale: s.resolution, meshLevel: s.meshLevel, meshCells: s.meshCells,
    width: c.width, cssWidth: c.clientWidth, dpr: devicePixelRatio, clock: p._adaptState.clock,
    changes: p._adaptState.changes, readouts: document.getElementById('readouts').textContent };
});

// NOTE: a 1 m shell on 20 m at grid 128 lets the frame budget halve the water mesh (63 cells of
// 0.32 m, no wider than half the shell's radius); the 0.25 m default shell keeps the full mesh
// (tests/gpu/test_mesh_budget.cpp, shots.test.mjs).
test('adaptive: slow frames take it to the floor (scale 0.4, the coarsest mesh the shell allows), fast ones back to the full view', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=128&sponge=8&radius=1', VIEWPORT);
  await page.waitForFunction(() => window.playground.stats().steps > 2);
  // NOTE: the real frames here are slow (SwiftShader): fast made-up ones from the full view.
  await page.evaluate(() => { window.playground._fakeFrameMs = 10; window.playground._adaptReset(); });
  await page.waitForFunction(() => window.playground._adaptState.clock > 500);
  const start = await state(page);
  assert.equal(start.step, 0, JSON.stringify(start));
  assert.equal(start.scale, 1);
  assert.equal(start.meshLevel, 0);
  assert.equal(start.meshCells, 127);

  await page.evaluate(() => { window.playground._fakeFrameMs = 80; });
  await page.waitForFunction(() => window.playground.stats().adaptStep === 8, null, { timeout: 60000 });
  await page.waitForFunction(() => window.playground.canvas.width < window.playground.canvas.clientWidth * 0.6);
  const floor = await state(page);
  assert.equal(floor.scale, 0.4, JSON.stringify(floor));
  assert.equal(floor.meshLevel, 1);
  assert.equal(floor.meshCells, 63);  // 127 -> 63: half the grid, never coarser
  assert.ok(Math.abs(floor.width - Math.round(floor.cssWidth * floor.dpr * 0.4)) <= 1, JSON.stringify(floor));
  await page.waitForFunction(() => /resolution 40% · mesh 63²/.test(document.getElementById('readouts').textContent), null, { timeout: 10000 });
  // Still slow: it stays at the floor (never below 0.4).
  await page.waitForFunction((c) => window.playground._adaptState.clock > c + 3000, floor.clock, { timeout: 60000 });
  assert.equal((await state(page)).step, 8);
  assert.equal((await state(page)).scale, 0.4);

  // Fast frames (10 ms): back up, one step after each second of them. NOTE: driven here, in
  // one go, through the controller itself (as the frame loop calls it), so the test need not
  // wait for the thousand frames that take.
  const steps = await page.evaluate(() => {
    const p = window.playground, seen = [];
    p._fakeFrameMs = 10;
    for (let i = 0; i < 3000 && p.stats().adaptStep > 0; ++i) {
      p._adapt(0.01);
      if (seen[seen.length - 1] !== p.stats().adaptStep) seen.push(p.stats().adaptStep);
    }
    return seen;
  });
  assert.deepEqual(steps, [8, 7, 6, 5, 4, 3, 2, 1, 0]);
  const full = await state(page);
  assert.equal(full.scale, 1, JSON.stringify(full));
  assert.equal(full.meshLevel, 0);
  assert.equal(full.meshCells, 127);
  await page.waitForFunction(() => window.playground.canvas.width === Math.round(window.playground.canvas.clientWidth * devicePixelRatio));
  await page.waitForFunction(() => /resolution 100% · mesh 127²/.test(document.getElementById('readouts').textContent), null, { timeout: 10000 });
  assert.deepEqual(problems(console), []);
});

test('adaptive: where only a middle step is fast enough it settles there, trying the next step up less and less often', async () => {
  const { page } = await openPage(browser, '?backend=cpu&grid=128&sponge=8&radius=1', VIEWPORT);
  await page.waitForFunction(() => window.playground.stats().steps > 2);
  // Steps 0-2 cost 30 ms a frame, step 3 and below 12 ms: 40 s of the controller's clock,
  // driven in one go (as the frame loop calls it).
  const run = await page.evaluate(() => {
    const p = window.playground, a = () => p._adaptState;
    p._fakeFrameMs = (step) => (step < 3 ? 30 : 12);
    p._adaptReset();  // from the full view (the real, slow, frames may have moved it)
    const history = [];
    while (a().clock < 40000) {
      const before = a().step;
      p._adapt(0.016);
      if (a().step !== before) history.push({ at: Math.round(a().clock), from: before, to: a().step });
    }
    // Frames in between (not slow, not fast) hold the step where it is.
    p._fakeFrameMs = 21;
    const held = a().changes, heldStep = a().step;
    while (a().clock < 45000) p._adapt(0.016);
    return { history, wait: a().wait, step: a().step, heldChanges: a().changes - held, heldStep };
  });
  const h = run.history;
  // Down to step 3 within the first seconds, never below it.
  assert.deepEqual(h.slice(0, 3).map((c) => c.to), [1, 2, 3], JSON.stringify(h));
  assert.ok(h[2].at < 3000, JSON.stringify(h));
  assert.ok(h.every((c) => c.to >= 2 && c.to <= 3 || c.from < 3), JSON.stringify(h));
  // Then tries of step 2, each undone at once, after 1, 2, 4, 8, 16 s: at most 5 in 37 s
  // (swinging every window would be some 90 changes).
  const tries = h.slice(3).filter((c) => c.to === 2);
  assert.ok(tries.length >= 2 && tries.length <= 5, JSON.stringify(h));
  for (let k = 2; k < tries.length; ++k) assert.ok(tries[k].at - tries[k - 1].at > 1.7 * (tries[k - 1].at - tries[k - 2].at), JSON.stringify(tries));
  assert.ok(run.wait[2] >= 8000, JSON.stringify(run.wait));
  assert.ok(run.step === 3 || run.step === 2, JSON.stringify(run));
  assert.equal(run.heldChanges, 0, JSON.stringify(run));
  // Steps 2 and 3 are [0.85, mesh level 1] and [0.7, mesh level 1].
  const now = await state(page);
  assert.equal(now.meshLevel, 1, JSON.stringify(now));
  assert.equal(now.scale, now.step === 3 ? 0.7 : 0.85, JSON.stringify(now));
  assert.equal(now.meshCells, 63);
});

test('a fixed resolution stays fixed, with the full mesh, however slow the frames', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=128&sponge=8&resolution=0.7', VIEWPORT);
  await page.waitForFunction(() => window.playground.stats().steps > 2);
  await page.evaluate(() => { window.playground._fakeFrameMs = 80; });
  const t0 = await page.evaluate(() => performance.now());
  await page.waitForFunction((t) => performance.now() > t + 3000, t0, { timeout: 60000, polling: 100 });
  const fixed = await state(page);
  assert.equal(fixed.scale, 0.7, JSON.stringify(fixed));
  assert.equal(fixed.step, 0);
  assert.equal(fixed.meshLevel, 0);
  assert.ok(Math.abs(fixed.width - Math.round(fixed.cssWidth * fixed.dpr * 0.7)) <= 1, JSON.stringify(fixed));
  // Back to adaptive (0): the slow frames take it down; fixed again (1): full size, full mesh.
  await page.evaluate(() => window.playground.set({ resolution: 0 }));
  await page.waitForFunction(() => window.playground.stats().adaptStep >= 2, null, { timeout: 60000 });
  await page.evaluate(() => window.playground.set({ resolution: 1 }));
  await page.waitForFunction(() => window.playground.stats().meshLevel === 0, null, { timeout: 20000 });
  const back = await state(page);
  assert.equal(back.scale, 1, JSON.stringify(back));
  assert.equal(back.step, 0);
  // A bad value names the parameter and its range.
  const error = await page.evaluate(() => { try { window.playground.set({ resolution: 2 }); return ''; } catch (e) { return e.message; } });
  assert.match(error, /resolution/);
  assert.match(error, /0.*1/);
  assert.deepEqual(problems(console), []);
});
