// Issue 24 item 4: calls that do not freeze the host page. step(n) above STEP_NOW_MAX (400)
// runs in slices across tasks and returns a Promise: a host setInterval keeps ticking (its
// longest gap is measured against the same page's synchronous step(400)), the steps are all
// done when it resolves and give the very water the synchronous steps give; step(n <= 400)
// is done when it returns, as before; {now: true} above the bound is refused saying so. Mesh
// files are checked in JS before the core sees them: over 32 MiB (any form), over 500,000
// triangles (counted in slices), and neither grows the core's memory; the memory a replaced
// or refused mesh held is given back (memory().heapUsedBytes, the allocator's live bytes).
import { test, before, after, afterEach } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, problems, closeLeftovers } from './page_helpers.mjs';

let browser;
before(async () => { browser = await launch(); });
afterEach(closeLeftovers);
after(async () => { await browser.close(); });

// In the page: runs `body` (an async function of the playground) while a 5 ms setInterval
// records its ticks; returns {value, longestGapMs, ticks}.
function withTimer() {
  window.measure = async (body) => {
    const ticks = [performance.now()];
    const id = setInterval(() => ticks.push(performance.now()), 5);
    await new Promise((r) => setTimeout(r, 20));
    const value = await body(window.playground);
    ticks.push(performance.now());
    clearInterval(id);
    let longest = 0;
    for (let i = 1; i < ticks.length; i++) longest = Math.max(longest, ticks[i] - ticks[i - 1]);
    return { value, longestGapMs: longest, ticks: ticks.length, durationMs: ticks[ticks.length - 1] - ticks[0] };
  };
}

test('step(n) over 400 runs across frames: the host timer keeps ticking, every step is run, the water is the same as run at once', async (t) => {
  // NOTE: a small view at a fixed scale: the page's own frames (SwiftShader, on the machine's
  // shared cores) are part of every gap, and the adaptive scale would change them mid-test.
  const { page, console } = await openPage(browser, '?backend=cpu&grid=256&resolution=0.5', { init: withTimer, viewport: { width: 480, height: 320 } });
  await page.evaluate(() => window.playground.pause());
  // The page's own longest gap, its water running (a frame draws new water), for 1.5 s.
  const idle = await page.evaluate(async () => {
    window.playground.resume();
    const r = await window.measure(() => new Promise((done) => setTimeout(done, 1500)));
    window.playground.pause();
    return r;
  });
  // The synchronous bound: 400 steps now, done when step() returns, a Promise of 400.
  const now = await page.evaluate(async () => {
    const p = window.playground, before = p.stats().steps;
    const r = await window.measure(async () => { const promise = p.step(400); return { after: p.stats().steps - before, promise: promise instanceof Promise }; });
    return Object.assign(r, { resolved: await p.step(0) });
  });
  assert.equal(now.value.after, 400, 'step(400) is done when it returns');
  assert.equal(now.value.promise, true, 'and returns a Promise');
  // 4000 steps in one task (ten step(400) calls: what step(4000) was before issue 24).
  const block = await page.evaluate(() => window.measure(async (p) => { for (let i = 0; i < 10; i++) p.step(400); }));
  // The sliced form: step(4000); the longest gap of the host's timer.
  const sliced = await page.evaluate(async () => {
    const p = window.playground, before = p.stats().steps;
    const r = await window.measure(async () => {
      const promise = p.step(4000);
      const right = p.stats().steps - before;  // only the first slice, at most, has run
      const value = await promise;
      return { right, value, after: p.stats().steps - before };
    });
    return r;
  });
  t.diagnostic(`longest host gap: idle ${idle.longestGapMs.toFixed(0)} ms; step(400) at once ${now.longestGapMs.toFixed(0)} ms; 4000 steps in one task ${block.longestGapMs.toFixed(0)} ms; ` +
    `step(4000) sliced ${sliced.longestGapMs.toFixed(0)} ms over ${sliced.ticks} ticks`);
  assert.ok(sliced.value.right < 4000, `step(4000) returns before its steps are done (${sliced.value.right} run)`);
  assert.equal(sliced.value.value, 4000, 'it resolves with the count');
  assert.equal(sliced.value.after, 4000, 'every step ran, none twice');
  // NOTE: the gap also holds the page's own frames (SwiftShader draws on this machine's two
  // shared cores); the steps themselves never hold it for more than a slice.
  // (on this shared two-core machine the whole browser is sometimes descheduled for a few
  // hundred ms, idle or not: the bound is against the same steps run in one task, and the
  // timer's ticks a second)
  assert.ok(sliced.longestGapMs < block.longestGapMs / 2,
    `the host's timer waited at most ${sliced.longestGapMs.toFixed(0)} ms (idle: ${idle.longestGapMs.toFixed(0)} ms; 4000 steps in one task: ${block.longestGapMs.toFixed(0)} ms)`);
  assert.ok(sliced.ticks / (sliced.durationMs / 1000) > 10, `${sliced.ticks} ticks in ${sliced.durationMs.toFixed(0)} ms`);
  // The same water: a shot, then 900 steps sliced, against 400 + 400 + 100 at once.
  const same = await page.evaluate(async () => {
    const p = window.playground, sum = (h) => { let s = 0; for (let i = 0; i < h.length; i++) s += h[i] * (1 + (i % 7)); return s; };
    p.reset(); p.pause(); p.fire(); await p.step(900);
    const a = p.heights();
    p.reset(); p.pause(); p.fire(); p.step(400); p.step(400); p.step(100);
    const b = p.heights();
    let diff = 0;
    for (let i = 0; i < a.length; i++) diff = Math.max(diff, Math.abs(a[i] - b[i]));
    return { diff, moved: Math.abs(sum(a)) > 0 };
  });
  assert.equal(same.diff, 0, 'sliced steps give the same heights');
  assert.ok(same.moved, 'the shot moved the water');
  // Bad counts are refused at once as before; {now: true} above the bound says what to do.
  const refused = await page.evaluate(() => {
    const p = window.playground, out = [];
    for (const args of [[100001], [-1], ['5000'], [2000, { now: true }], [10, { later: true }]]) {
      try { p.step(...args); out.push('no error'); } catch (e) { out.push(e.name + ': ' + e.message); }
    }
    return out;
  });
  assert.match(refused[0], /^RangeError: step: .*100001.*\[0, 100000\]/);
  assert.match(refused[1], /^RangeError: step: .*-1/);
  assert.match(refused[2], /^RangeError: step: a string \('5000'\) is not a number/);
  assert.equal(refused[3], 'RangeError: step: 2000 steps at once are more than the 400 that run now (the page would wait for them); ' +
    'without {now: true} they run across frames: await p.step(2000)');
  assert.equal(refused[4], "RangeError: step: 'later' is not an option; options: now");
  // destroy() during a sliced step rejects it.
  const destroyed = await page.evaluate(async () => {
    const p = window.playground, promise = p.step(50000);
    await new Promise((r) => setTimeout(r, 30));
    p.destroy();
    try { await promise; return 'resolved'; } catch (e) { return e.message; }
  });
  assert.equal(destroyed, 'Sumyeon: this playground was destroyed');
  assert.deepEqual(problems(console), []);
});

