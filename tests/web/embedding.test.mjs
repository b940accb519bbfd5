// Issue 9: Sumyeon as a guest on someone else's page. Playgrounds that own their canvas,
// listeners, loop and memory; keys only for the focused playground; many playgrounds and
// copies of the scripts on one page; the iframe player's postMessage protocol across two
// origins; the strict Content-Security-Policy; share links; the auto-mount and module
// entries; the lecture page from file://. No console error anywhere.
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { launch, openPage, openUrl, serve, problems, closeLeftovers, webDir } from './page_helpers.mjs';

let browser, server, other, strict;
before(async () => {
  browser = await launch();
  server = await serve();
  other = await serve();   // a second origin: another port
  strict = await serve({ csp: true });
});
afterEach(closeLeftovers);
after(async () => { await browser.close(); await server.close(); await other.close(); await strict.close(); });

const steps = (page, name) => page.evaluate((n) => window[n].stats().steps, name);
const bodies = (page, name) => page.evaluate((n) => window[n].stats().bodies, name);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// NOTE: a state the page reaches in its own time (a context taken, a frame drawn) is waited
// for, up to `ms`, rather than expected after a fixed sleep: CI's software rasteriser under
// load may take 400 ms a frame. The assertion that follows says what was not reached.
const until = (page, fn, arg, ms = 8000) =>
  page.waitForFunction(fn, arg, { timeout: ms }).then(() => true, () => false);

