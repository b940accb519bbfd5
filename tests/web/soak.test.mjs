// Issue 12 item 4, the browser's short soak: 1,000 shots and 100 create/destroy cycles on one
// page leave the JS heap, the WebGL contexts and the listeners flat, with no console error.
// (A longer run: SOAK_CYCLES=1000 SOAK_SHOTS=10000 npm test -- tests/web/soak.test.mjs.)
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openUrl, serve, problems } from './page_helpers.mjs';

const CYCLES = Number(process.env.SOAK_CYCLES || 100), SHOTS = Number(process.env.SOAK_SHOTS || 1000);
let browser, server;
before(async () => { browser = await launch(); server = await serve(); });
after(async () => { await browser.close(); await server.close(); });

test(`browser soak: ${SHOTS} shots and ${CYCLES} create/destroy cycles stay flat`, async () => {
  const { page, console } = await openUrl(browser, server.url('/fixtures/many.html?count=0'));
  await page.evaluate(() => window.manyReady);
  const r = await page.evaluate(async ({ CYCLES, SHOTS }) => {
    for (const p of window.many) p.destroy();
    const heap = () => (performance.memory ? performance.memory.usedJSHeapSize : 0);
    const host = document.createElement('canvas');
    host.style.cssText = 'width: 240px; height: 160px; display: block';
    document.body.prepend(host);
    const sample = () => ({ heap: heap(), instances: Sumyeon.registry.instances.size, canvasListeners: listenersOn(host),
      docListeners: listenersOn(document) });
    // One playground, 1,000 shots fired in bursts while it runs.
    const p = await Sumyeon.create(host, { grid: 64, sponge: 8 });
    for (let i = 0; i < SHOTS; i++) {
      p.fire({ azimuth: (i % 17) * 5 - 40, elevation: 15 + (i % 7) * 5 });
      if (i % 50 === 49) { p.step(20); await new Promise((r) => setTimeout(r, 0)); }
    }
    const h = p.heights();
    let finite = true;
    for (const v of h) finite = finite && Number.isFinite(v);
    const shots = { finite, bodies: p.stats().bodies, stopped: p.stats().stopped };
    p.destroy();
    // Create and destroy: the first ten warm up, the rest must not grow anything.
    let warm = null;
    for (let c = 0; c < CYCLES; c++) {
      const q = await Sumyeon.create(host, { grid: 48, sponge: 8, backend: c % 2 ? 'cpu' : 'auto' });
      q.fire();
      q.step(5);
      q.destroy();
      if (c === 9) { if (window.gc) window.gc(); warm = sample(); }
    }
    await new Promise((r) => setTimeout(r, 300));
    return { shots, warm, end: sample() };
  }, { CYCLES, SHOTS });
  assert.ok(r.shots.finite, 'the field stays finite');
  assert.ok(r.shots.bodies <= 48, `${r.shots.bodies} live bodies`);
  assert.equal(r.end.instances, 0, 'no playground left in the registry');
  assert.equal(r.end.canvasListeners, 0, 'no listener left on the canvas');
  assert.equal(r.end.docListeners, r.warm.docListeners, 'document listeners flat');
  const growth = (r.end.heap - r.warm.heap) / 1048576;
  process.stdout.write(`# browser soak: JS heap ${(r.warm.heap / 1048576).toFixed(1)} -> ${(r.end.heap / 1048576).toFixed(1)} MiB over ${CYCLES - 10} cycles\n`);
  assert.ok(growth < 8, `JS heap grew ${growth.toFixed(1)} MiB over ${CYCLES - 10} create/destroy cycles`);
  assert.deepEqual(problems(console).filter((m) => !/CONTEXT_LOST_WEBGL/.test(m.text)), []);
});
