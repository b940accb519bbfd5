// Issue 22: the wave lab on backend=gpu in the page (SwiftShader), through a lost and restored
// WebGL context with each snapshot source: the lab's field is uploaded anew, and the water is
// the cpu backend's to the bit (the same lab, the same steps).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// Two point sources (one moving, one on the line source's footprint) and a line source, run
// alone for 20 steps (no field: no texture); then walls, slits, a disc and two media: every
// part of the GPU's lab pass. The same calls on each backend.
function runLab(steps) {
  const p = window.playground;
  p.pause();
  p.reset();
  p.clearLab();  // a change of backend keeps the lab: each run starts from none
  p.source({ x: 0.13, z: -2.71, f: 5, a: 0.02, vx: 0.3 });
  p.source({ x: -4.62, z: 1.23, f: 4, a: 0.015 });
  p.lineSource({ x0: -7.1, z0: -6.2, x1: -2.3, z1: 8.4, f: 4, a: 0.01 });
  p.step(20);
  p.wall({ x0: -6, z0: -8, x1: -1, z1: -3 });
  p.slits({ x0: -9, z0: 3, x1: -1, z1: 3, n: 2, w: 0.8, d: 2.4 });
  p.disc({ x: 6, z: 6, r: 1.2 });
  p.medium({ shape: 'lens', x: 0, z: 5, r: 2, w: 1.5, s: 0.5 });
  p.medium({ shape: 'ramp', x0: 0, z0: 7, x1: 0, z1: 10, s: 0.45 });
  p.step(steps - 20);
}

const browserNotes = (list) => problems(list).filter((m) => !/^WebGL: CONTEXT_LOST_WEBGL/.test(m.text));

for (const source of ['read', 'mirror']) {
  test(`snapshot=${source}: a lab on the gpu backend goes on after a context loss with the cpu's bits`, async () => {
    const { page, console } = await openPage(browser, `?backend=gpu&grid=64&sponge=8&snapshot=${source}`);
    assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
    await page.evaluate(`(${runLab})(60)`);
    await page.evaluate(async () => {
      const canvas = window.playground.canvas, gl = canvas.getContext('webgl2');
      const ext = gl.getExtension('WEBGL_lose_context');
      const event = (type) => new Promise((resolve) => canvas.addEventListener(type, resolve, { once: true }));
      const lost = event('webglcontextlost');
      ext.loseContext();
      await lost;
      // NOTE: Chromium ignores a restore asked for too soon after the loss was delivered.
      await new Promise((resolve) => setTimeout(resolve, 200));
      const restored = event('webglcontextrestored');
      ext.restoreContext();
      await restored;
    });
    const gpu = await page.evaluate(() => {
      const p = window.playground;
      p.step(90);
      return { h: Array.from(p.heights()), s: p.stats() };
    });
    assert.equal(gpu.s.backend, 'gpu');
    assert.equal(gpu.s.steps, 150);
    const cpu = await page.evaluate(`(() => { window.playground.set({ backend: 'cpu' }); (${runLab})(150);
      return Array.from(window.playground.heights()); })()`);
    const a = new Uint32Array(new Float32Array(gpu.h).buffer), b = new Uint32Array(new Float32Array(cpu).buffer);
    let other = 0, peak = 0;
    for (let i = 0; i < b.length; ++i) { other += a[i] !== b[i]; peak = Math.max(peak, Math.abs(cpu[i])); }
    assert.ok(peak > 5e-3, `the sources made waves (peak ${peak} m)`);
    assert.equal(other, 0, `cells of other bits than the cpu's, of ${b.length} (peak ${peak} m)`);
    assert.deepEqual(browserNotes(console), []);
    await page.context().close();
  });
}