test('a host page: keys go to editors and to the focused playground only; destroy leaves the other running', async () => {
  const { page, console } = await openUrl(browser, server.url('/fixtures/host.html'));
  await page.evaluate(() => window.hostReady);
  // Space types in a textarea, a contenteditable and a shadow-DOM input; nothing fires.
  await page.focus('#ta');
  await page.keyboard.type('a b');
  await page.click('#ce');
  await page.keyboard.press('End');
  await page.keyboard.type(' c');
  await page.evaluate(() => window.shadowInput.focus());
  await page.keyboard.type('d e');
  const typed = await page.evaluate(() => ({ ta: document.getElementById('ta').value,
    ce: document.getElementById('ce').textContent, si: window.shadowInput.value }));
  assert.deepEqual(typed, { ta: 'a b', ce: 'note c', si: 'd e' });
  assert.equal(await bodies(page, 'A') + await bodies(page, 'B'), 0, 'Space in an editor fires nothing');
  // Space on the page scrolls it, as a page expects.
  // NOTE: the shadow-DOM input keeps its focus when only its host (document.activeElement) is blurred.
  await page.evaluate(() => { window.shadowInput.blur(); document.activeElement.blur(); window.scrollTo(0, 0); });
  await page.evaluate(() => {
    window.spaceSeen = [];  // window's bubbling listener runs last: did anything take the key?
    window.spaceListener = (e) => { if (e.code === 'Space') window.spaceSeen.push(e.defaultPrevented); };
    window.addEventListener('keydown', window.spaceListener);
  });
  await page.click('p');  // plain text: the focus is the document's, nothing else takes the key
  // NOTE: the scroll is Chromium's (animated, on the compositor); a CI run under load once saw
  // no scroll within 5 s of one press. The page's part is to leave the key alone: checked on
  // every press. Chromium's part gets up to three presses.
  let scrolled = false;
  for (let press = 0; press < 3 && !scrolled; press++) {
    await page.keyboard.press('Space');
    scrolled = await page.waitForFunction(() => window.scrollY > 0, null, { timeout: 4000 }).then(() => true, () => false);
  }
  const seen = await page.evaluate(() => { window.removeEventListener('keydown', window.spaceListener); return window.spaceSeen; });
  assert.ok(seen.length >= 1, 'the Space key reached the page');
  assert.deepEqual(seen, seen.map(() => false), 'nothing on the page prevents Space outside the playgrounds');
  assert.ok(scrolled, 'Space on the page scrolls it');
  assert.equal(await bodies(page, 'A') + await bodies(page, 'B'), 0);
  // NOTE: the key's scroll animation goes on after the first scrolled frame, and a scrollTo()
  // during it may be overtaken (seen: the page at 325-417 px afterwards, the views paused).
  // Wait until the page stands still, then go back to the top and see it stay there.
  const settle = () => page.evaluate(async () => {
    for (let i = 0, y = -1; i < 60 && y !== window.scrollY; i++) {
      y = window.scrollY;
      await new Promise((r) => setTimeout(r, 150));
    }
    return window.scrollY;
  });
  await settle();
  await page.evaluate(() => window.scrollTo(0, 0));
  assert.equal(await settle(), 0, 'back at the top');
  // (scrolled away, the playgrounds paused; back in view they take their contexts again)
  await page.waitForFunction(() => ['A', 'B', 'S'].every((n) => window[n].stats().context === 'running'));
  // The focused playground takes Space (and keeps the page from scrolling); the other does not.
  await page.focus('#a');
  const ring = await page.evaluate(() => getComputedStyle(document.getElementById('a')).outlineStyle);
  assert.notEqual(ring, 'none', 'the focused view shows a focus ring');
  await page.keyboard.press('Space');
  assert.equal(await bodies(page, 'A'), 1);
  assert.equal(await bodies(page, 'B'), 0);
  assert.equal(await page.evaluate(() => window.scrollY), 0);
  // A held key fires at most a few shells a second (40 key repeats in about half a second).
  await sleep(300);
  await page.focus('#a');
  const t0 = Date.now();
  for (let i = 0; i < 40; i++) await page.keyboard.down('Space');
  await page.keyboard.up('Space');
  const held = (await bodies(page, 'A')) - 1, seconds = (Date.now() - t0) / 1000;
  assert.ok(held >= 1 && held <= Math.ceil(seconds * 4) + 1, `${held} shells in ${seconds.toFixed(2)} s of a held key`);
  // Two panels on one page: no id twice.
  const dup = await page.evaluate(() => {
    const ids = [...document.querySelectorAll('[id]')].map((e) => e.id);
    return ids.filter((id, i) => ids.indexOf(id) !== i);
  });
  assert.deepEqual(dup, []);
  // The shadow-DOM playground draws into its own canvas.
  // NOTE: waits for the next frames rather than a fixed time: three canvases on a software
  // rasteriser at full scale (before the adaptive resolution settles) may take 400 ms a frame.
  const runs = (name, from) => page.waitForFunction(({ name, from }) => window[name].stats().steps > from,
    { name, from }, { timeout: 5000 }).then(() => true, () => false);
  const s0 = await steps(page, 'S');
  assert.ok(await runs('S', s0), 'the shadow-DOM playground runs');
  // destroy() A: its listeners and loop are gone, B goes on.
  const before = await page.evaluate(() => ({ canvas: listenersOn(document.getElementById('a')), doc: listenersOn(document) }));
  assert.ok(before.canvas >= 5, `A listens on its canvas (${before.canvas})`);
  await page.evaluate(() => { window.panelA.destroy(); window.A.destroy(); });
  const afterA = await page.evaluate(() => ({ canvas: listenersOn(document.getElementById('a')), doc: listenersOn(document) }));
  assert.equal(afterA.canvas, 0, 'no listener left on the destroyed canvas');
  assert.equal(afterA.doc, before.doc - 1, 'its one document listener (visibilitychange) is gone');
  assert.match(await page.evaluate(() => { try { window.A.stats(); return ''; } catch (e) { return e.message; } }), /destroyed/);
  const b0 = await steps(page, 'B');
  assert.ok(await runs('B', b0), 'B runs on');
  // All of them destroyed: no frame loop left, every listener the playgrounds added is gone.
  await page.evaluate(() => { window.panelB.destroy(); window.B.destroy(); window.S.destroy(); });
  const r0 = await page.evaluate(() => window.rafCalls);
  await sleep(500);
  assert.equal(await page.evaluate(() => window.rafCalls), r0, 'no requestAnimationFrame after destroy');
  // NOTE: Playwright's own click checks add capture-phase listeners to window; not counted.
  const ours = await page.evaluate(() => listenerTypes(window).concat(listenerTypes(document))
    .filter((t) => !t.startsWith('__playwright') && !/\|1 /.test(t)));
  assert.deepEqual(ours, [], 'no listener left on window or document');
  assert.deepEqual(problems(console), []);
});