// A closed box of 12 n^2 triangles (n x n squares a face) as OBJ text, centred, side 1.
function boxObj(n) {
  const lines = [], faces = [];
  let count = 0;
  const faceOf = (axis, sign) => {
    const first = count;
    for (let i = 0; i <= n; i++) {
      for (let j = 0; j <= n; j++) {
        const u = i / n - 0.5, v = j / n - 0.5, p = [0, 0, 0];
        p[axis] = sign * 0.5; p[(axis + 1) % 3] = u; p[(axis + 2) % 3] = v;
        lines.push('v ' + p.join(' '));
        count++;
      }
    }
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        const a = first + i * (n + 1) + j + 1, b = a + n + 1;
        faces.push(sign > 0 ? `f ${a} ${b} ${b + 1}` : `f ${a} ${b + 1} ${b}`, sign > 0 ? `f ${a} ${b + 1} ${a + 1}` : `f ${a} ${a + 1} ${b + 1}`);
      }
    }
  };
  for (const axis of [0, 1, 2]) for (const sign of [1, -1]) faceOf(axis, sign);
  return lines.concat(faces).join('\n') + '\n';
}

test('mesh files are checked in JS first (32 MiB, 500,000 triangles); the memory of a refused or replaced mesh is given back', async (t) => {
  const { page, console } = await openPage(browser, '?backend=cpu&grid=64&sponge=8', { init: withTimer });
  await page.evaluate(() => window.playground.pause());
  const r = await page.evaluate(async ({ small, big }) => {
    const p = window.playground, mem = () => p.memory(), out = {};
    const tryLoad = async (data, opts) => { try { return await p.loadMesh(data, opts); } catch (e) { return e.name + ': ' + e.message; } };
    // The page's own longest gap with nothing asked of it, for a second.
    out.idleGap = (await window.measure(() => new Promise((done) => setTimeout(done, 1000)))).longestGapMs;
    out.m0 = mem();
    // Over 32 MiB as an ArrayBuffer, a Uint8Array and a Blob: refused before a byte is copied.
    const huge = new Uint8Array(32 * 1024 * 1024 + 1);
    out.tooBig = [await tryLoad(huge.buffer, { name: 'junk.obj' }), await tryLoad(huge, { name: 'junk.stl' }),
      await tryLoad(new Blob([huge]), { name: 'junk.glb' })];
    out.m1 = mem();
    // 600,000 triangles (one face of five corners is three): counted in JS, refused there.
    const tooMany = new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n' + 'f 1 2 3\n'.repeat(599997) + 'f 1 2 3 4 5\n');
    const timed = await window.measure(() => tryLoad(tooMany, { name: 'many.obj' }));
    out.tooMany = timed.value;
    out.tooManyGap = timed.longestGapMs;
    // A binary STL whose header says 600,000 triangles (its size agrees): refused in JS too.
    const stl = new Uint8Array(84 + 50 * 600000);
    new DataView(stl.buffer).setUint32(80, 600000, true);
    out.stl = await tryLoad(stl, { name: 'many.stl' });
    out.m2 = mem();
    // A small box, then a finer one that replaces it, then the small one again.
    out.a = await tryLoad(new TextEncoder().encode(small), { name: 'small.obj' });
    out.m3 = mem();
    out.b = await tryLoad(new TextEncoder().encode(big), { name: 'big.obj' });
    out.m4 = mem();
    out.c = await tryLoad(new TextEncoder().encode(small), { name: 'small.obj' });
    out.m5 = mem();
    // A file the core reads and then refuses (every triangle flat): its memory is given back.
    out.flat = await tryLoad(new TextEncoder().encode('v 0 0 0\nv 1 0 0\nv 2 0 0\n' + 'f 1 2 3\n'.repeat(200000)), { name: 'flat.obj' });
    out.m6 = mem();
    return out;
  }, { small: boxObj(2), big: boxObj(60) });
  const mb = (x) => (x / 1048576).toFixed(2) + ' MB';
  t.diagnostic(`heap used: start ${mb(r.m0.heapUsedBytes)}, small box ${mb(r.m3.heapUsedBytes)}, 43,200-triangle box ${mb(r.m4.heapUsedBytes)}, ` +
    `small again ${mb(r.m5.heapUsedBytes)}, after a refused 200,000-face file ${mb(r.m6.heapUsedBytes)}; WASM memory ${mb(r.m0.wasmBytes)} -> ${mb(r.m6.wasmBytes)}; ` +
    `longest host gap while 600,000 faces were counted: ${r.tooManyGap.toFixed(0)} ms (idle ${r.idleGap.toFixed(0)} ms)`);
  for (const [text, name] of r.tooBig.map((x, i) => [x, ['junk.obj', 'junk.stl', 'junk.glb'][i]])) {
    assert.equal(text, `RangeError: mesh: ${name} is 33554433 bytes; the limit is 33554432 (32 MiB)`);
  }
  assert.equal(r.m1.wasmBytes, r.m0.wasmBytes, 'a file over the limit never reaches the core');
  assert.equal(r.m1.heapUsedBytes, r.m0.heapUsedBytes);
  assert.equal(r.tooMany, 'RangeError: many.obj: too many triangles: 600000 (the limit is 500000)');
  assert.equal(r.stl, 'RangeError: many.stl: too many triangles: 600000 (the limit is 500000)');
  assert.equal(r.m2.wasmBytes, r.m0.wasmBytes, 'refused before the core: the WASM memory did not grow');
  assert.ok(r.tooManyGap < Math.max(250, r.idleGap + 100), `counting 600,000 faces held the host for ${r.tooManyGap.toFixed(0)} ms (idle: ${r.idleGap.toFixed(0)} ms)`);
  assert.equal(typeof r.a, 'object', String(r.a));
  assert.equal(r.a.triangles, 48);
  assert.equal(typeof r.b, 'object', String(r.b));
  assert.equal(r.b.triangles, 43200);
  assert.ok(r.m4.heapUsedBytes > r.m3.heapUsedBytes + 1e6, 'the fine box holds more memory');
  assert.ok(Math.abs(r.m5.heapUsedBytes - r.m3.heapUsedBytes) < 64 * 1024,
    `replaced by the small box again, its memory is given back (${r.m3.heapUsedBytes} -> ${r.m5.heapUsedBytes})`);
  assert.match(String(r.flat), /^RangeError: flat\.obj: /);
  assert.ok(Math.abs(r.m6.heapUsedBytes - r.m5.heapUsedBytes) < 64 * 1024,
    `a refused file's memory is given back (${r.m5.heapUsedBytes} -> ${r.m6.heapUsedBytes})`);
  assert.deepEqual(problems(console), []);
});
