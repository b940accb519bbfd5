// Issue 4 item 6 and issue 5's URL options: the page keeps running and says why, in words,
// when a URL value is bad, when there is no WebGL2, and when float render targets are
// missing (32-bit: half float if it works, else the cpu backend).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// Runs in the page before its scripts: hides the named WebGL extensions from every context.
function hideExtensions(names) {
  const proto = WebGL2RenderingContext.prototype;
  const getExtension = proto.getExtension, getSupported = proto.getSupportedExtensions;
  proto.getExtension = function (name) { return names.includes(name) ? null : getExtension.call(this, name); };
  proto.getSupportedExtensions = function () { return (getSupported.call(this) || []).filter((n) => !names.includes(n)); };
}

test('bad URL values: a visible message names the parameter and its range, defaults are used', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=3&dp=abc&kernel=8');
  const text = await page.textContent('#messages');
  assert.match(text, /grid: '3' is out of range \[8, 4096\]/);
  assert.match(text, /dp: 'abc' is not a decimal number; range \[0, 1\]/);
  const r = await page.evaluate(() => ({ g: window.playground.get(), s: window.playground.stats() }));
  assert.equal(r.g.grid, 256, 'grid keeps its default');
  assert.equal(r.g.dp, 0.99, 'dp keeps its default');
  assert.equal(r.s.backend, 'cpu', 'the good values still apply');
  await page.waitForFunction(() => window.playground.stats().steps > 10);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('no WebGL2: the page says so where the canvas would be and the water still runs', async () => {
  const init = () => {
    const getContext = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, attrs) {
      return type === 'webgl2' ? null : getContext.call(this, type, attrs);
    };
  };
  const { page, console } = await openPage(browser, '?grid=64&sponge=8', { init });
  const note = page.locator('.stage .sumyeon-message');
  assert.ok(await note.isVisible());
  assert.match(await note.textContent(), /no WebGL2/);
  assert.equal(await page.locator('#view').isVisible(), false);
  await page.evaluate(() => window.playground.drop({ x: 0, z: 0, radius: 0.4 }));
  await page.waitForFunction(() => window.playground.stats().steps > 90);
  const r = await page.evaluate(() => ({ s: window.playground.stats(), peak: Math.max(...window.playground.heights().map(Math.abs)) }));
  assert.equal(r.s.backend, 'cpu');
  assert.match(r.s.reason, /no WebGL2/);
  assert.ok(r.peak > 1e-3, `the water runs (peak ${r.peak} m)`);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

// Issue 11: on a software rasteriser the GPU path's fragment passes run on the page's own CPU
// cores, far slower than the WASM core: `auto` takes the cpu backend there and says why.
test('auto takes the cpu core on a software rasteriser, with the reason; backend=gpu still runs the GPU path', async () => {
  const { page, console } = await openPage(browser, '?grid=64&sponge=8');
  const r = await page.evaluate(() => {
    const p = window.playground, auto = p.stats();
    p.set({ backend: 'gpu' });
    const gpu = p.stats();
    p.pause();
    p.drop({ x: 0, z: 0, radius: 0.4 });
    p.step(60);
    const peak = Math.max(...p.heights().map(Math.abs));
    p.set({ backend: 'auto' });
    return { auto, gpu, peak, again: p.stats() };
  });
  const software = /SwiftShader|llvmpipe|softpipe/i.test(r.auto.renderer);
  assert.ok(r.auto.renderer.length > 0, 'the renderer is named');
  assert.equal(r.auto.backend, software ? 'cpu' : 'gpu', `${r.auto.renderer}: ${r.auto.reason}`);
  if (software) assert.match(r.auto.reason, /software rasteriser.*backend=gpu/);
  assert.equal(r.gpu.backend, 'gpu', r.gpu.reason);
  assert.match(r.gpu.reason, /asked for/);
  assert.ok(r.peak > 1e-3, `the GPU water runs (peak ${r.peak} m)`);
  assert.equal(r.again.backend, r.auto.backend, 'auto again: the same choice');
  await page.waitForFunction((b) => new RegExp('^' + b + ' ', 'mi').test(document.getElementById('readouts').textContent), r.again.backend);
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('no 32-bit float targets: half float where it works, the reason shown', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8', { init: [hideExtensions, ['EXT_color_buffer_float']] });
  const r = await page.evaluate(() => ({
    s: window.playground.stats(),
    halfOffered: document.createElement('canvas').getContext('webgl2').getSupportedExtensions().includes('EXT_color_buffer_half_float'),
  }));
  if (r.halfOffered) {
    assert.equal(r.s.backend, 'gpu-half');
    assert.match(r.s.reason, /half float/);
  } else {
    assert.equal(r.s.backend, 'cpu');
    assert.match(r.s.reason, /no float render targets/);
  }
  await page.evaluate(() => { window.playground.pause(); window.playground.drop({ x: 0, z: 0, radius: 0.4 }); window.playground.step(90); });
  const peak = await page.evaluate(() => Math.max(...window.playground.heights().map(Math.abs)));
  assert.ok(peak > 1e-3 && Number.isFinite(peak), `the water runs (peak ${peak} m)`);
  assert.match(await page.textContent('#readouts'), new RegExp(r.s.backend, 'i'));
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('no float targets at all: the cpu backend, with the reason in the readouts', async () => {
  const hidden = ['EXT_color_buffer_float', 'EXT_color_buffer_half_float'];
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8', { init: [hideExtensions, hidden] });
  const s = await page.evaluate(() => window.playground.stats());
  assert.equal(s.backend, 'cpu');
  assert.match(s.reason, /no float render targets/);
  await page.waitForFunction(() => /no float render targets/.test(document.getElementById('readouts').textContent));
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

// Issue 12 item 6: GPU failures are visible and the page recovers.
test('a grid whose GPU targets cannot be allocated falls back to the cpu with the reason, and back at a grid that fits', async () => {
  // Float textures wider than 200 texels get no storage: their framebuffers are incomplete.
  const init = () => {
    const real = WebGL2RenderingContext.prototype.texImage2D;
    WebGL2RenderingContext.prototype.texImage2D = function (...args) {
      if (args.length >= 9 && args[3] > 200 && args[7] === this.FLOAT) return undefined;
      return real.apply(this, args);
    };
  };
  const { page, console } = await openPage(browser, '?backend=gpu&grid=128&sponge=8', { init });
  assert.equal(await page.evaluate(() => window.playground.stats().backend), 'gpu');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    p.set({ grid: 256 });
    const s = p.stats();
    p.drop({ x: 0, z: 0, radius: 0.4 });
    p.step(90);
    const h = p.heights();
    let peak = 0;
    for (const v of h) peak = Math.max(peak, Math.abs(v));
    p.set({ grid: 128 });
    const back = p.stats();
    p.drop({ x: 0, z: 0, radius: 0.4 });
    p.step(90);
    let peak2 = 0;
    for (const v of p.heights()) peak2 = Math.max(peak2, Math.abs(v));
    return { s, n: h.length, peak, back, peak2 };
  });
  assert.equal(r.s.backend, 'cpu');
  assert.match(r.s.reason, /GPU water failed at grid 256/);
  assert.equal(r.n, 256 * 256);
  assert.ok(r.peak > 1e-3, `the water runs on the cpu (peak ${r.peak})`);
  assert.equal(r.back.backend, 'gpu', r.back.reason);
  assert.ok(r.peak2 > 1e-3, `and on the gpu again (peak ${r.peak2})`);
  await page.waitForFunction(() => /gpu/.test(document.getElementById('readouts').textContent));
  assert.deepEqual(problems(console), []);
  await page.context().close();
});

test('while the context is lost: a new grid shows at once, a backend toggled off and on again comes back', async () => {
  const { page, console } = await openPage(browser, '?backend=gpu&grid=64&sponge=8');
  const r = await page.evaluate(async () => {
    const p = window.playground, canvas = p.canvas, gl = canvas.getContext('webgl2');
    const ext = gl.getExtension('WEBGL_lose_context');
    const event = (type) => new Promise((resolve) => canvas.addEventListener(type, resolve, { once: true }));
    const lost = event('webglcontextlost');
    ext.loseContext();
    await lost;
    p.set({ grid: 96 });
    const during = p.heights().length;
    p.set({ backend: 'cpu' });
    p.set({ backend: 'gpu' });
    const restored = event('webglcontextrestored');
    await new Promise((resolve) => setTimeout(resolve, 200));
    try { ext.restoreContext(); } catch (e) { /* the playground may have asked already */ }
    await restored;
    await new Promise((resolve) => setTimeout(resolve, 200));
    p.pause();
    p.drop({ x: 0, z: 0, radius: 0.4 });
    p.step(90);
    let peak = 0;
    for (const v of p.heights()) peak = Math.max(peak, Math.abs(v));
    return { during, after: p.stats(), n: p.heights().length, peak };
  });
  assert.equal(r.during, 96 * 96, 'heights() has the new size while lost');
  assert.equal(r.after.grid, 96);
  assert.equal(r.after.backend, 'gpu', r.after.reason);
  assert.equal(r.n, 96 * 96);
  assert.ok(r.peak > 1e-3, `the water runs (peak ${r.peak})`);
  assert.deepEqual(problems(console).filter((m) => !/CONTEXT_LOST_WEBGL/.test(m.text)), []);
  await page.context().close();
});