test('create(): a second playground on a canvas is refused; a failed create leaves nothing; values are converted in JS', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=32&sponge=4');
  const r = await page.evaluate(async () => {
    const out = {};
    try { await Sumyeon.create(document.getElementById('view')); } catch (e) { out.twice = e.message; }
    const host = document.createElement('div');
    document.body.appendChild(host);
    const count = Sumyeon.registry.instances.size;
    try { await Sumyeon.create(host, { grid: 32, sponge: 4, view: { wireframe: true } }); } catch (e) { out.badView = e.message; }
    try { await Sumyeon.create(host, { grid: 32, sponge: 4, dp: 7 }); } catch (e) { out.badDp = e.message; }
    out.left = { canvases: host.querySelectorAll('canvas').length, instances: Sumyeon.registry.instances.size - count };
    const p = window.playground;
    // A getter that throws, ten thousand times: the core's stack must not leak.
    const evil = { get dp() { throw new Error('boom'); } };
    let thrown = 0;
    for (let i = 0; i < 10000; i++) { try { p.set(evil); } catch (e) { thrown++; } }
    const tricky = { toString() { throw new Error('no'); } };
    for (let i = 0; i < 2000; i++) { try { p.set({ dp: tricky }); } catch (e) { thrown++; } }
    out.thrown = thrown;
    p.set({ dp: 0.5 });
    out.after = p.get().dp;
    for (const [name, v] of [['bigint', 64n], ['array', [64]], ['object', {}], ['bool', true]]) {
      try { p.set({ grid: v }); } catch (e) { out[name] = { type: e.name, message: e.message }; }
    }
    return out;
  });
  assert.match(r.twice, /already has a playground/);
  assert.match(r.badView, /view: 'wireframe'/);
  assert.match(r.badDp, /dp/);
  assert.deepEqual(r.left, { canvases: 0, instances: 0 });
  assert.equal(r.thrown, 12000);
  assert.equal(r.after, 0.5, 'the core still answers after 12,000 refused conversions');
  // The core's one format (issue 21: checked once, in the core): what was given, the range.
  assert.equal(r.bigint.message, 'grid: a bigint (64n) is not a number; range [8, 4096] vertices (an integer)');
  assert.equal(r.array.message, "grid: an array ('[64]') is not a number; range [8, 4096] vertices (an integer)");
  assert.equal(r.bool.message, "grid: a boolean ('true') is not a number; range [8, 4096] vertices (an integer)");
  assert.deepEqual(problems(console), []);
});

test('explicit options win over the URL; the query is checked independently of its key order', async () => {
  const { page, console } = await openPage(browser, '?backend=cpu');
  const r = await page.evaluate(async () => {
    const make = async (options) => {
      const host = document.createElement('div');
      document.body.appendChild(host);
      const p = await Sumyeon.create(host, options);
      const v = p.get(), m = p.messages.slice();
      p.destroy();
      host.remove();
      return { grid: v.grid, sponge: v.sponge, dp: v.dp, messages: m };
    };
    return {
      a: await make({ query: '?grid=32&sponge=8', backend: 'cpu' }),
      b: await make({ query: '?sponge=8&grid=32', backend: 'cpu' }),
      c: await make({ query: '?grid=64&dp=0.5', grid: 40, sponge: 8, backend: 'cpu' }),
      d: await make({ query: '?grid=abc&sponge=8&dp=3', backend: 'cpu' }),
      e: await make({ query: '?grid=16&sponge=16', backend: 'cpu' }),
    };
  });
  assert.deepEqual([r.a.grid, r.a.sponge, r.a.messages], [32, 8, []]);
  assert.deepEqual([r.b.grid, r.b.sponge, r.b.messages], [32, 8, []]);
  assert.equal(r.c.grid, 40, 'the page set grid; the URL does not change it');
  assert.equal(r.c.dp, 0.5, 'the URL still sets what the page left open');
  assert.match(r.c.messages.join(), /grid is set by the page/);
  assert.deepEqual([r.d.grid, r.d.sponge, r.d.dp], [256, 8, 0.99]);
  assert.equal(r.d.messages.length, 2);
  assert.ok(r.d.messages.some((m) => /grid: 'abc'/.test(m)) && r.d.messages.some((m) => /dp: '3'/.test(m)));
  // grid 16 with sponge 16 cannot both hold: dropped in the table's order, the same either way.
  assert.deepEqual([r.e.grid, r.e.sponge], [256, 16]);
  assert.deepEqual(problems(console), []);
});

