// Issue 11, the frame budget: a frame never waits for the GPU. Every synchronous WebGL call
// (getError, readPixels into memory, finish) is a round trip that waits for all the work queued
// before it: on a software rasteriser a whole frame of it (30-60 ms on SwiftShader), so one
// such call a frame halves the frame rate. Counted here over the running page (the panel, its
// section plot, a shell fired) on both backends; the GPU's read-backs go through pixel-pack
// buffers read at a frame's start (getBufferSubData), a few a second.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// Runs before the page's scripts: counts the calls on every WebGL2 context.
function countGlCalls() {
  const counts = { getError: 0, syncReadPixels: 0, finish: 0, bufferReads: 0, fieldReads: 0 };
  window.__glCalls = counts;
  const proto = WebGL2RenderingContext.prototype;
  const wrap = (name, count) => {
    const real = proto[name];
    proto[name] = function (...args) { count.call(this, args); return real.apply(this, args); };
  };
  wrap('getError', () => { counts.getError++; });
  wrap('finish', () => { counts.finish++; });
  // NOTE: a read of a whole 128 x 128 RGBA float field (its length, the 5th argument, as
  // emscripten passes it) is the snapshot's; the plot's line is a few texels.
  wrap('getBufferSubData', (args) => { counts.bufferReads++; if (args[4] >= 128 * 128 * 16) counts.fieldReads++; });
  // NOTE: a readPixels into a bound pixel-pack buffer is queued, not waited for.
  wrap('readPixels', function () { if (!this.getParameter(this.PIXEL_PACK_BUFFER_BINDING)) counts.syncReadPixels++; });
}

for (const [backend, source] of [['cpu', ''], ['gpu', 'read'], ['gpu', 'mirror']]) {
  test(`${backend}${source ? ', snapshot=' + source : ''}: the running page makes no synchronous GL call in its frames`, async () => {
    const query = `?backend=${backend}&grid=128&resolution=0.5` + (source ? `&snapshot=${source}` : '');
    const { page, console } = await openPage(browser, query, { init: countGlCalls });
    const r = await page.evaluate(() => new Promise((resolve) => {
      const p = window.playground;
      p.fire();
      // NOTE: the first second makes the targets and meshes (their allocations are checked).
      setTimeout(() => {
        const start = Object.assign({}, window.__glCalls), t0 = performance.now();
        let frames = 0;
        const tick = () => {
          if (++frames === 30) p.fire();
          if (frames < 90) { requestAnimationFrame(tick); return; }
          const c = window.__glCalls, seconds = (performance.now() - t0) / 1000;
          const d = Object.fromEntries(Object.keys(c).map((k) => [k, c[k] - start[k]]));
          const m = p.memory();
          resolve({ d, frames, seconds, steps: p.stats().steps, backend: p.stats().backend, snapshots: m.snapshots, source: m.snapshotSource });
        };
        requestAnimationFrame(tick);
      }, 1000);
    }));
    assert.equal(r.backend, backend);
    assert.equal(r.source, source);
    const what = JSON.stringify(r);
    assert.equal(r.d.getError, 0, `getError in the frames: ${what}`);
    assert.equal(r.d.syncReadPixels, 0, `readPixels into memory in the frames: ${what}`);
    assert.equal(r.d.finish, 0, what);
    if (backend === 'cpu') {
      assert.equal(r.d.bufferReads, 0, `the cpu backend reads nothing back: ${what}`);
    } else if (source === 'read') {
      // The section plot's line (5 a second), the context-loss snapshot (2 a second): each
      // read at a frame's start, never more than one a frame on average.
      assert.ok(r.d.fieldReads >= 1, `the snapshot is read back: ${what}`);
      assert.ok(r.d.bufferReads > r.d.fieldReads, `the plot's line is read back: ${what}`);
      assert.ok(r.d.bufferReads <= r.frames, what);
      assert.ok(r.snapshots >= 1, `a snapshot completed: ${what}`);
    } else {
      // With the CPU copy the snapshot and the plot's line come from it: nothing is read back.
      assert.equal(r.d.bufferReads, 0, `the copy's snapshot and line read nothing back: ${what}`);
      assert.ok(r.snapshots >= 1, `a snapshot completed: ${what}`);
    }
    assert.deepEqual(problems(console), []);
    await page.context().close();
  });
}
