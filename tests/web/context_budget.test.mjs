// Issue 23: the page-wide WebGL context budget (CONTEXT_BUDGET in web/sumyeon_values.js, 12; web/README.md,
// "Browsers keep a few WebGL contexts a page"): more playgrounds than that, all in view, keep
// at most 12 live contexts; each one left without says so (stats().context 'waiting' and its
// contextNote), and takes a context once another playground gives one back.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openUrl, serve, problems, closeLeftovers } from './page_helpers.mjs';

let browser, server;
before(async () => { browser = await launch(); server = await serve(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); await server.close(); });

const BUDGET = 12;
// The playgrounds' states and the live (not lost) WebGL contexts of their canvases.
const census = (page) => page.evaluate(() => window.many.map((p) => {
  const gl = p.canvas.getContext('webgl2');
  return { context: p.stats().context, note: p.stats().contextNote, live: !!gl && !gl.isContextLost() };
}));

test('thirteen playgrounds all in view: at most 12 live WebGL contexts, the others say they wait', async () => {
  const { page, console } = await openUrl(browser, server.url('/fixtures/many.html?count=0'), { viewport: { width: 800, height: 600 } });
  assert.equal(await page.evaluate(() => window.manyReady), 0);
  assert.equal(await page.evaluate(() => Sumyeon.registry.budget), BUDGET);
  await page.evaluate(async () => {
    for (let i = 0; i < 13; i++) {
      const c = document.createElement('canvas');
      c.style.cssText = 'display: inline-block; width: 90px; height: 60px; margin: 2px';
      document.getElementById('list').appendChild(c);
      window.many.push(await Sumyeon.create(c, { grid: 16, sponge: 2, backend: 'cpu' }));
    }
  });
  const until = (fn, arg) => page.waitForFunction(fn, arg, { timeout: 8000 }).then(() => true, () => false);
  await until(() => window.many.filter((p) => p.stats().context === 'waiting').length >= 1);
  const r = await census(page);
  const running = r.filter((s) => s.context === 'running').length;
  const live = r.filter((s) => s.live).length;
  assert.ok(live <= BUDGET, `${live} live WebGL contexts (budget ${BUDGET}): ${r.map((s) => s.context).join(' ')}`);
  assert.equal(running, BUDGET, `${running} running: ${r.map((s) => s.context).join(' ')}`);
  const waiting = r.filter((s) => s.context === 'waiting');
  assert.equal(waiting.length, 13 - BUDGET, r.map((s) => s.context).join(' '));
  for (const s of waiting) assert.match(s.note, /waiting for a WebGL context: 12 playgrounds on this page hold one/);
  assert.ok(!r.some((s) => s.context === 'lost'), 'none lost: the browser dropped no context');
  // One destroyed: a waiting one takes its context.
  await page.evaluate(() => { window.many.shift().destroy(); });
  assert.ok(await until(() => window.many.filter((p) => p.stats().context === 'running').length === 12),
    (await census(page)).map((s) => s.context).join(' '));
  const after = await census(page);
  assert.ok(after.filter((s) => s.live).length <= BUDGET);
  assert.equal(after.filter((s) => s.context === 'waiting').length, 0);
  assert.deepEqual(problems(console).filter((m) => !/CONTEXT_LOST_WEBGL/.test(m.text)), []);
});

// NOTE: which playground gives its context back is decided in one task (makeRoom, when another
// is seen and the page is at its budget), so the test sets the playgrounds' last-seen times
// (_seenAt) and, in the same task, moves them out of view and shows the waiting one; a frame
// later they would all give their contexts back for being out of view anyway.
test('at the budget, the playground seen longest ago gives its context back, and only it', async () => {
  for (const oldest of [7, 0, 11]) {
    const { page, console } = await openUrl(browser, server.url('/fixtures/many.html?count=0'), { viewport: { width: 800, height: 600 } });
    await page.evaluate(async () => {
      const box = document.createElement('div');
      box.id = 'box';
      document.getElementById('list').appendChild(box);
      for (let i = 0; i < 13; i++) {
        const c = document.createElement('canvas');
        c.style.cssText = 'display: inline-block; width: 90px; height: 60px; margin: 2px';
        (i < 12 ? box : document.body).appendChild(c);
        window.many.push(await Sumyeon.create(c, { grid: 16, sponge: 2, backend: 'cpu' }));
      }
    });
    await page.waitForFunction(() => window.many[12].stats().context === 'waiting', null, { timeout: 30000 });
    const r = await page.evaluate((oldest) => {
      const ps = window.many.slice(0, 12), last = window.many[12], now = performance.now();
      // Seen in a shuffled order, `oldest` longest ago.
      ps.forEach((p, i) => { p._seenAt = now - 1000 + ((i * 5 + 3) % 12) * 10; });
      ps[oldest]._seenAt = now - 5000;
      document.getElementById('box').style.transform = 'translateY(-5000px)';  // all twelve out of view, still running
      last._resume();
      return window.many.map((p) => p.stats().context);
    }, oldest);
    assert.equal(r[12], 'running', 'the one now seen takes a context: ' + r.join(' '));
    assert.equal(r[oldest], 'suspended', `playground ${oldest}, seen longest ago, gives its context back: ${r.join(' ')}`);
    assert.equal(r.filter((s) => s === 'running').length, 12, 'only one gives its context back: ' + r.join(' '));
    assert.deepEqual(problems(console).filter((m) => !/CONTEXT_LOST_WEBGL/.test(m.text)), []);
    await page.context().close();
  }
});