test('live bodies are capped: 200,000 fire() calls keep a step fast', async () => {
  const { page, console } = await openPage(browser, '?grid=64&sponge=8');
  const r = await page.evaluate(() => {
    const p = window.playground;
    p.pause();
    for (let i = 0; i < 200000; i++) p.fire();
    const t = performance.now();
    p.step(1);
    return { ms: performance.now() - t, bodies: p.stats().bodies, backend: p.stats().backend };
  });
  assert.ok(r.bodies <= 48, `${r.bodies} live bodies`);
  assert.ok(r.ms < 1000, `one step with the cap full took ${r.ms.toFixed(1)} ms on ${r.backend}`);
  assert.deepEqual(problems(console), []);
});

test('two copies of the scripts on one page: each playground draws into its own canvas', async () => {
  const { page, console } = await openUrl(browser, server.url('/fixtures/copies.html'));
  assert.equal(await page.evaluate(() => window.copiesReady), true, 'two distinct copies of the API');
  await page.evaluate(() => { window.P1.dent({ x: 0, z: 0, depth: 0.3, radius: 1.5 }); window.P2.fire(); });
  await until(page, () => window.P1.stats().drawMs > 0 && window.P2.stats().drawMs > 0);
  const r = await page.evaluate(() => [window.P1.stats(), window.P2.stats()]);
  assert.deepEqual([r[0].grid, r[1].grid], [64, 48]);
  assert.ok(r[0].drawMs > 0 && r[1].drawMs > 0, 'both draw');
  // Each canvas shows a drawn scene (many colours), not a blank one.
  for (const id of ['#one', '#two']) {
    const shot = await page.locator(id).screenshot();
    assert.ok(shot.length > 8000, `${id} is drawn (${shot.length} bytes of PNG)`);
  }
  assert.deepEqual(problems(console), []);
});

test('twenty playgrounds: the visible ones draw, the others pause with a still, none frozen for good', async () => {
  const { page, console } = await openUrl(browser, server.url('/fixtures/many.html'), { viewport: { width: 800, height: 700 } });
  assert.equal(await page.evaluate(() => window.manyReady), 20);
  await until(page, () => window.many.every((p, k) => p.stats().context === (k < 3 ? 'running' : k >= 6 ? 'suspended' : p.stats().context))
    && document.querySelectorAll('canvas.sumyeon-still').length >= 14);
  const states = () => page.evaluate(() => window.many.map((p) => p.stats().context));
  const top = await states();
  assert.ok(top.slice(0, 3).every((s) => s === 'running'), `top: ${top.join(' ')}`);
  assert.ok(top.slice(6).every((s) => s === 'suspended'), `below the fold: ${top.join(' ')}`);
  assert.ok(await page.evaluate(() => document.querySelectorAll('canvas.sumyeon-still').length) >= 14, 'stills stand in');
  // NOTE: waits for frames rather than a fixed time (a loaded machine's software rasteriser).
  const advances = (k, from) => page.waitForFunction(({ k, from }) => window.many[k].stats().steps > from,
    { k, from }, { timeout: 5000 }).then(() => true, () => false);
  const s0 = await page.evaluate(() => window.many.map((p) => p.stats().steps));
  const visibleRuns = await advances(0, s0[0]);
  await sleep(500);
  const s1 = await page.evaluate(() => window.many.map((p) => p.stats().steps));
  assert.ok(visibleRuns, 'a visible one runs');
  assert.equal(s1[19], s0[19], 'a hidden one is paused');
  // Scrolled to the end: the last ones take a context and run; none stays lost.
  await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
  await until(page, () => window.many.slice(17).every((p) => p.stats().context === 'running'));
  const bottom = await states();
  assert.ok(bottom.slice(17).every((s) => s === 'running'), `bottom: ${bottom.join(' ')}`);
  assert.ok(!bottom.includes('lost'), bottom.join(' '));
  const b0 = await page.evaluate(() => window.many[19].stats().steps);
  assert.ok(await advances(19, b0), 'the last one runs now');
  // Back to the top: the first ones come back.
  await page.evaluate(() => window.scrollTo(0, 0));
  await until(page, () => window.many.slice(0, 3).every((p) => p.stats().context === 'running'));
  assert.ok((await states()).slice(0, 3).every((s) => s === 'running'));
  const held = await page.evaluate(() => window.many.filter((p) => p.stats().context === 'running').length);
  assert.ok(held <= 12, `${held} contexts held`);
  assert.deepEqual(problems(console).filter((m) => !/CONTEXT_LOST_WEBGL/.test(m.text)), []);
});

test('the iframe player obeys postMessage from an allowed origin only, replying to it alone', async () => {
  const embed = other.url('/embed.html?grid=64&sponge=8&backend=cpu&allowOrigins=' + encodeURIComponent(server.origin));
  const host = server.url('/fixtures/iframe_host.html?embed=' + encodeURIComponent(embed));
  const { page, console } = await openUrl(browser, host);
  await page.waitForFunction(() => window.received.some((m) => m.data && m.data.event === 'ready'), null, { timeout: 30000 });
  const ready = await page.evaluate(() => window.received.find((m) => m.data.event === 'ready'));
  assert.equal(ready.origin, other.origin);
  assert.equal(ready.data.protocol, 1);
  const call = (type, args, id) => page.evaluate(async ({ type, args, id }) => {
    window.send({ type, id, args });
    for (let i = 0; i < 100; i++) {
      const m = window.received.find((x) => x.data.type === 'sumyeon:result' && x.data.id === id);
      if (m) return m.data;
      await new Promise((r) => setTimeout(r, 30));
    }
    return null;
  }, { type, args, id });
  const set = await call('sumyeon:set', [{ dp: 0.9, af: -0.3 }], 1);
  assert.deepEqual([set.ok, set.protocol], [true, 1]);
  const got = await call('sumyeon:get', [], 2);
  assert.deepEqual([got.value.dp, got.value.af], [0.9, -0.3]);
  const bad = await call('sumyeon:set', [{ dp: 5 }], 3);
  assert.equal(bad.ok, false);
  assert.match(bad.error, /dp.*\[0, 1\]/);
  assert.equal((await call('sumyeon:pause', [], 4)).ok, true);
  assert.equal((await call('sumyeon:fire', [], 5)).ok, true);
  assert.equal((await call('sumyeon:step', [120], 6)).ok, true);
  const stats = await call('sumyeon:stats', [], 7);
  assert.equal(stats.value.impacts, 1, 'the shell fired through the protocol hit the water');
  assert.ok(stats.value.steps >= 120);
  await page.waitForFunction(() => window.received.some((m) => m.data.event === 'impact'), null, { timeout: 10000 });
  assert.equal((await call('sumyeon:nonsense', [], 8)), null, 'an unknown call is ignored');
  // The same player, messages from an origin not in allowOrigins: ignored, no reply.
  const stranger = other.url('/fixtures/iframe_host.html?embed=' + encodeURIComponent(embed));
  const s = await openUrl(browser, stranger);
  await sleep(2500);
  const r = await s.page.evaluate(async () => {
    window.send({ type: 'sumyeon:fire', id: 1, args: [] });
    window.send({ type: 'sumyeon:stats', id: 2, args: [] });
    await new Promise((r) => setTimeout(r, 1500));
    const frame = document.getElementById('player').contentWindow;
    return { received: window.received.length, bodies: frame.playground ? frame.playground.stats().bodies : -1 };
  });
  assert.deepEqual(r, { received: 0, bodies: 0 }, 'nothing is sent to, nor done for, another origin');
  assert.deepEqual(problems(console), []);
  assert.deepEqual(problems(s.console), []);
});

test('the strict Content-Security-Policy: the playground, the player and the lecture page run without errors', async () => {
  for (const p of ['/index.html?grid=64&sponge=8', '/embed.html?grid=64&sponge=8&panel=full', '/lecture.html']) {
    const { page, console } = await openUrl(browser, strict.url(p));
    if (p.startsWith('/lecture')) {
      await page.waitForFunction(() => window.lecture && window.lecture.readyMs !== undefined, null, { timeout: 120000 });
      const bad = await page.evaluate(() => window.lecture.figures.filter((f) => f.error || !f.numbers.every((n) => n.ok)).map((f) => f.id));
      assert.deepEqual(bad, [], p);
    } else {
      await page.waitForFunction(() => window.playground || window.playgroundError, null, { timeout: 30000 });
      const r = await page.evaluate(async () => {
        const pg = window.playground;
        pg.pause();
        pg.drop({ x: 0, z: 0, radius: 0.4 });
        pg.step(80);
        await new Promise((r) => setTimeout(r, 300));
        return { error: window.playgroundError, peak: Math.max(...pg.heights().map(Math.abs)), stats: pg.stats() };
      });
      assert.equal(r.error, undefined, p);
      assert.ok(r.peak > 1e-3, `${p}: the water moves (${r.peak}; ${JSON.stringify(r.stats)})`);
    }
    assert.deepEqual(problems(console), [], p);
    await page.context().close();
  }
});

test('share: the link restores the setup and the camera; the embed snippet; PNG and a WebM clip', async () => {
  const { page, console } = await openUrl(browser, server.url('/index.html?backend=cpu&grid=64'));
  await page.waitForFunction(() => window.playground);
  const r = await page.evaluate(async () => {
    const p = window.playground;
    p.set({ dp: 0.9, af: -0.3, kernel: 4, boundary: 'reflect', elevation: 40, afForm: 'offset' });
    p.setCamera({ yaw: 120, pitch: 50, distance: 14 });
    const png = await p.savePNG();
    const rec = p.record({ seconds: 1.5 });
    const clip = await rec.done;
    return { link: p.shareLink(), snippet: p.embedSnippet(), values: p.get(), camera: p.camera(),
      png: { type: png.type, size: png.size }, clip: { type: clip.type, size: clip.size } };
  });
  assert.match(r.snippet, /^<iframe src="[^"]*embed\.html\?[^"]*dp=0\.9[^"]*" title="[^"]+" width="800" height="500" class="sumyeon-frame" loading="lazy" allow="fullscreen"/);
  assert.doesNotMatch(r.snippet, /style=/, 'no inline style: a strict style-src refuses it');
  assert.equal(r.png.type, 'image/png');
  assert.ok(r.png.size > 2000, `PNG ${r.png.size} bytes`);
  assert.equal(r.clip.type, 'video/webm');
  assert.ok(r.clip.size > 1000, `clip ${r.clip.size} bytes`);
  const again = await openUrl(browser, r.link);
  await again.page.waitForFunction(() => window.playground);
  const back = await again.page.evaluate(() => ({ values: window.playground.get(), camera: window.playground.camera() }));
  assert.deepEqual(back.values, r.values);
  for (const k of ['yaw', 'pitch', 'distance']) assert.ok(Math.abs(back.camera[k] - r.camera[k]) < 0.01, k);
  assert.deepEqual(problems(console), []);
  assert.deepEqual(problems(again.console), []);
});

test('auto-mount, the ES module entry, click-to-start, Korean and the projector theme', async () => {
  const auto = await openUrl(browser, server.url('/fixtures/auto.html'));
  await auto.page.waitForFunction(() => document.getElementById('w').sumyeon && document.getElementById('k').sumyeon, null, { timeout: 30000 });
  const a = await auto.page.evaluate(async () => {
    const w = await document.getElementById('w').sumyeon, k = await document.getElementById('k').sumyeon;
    return { w: { grid: w.get().grid, af: w.get().af, kinds: w.bodies().map((b) => b.kind) },
      k: { kernel: k.get().kernel, fire: document.querySelector('#k .panel button.primary').textContent },
      compact: document.querySelectorAll('#w .panel .group').length };
  });
  assert.deepEqual(a.w, { grid: 128, af: -0.3, kinds: ['fish'] });
  assert.equal(a.k.kernel, 4);
  assert.equal(a.k.fire, '발사 (Space)');
  assert.equal(a.compact, 3, 'the compact panel: cannon, water, share');
  const mod = await openUrl(browser, server.url('/fixtures/module.html'));
  assert.equal(await mod.page.evaluate(() => window.moduleReady), true);
  assert.equal(await mod.page.evaluate(() => window.M.get().grid), 40);
  const still = await openUrl(browser, server.url('/embed.html?autoplay=0&theme=projector&lang=ko&panel=compact&grid=64&sponge=8'));
  await sleep(800);
  const waiting = await still.page.evaluate(() => ({ waiting: window.playgroundWaiting, pg: !!window.playground,
    projector: document.body.classList.contains('theme-projector'), lang: document.documentElement.lang }));
  assert.deepEqual(waiting, { waiting: true, pg: false, projector: true, lang: 'ko' });
  await still.page.click('#play');
  await still.page.waitForFunction(() => window.playground, null, { timeout: 60000 });  // a loaded machine starts slowly
  const fs = await still.page.evaluate(() => ({ label: document.querySelector('#fire').textContent }));
  assert.equal(fs.label, '발사 (Space)');
  for (const c of [auto.console, mod.console, still.console]) assert.deepEqual(problems(c), []);
});

test('lecture.html from file://: every figure runs and each live number meets its claim', async () => {
  const url = pathToFileURL(path.join(webDir, 'lecture.html')).href;
  const { page, console } = await openUrl(browser, url, { viewport: { width: 420, height: 800 } });  // a phone
  await page.waitForFunction(() => window.lecture && window.lecture.readyMs !== undefined, null, { timeout: 120000 });
  const figs = await page.evaluate(() => window.lecture.figures.map((f) => ({ id: f.id, error: f.error, numbers: f.numbers.map((n) => [n.ok, n.text]) })));
  const ids = figs.map((f) => f.id);
  assert.deepEqual(ids, ['fig3', 'fig4', 'fig5', 'fig6', 'dp', 'fig7', 'fig9', 'fig10', 'eq3', 'slits', 'refraction', 'lens', 'doppler']);
  for (const f of figs) {
    assert.equal(f.error, null, f.id);
    assert.ok(f.numbers.length > 0, f.id);
    for (const [ok, text] of f.numbers) assert.ok(ok, `${f.id}: ${text}`);
  }
  // Scrolled into view, each figure's playgrounds run (fig6 waits paused at its first touch).
  for (const id of ids) {
    const count = await page.evaluate((id) => window.lecture.figures.find((x) => x.id === id).playgrounds.length, id);
    for (let i = 0; i < count; i++) {
      await page.evaluate(({ id, i }) => {
        const p = window.lecture.figures.find((x) => x.id === id).playgrounds[i];
        (p.canvas.style.display === 'none' ? p.canvas.previousElementSibling : p.canvas).scrollIntoView({ block: 'center' });
      }, { id, i });
      await until(page, ({ id, i }) => window.lecture.figures.find((x) => x.id === id).playgrounds[i].stats().context === 'running', { id, i });
      const r = await page.evaluate(({ id, i }) => {
        const s = window.lecture.figures.find((x) => x.id === id).playgrounds[i].stats();
        return { context: s.context, steps: s.steps };
      }, { id, i });
      assert.equal(r.context, 'running', `${id} view ${i}: ${JSON.stringify(r)}`);
      if (id !== 'fig6') {
        // NOTE: waits for the next frames rather than 400 ms: a loaded machine's software
        // rasteriser may take that long for one frame of the page's views (it failed once in CI).
        const moved = await page.waitForFunction(({ id, i, from }) =>
          window.lecture.figures.find((x) => x.id === id).playgrounds[i].stats().steps !== from,
        { id, i, from: r.steps }, { timeout: 5000 }).then(() => true, () => false);
        const later = await page.evaluate(({ id, i }) => window.lecture.figures.find((x) => x.id === id).playgrounds[i].stats().steps, { id, i });
        assert.ok(moved, `${id} view ${i} animates (its loop may have started again): ${later} steps`);
      }
    }
  }
  const t = await page.evaluate(() => ({ ready: window.lecture.readyMs, first: window.lecture.firstFrameMs }));
  console.push({ type: 'log', text: `lecture: first frame ${t.first} ms, ready ${t.ready} ms` });
  process.stdout.write(`# lecture.html: first frame after ${t.first.toFixed(0)} ms, all figures measured after ${t.ready.toFixed(0)} ms\n`);
  assert.deepEqual(problems(console), []);
});
